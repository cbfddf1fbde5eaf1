# Each subfolder holds the tests of one library or of the integration.
include(GoogleTest)

# nmg_add_test(name SOURCES ... LIBS ...): one GoogleTest executable, its
# cases registered with CTest one by one.
function(nmg_add_test name)
  # SERIAL: the tests run alone (ctest -j gives them the machine to themselves).
  cmake_parse_arguments(ARG "SERIAL" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  # Instrumented code runs about 3-6x slower (measured: the in-process paper case 6 s -> 38 s).
  if(NMG_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 4")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  nmg_set_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    NMG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NMG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    NMG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  # ::testing::TempDir() is TEST_TMPDIR: the scratch files of the tests go into the build
  # tree, never into /tmp, where they would outlive the run (issue 17).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} RUN_SERIAL ${serial}
               ENVIRONMENT "TEST_TMPDIR=${NMG_TEST_SCRATCH_DIR}")
endfunction()

set(NMG_TEST_SCRATCH_DIR ${CMAKE_BINARY_DIR}/test_scratch)
file(MAKE_DIRECTORY ${NMG_TEST_SCRATCH_DIR})

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
