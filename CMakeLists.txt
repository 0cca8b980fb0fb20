cmake_minimum_required(VERSION 3.24)  # 3.24: $<LINK_LIBRARY:WHOLE_ARCHIVE,...>
project(pscreep VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)


# deal.II brings its flags, MPI and the HDF5 it was built with (we use the same HDF5).
# deal.II's imported target carries no usage requirements, so add them once to an
# interface target that every pscreep target links.
add_library(pscreep_dealii INTERFACE)
target_include_directories(pscreep_dealii SYSTEM INTERFACE ${DEAL_II_INCLUDE_DIRS})
target_link_libraries(pscreep_dealii INTERFACE ${DEAL_II_LIBRARIES_RELEASE})
separate_arguments(_dealii_flags UNIX_COMMAND "${DEAL_II_CXX_FLAGS} ${DEAL_II_CXX_FLAGS_RELEASE}")
list(FILTER _dealii_flags EXCLUDE REGEX "^-pedantic$")
# Flags that must come after deal.II's (which bring -O2 and loop unrolling), e.g. the
# sanitizer build's -O1 (scripts/run_sanitizer_tests.sh).
set(PSCREEP_CXX_FLAGS_AFTER_DEALII "" CACHE STRING "Compiler flags placed after deal.II's own")
separate_arguments(_after_dealii UNIX_COMMAND "${PSCREEP_CXX_FLAGS_AFTER_DEALII}")
target_compile_options(pscreep_dealii INTERFACE ${_dealii_flags} ${_after_dealii})
target_compile_definitions(pscreep_dealii INTERFACE ${DEAL_II_USER_DEFINITIONS} ${DEAL_II_USER_DEFINITIONS_RELEASE})
separate_arguments(_dealii_ldflags UNIX_COMMAND "${DEAL_II_LINKER_FLAGS} ${DEAL_II_LINKER_FLAGS_RELEASE}")
target_link_options(pscreep_dealii INTERFACE ${_dealii_ldflags})

macro(pscreep_setup_target target)
  target_link_libraries(${target} PUBLIC pscreep_dealii)
endmacro()

# The laws register themselves by name from static initialisers: link their library whole.
set(PSCREEP_LAWS "$<LINK_LIBRARY:WHOLE_ARCHIVE,pscreep_laws>")

add_subdirectory(common)
add_subdirectory(laws)
add_subdirectory(aggregate_dem)
add_subdirectory(contact_fem)
add_subdirectory(calibration)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
