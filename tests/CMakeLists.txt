# Tests in the deal.II spirit: small programs whose output is checked (GoogleTest, via ctest).
# Labels:
#   unit       fast checks of one piece (default set)
#   validation comparisons with analytic solutions / references, fast variants (default set)
#   cli        the pscreep executable end to end (default set)
#   heavy      full convergence studies and long validations:   ctest -L heavy
#   bench      performance benchmarks (print timings and ratios): ctest -L bench
# The default test command excludes heavy and bench: ctest -LE "heavy|bench".
include(GoogleTest)

# pscreep_add_test(NAME <name> SOURCES <files...> LIBS <libs...> LABELS <labels...> [TIMEOUT s]
#                  [OWN_MAIN] [MPI_RANKS n])   OWN_MAIN: the test defines main() (e.g. to initialise MPI:
#                  tests/mpi_test_main.h);
#                  MPI_RANKS: run it under mpirun with n ranks; [ARGS ...]: its arguments
# pscreep_add_test_run(NAME <name> EXECUTABLE <test> LABELS <labels...> [TIMEOUT s] [MPI_RANKS n] ARGS <args...>)
#                  a second ctest entry of an existing test executable, with arguments
# The ctest entry NAME of EXECUTABLE (a target) with ARGS, under mpirun with MPI_RANKS ranks if set.
function(pscreep_register_test NAME EXECUTABLE MPI_RANKS)
  if(MPI_RANKS)
    find_program(PSCREEP_MPIRUN NAMES mpirun mpiexec REQUIRED)
    add_test(NAME ${NAME} COMMAND ${PSCREEP_MPIRUN} --oversubscribe -np ${MPI_RANKS} $<TARGET_FILE:${EXECUTABLE}> ${ARGN})
    # Open MPI refuses root without these (CI containers run as root); one thread per rank.
    set_tests_properties(${NAME} PROPERTIES PROCESSORS ${MPI_RANKS}
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
  else()
    add_test(NAME ${NAME} COMMAND ${EXECUTABLE} ${ARGN})
  endif()
endfunction()

function(pscreep_add_test_run)
  cmake_parse_arguments(T "" "NAME;EXECUTABLE;TIMEOUT;MPI_RANKS" "LABELS;ARGS" ${ARGN})
  pscreep_register_test(${T_NAME} ${T_EXECUTABLE} "${T_MPI_RANKS}" ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Every test program runs in a fresh temporary directory of its own (test_directory.h): the
# main() of test_main.cc, or of mpi_test_main.h for OWN_MAIN programs.
add_library(pscreep_test_main STATIC test_main.cc test_directory.cc)
target_link_libraries(pscreep_test_main PUBLIC GTest::gtest)
pscreep_setup_target(pscreep_test_main)

function(pscreep_add_test)
  cmake_parse_arguments(T "OWN_MAIN" "NAME;TIMEOUT;MPI_RANKS" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest)
  if(T_OWN_MAIN)
    target_sources(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/test_directory.cc)
  else()
    target_link_libraries(${T_NAME} PRIVATE pscreep_test_main)
  endif()
  pscreep_setup_target(${T_NAME})
  target_compile_definitions(${T_NAME} PRIVATE
    PSCREEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PSCREEP_BINARY="$<TARGET_FILE:pscreep>")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  pscreep_register_test(${T_NAME} ${T_NAME} "${T_MPI_RANKS}" ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

foreach(dir common laws contact_fem chain aggregate_dem analysis study calibration app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
