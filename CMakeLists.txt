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
# Debian's deal.II carries its own package build's -g into the Release flags: debug information
# for every deal.II template costs about a quarter of each file's compilation. Release builds
# go without it; -DCMAKE_BUILD_TYPE=RelWithDebInfo adds it back.
list(FILTER _dealii_flags EXCLUDE REGEX "^-g$")
# Flags that must come after deal.II's (which bring -O2 and loop unrolling), e.g. the
# sanitizer build's -O1 (scripts/run_sanitizer_tests.sh).
set(PSCREEP_CXX_FLAGS_AFTER_DEALII "" CACHE STRING "Compiler flags placed after deal.II's own")
separate_arguments(_after_dealii UNIX_COMMAND "${PSCREEP_CXX_FLAGS_AFTER_DEALII}")
target_compile_options(pscreep_dealii INTERFACE ${_dealii_flags} ${_after_dealii})
target_compile_definitions(pscreep_dealii INTERFACE ${DEAL_II_USER_DEFINITIONS} ${DEAL_II_USER_DEFINITIONS_RELEASE})
separate_arguments(_dealii_ldflags UNIX_COMMAND "${DEAL_II_LINKER_FLAGS} ${DEAL_II_LINKER_FLAGS_RELEASE}")
target_link_options(pscreep_dealii INTERFACE ${_dealii_ldflags})

# One precompiled header for every target: deal.II's ParameterHandler alone preprocesses to
# 280000 lines, about 10 s of CPU in each of the ~80 files that declare parameters; JSON and
# Eigen add 3 s each where used. Built once (pscreep_pch) and reused by every target.
option(PSCREEP_PRECOMPILED_HEADERS "Precompile the widely used third-party headers once" ON)
if(PSCREEP_PRECOMPILED_HEADERS)
  set(_pch_anchor ${CMAKE_BINARY_DIR}/pscreep_pch.cc)
  if(NOT EXISTS ${_pch_anchor})
    file(WRITE ${_pch_anchor} "// The precompiled header's own translation unit (CMakeLists.txt).\n")
  endif()
  add_library(pscreep_pch OBJECT ${_pch_anchor})
  target_link_libraries(pscreep_pch PUBLIC pscreep_dealii Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_precompile_headers(pscreep_pch PRIVATE
    <deal.II/base/parameter_handler.h> <nlohmann/json.hpp> <Eigen/Dense> <Eigen/Sparse>
    <algorithm> <cmath> <fstream> <functional> <iostream> <map> <memory> <sstream> <string> <vector>)
endif()

# Whether a source includes a deal.II header, directly or through the project's own headers
# (quoted includes, resolved relative to the including file). Only those sources get the
# precompiled header: loading it costs about 4 s of CPU, more than a light file's compilation.
function(pscreep_includes_dealii file result)
  get_property(known GLOBAL PROPERTY "pscreep_dealii_include:${file}" SET)
  if(NOT known)
    set_property(GLOBAL PROPERTY "pscreep_dealii_include:${file}" FALSE)  # guards include cycles
    set(found FALSE)
    file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include")
    get_filename_component(dir ${file} DIRECTORY)
    foreach(line IN LISTS includes)
      if(line MATCHES "deal\\.II/")
        set(found TRUE)
      elseif(line MATCHES "\"([^\"]+)\"")
        get_filename_component(header ${dir}/${CMAKE_MATCH_1} ABSOLUTE)
        if(EXISTS ${header})
          pscreep_includes_dealii(${header} found)
        endif()
      endif()
      if(found)
        break()
      endif()
    endforeach()
    set_property(GLOBAL PROPERTY "pscreep_dealii_include:${file}" ${found})
  endif()
  get_property(value GLOBAL PROPERTY "pscreep_dealii_include:${file}")
  set(${result} ${value} PARENT_SCOPE)
endfunction()

# The project's warnings, on its own code only (deal.II, Eigen and the other dependencies are
# included as system headers). CI builds with -DPSCREEP_WARNINGS_AS_ERRORS=ON.
set(PSCREEP_WARNING_FLAGS -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-qual
                          -Wmissing-declarations -Wundef)
option(PSCREEP_WARNINGS_AS_ERRORS "Treat the project's warnings as errors" OFF)
if(PSCREEP_WARNINGS_AS_ERRORS)
  list(APPEND PSCREEP_WARNING_FLAGS -Werror)
endif()

macro(pscreep_setup_target target)
  target_link_libraries(${target} PUBLIC pscreep_dealii)
  target_compile_options(${target} PRIVATE ${PSCREEP_WARNING_FLAGS})
  if(PSCREEP_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM pscreep_pch)
    get_target_property(_sources ${target} SOURCES)
    foreach(_source IN LISTS _sources)
      get_filename_component(_path ${_source} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
      set(_heavy FALSE)
      if(EXISTS ${_path})
        pscreep_includes_dealii(${_path} _heavy)
      endif()
      if(NOT _heavy)
        set_source_files_properties(${_source} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
      endif()
    endforeach()
  endif()
endmacro()

# The laws register themselves by name from static initialisers: link their library whole.
set(PSCREEP_LAWS "$<LINK_LIBRARY:WHOLE_ARCHIVE,pscreep_laws>")

add_subdirectory(common)
add_subdirectory(laws)
add_subdirectory(contact_fem)
add_subdirectory(chain)
add_subdirectory(aggregate_dem)
add_subdirectory(analysis)
add_subdirectory(study)
add_subdirectory(calibration)
add_subdirectory(app)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
