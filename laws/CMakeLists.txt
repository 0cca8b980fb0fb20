# The physics laws, one .h/.cc pair each, registered by name (common/plugin_registry.h).
# Every .cc here is compiled (glob) and the library is linked whole: a law registers itself
# from a static initialiser that nothing else references, which a plain static link drops.
file(GLOB pscreep_law_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(pscreep_laws STATIC ${pscreep_law_sources})
target_link_libraries(pscreep_laws PUBLIC pscreep_common)
pscreep_setup_target(pscreep_laws)
