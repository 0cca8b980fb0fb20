# Helper programs that are not commands of pscreep (built into build/bin).
# The loose cloud of generate_random_pack as CSV, for scripts/yade_compare.sh.
add_executable(pscreep_export_cloud export_loose_cloud.cc)
target_link_libraries(pscreep_export_cloud PRIVATE pscreep_aggregate_dem)
pscreep_setup_target(pscreep_export_cloud)
set_target_properties(pscreep_export_cloud PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
