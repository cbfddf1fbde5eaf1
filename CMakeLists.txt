cmake_minimum_required(VERSION 3.25)
project(nmg_cosim VERSION 0.1.0 LANGUAGES CXX)

# Distributed EMT co-simulation of an islanded network of microgrids.
# Layout: libs/* are libraries (pure logic apart from libs/dds), the four
# top-level folders are thin executables, tests/ and bench/ hold checks.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NMG_BUILD_TESTS "Build the test suite" ON)
option(NMG_BUILD_BENCH "Build the benchmarks" ON)
option(NMG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NMG_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; docs/fuzzing.md)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NmgWarnings)
include(NmgDependencies)
include(FastDdsGen)

if(NMG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 with the sanitizers reports maybe-uninitialized inside libstdc++'s <regex>
  # (std::function in _NFA::_M_insert_subexpr_*): a false positive of its instrumented
  # flow analysis (GCC's manual warns that -fsanitize changes warnings), not our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

if(NMG_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NMG_BUILD_FUZZERS needs clang (cmake --preset fuzz)")
  endif()
  # Every library gets coverage for the fuzzer and the sanitizers' checks; only the fuzz
  # targets link libFuzzer itself (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Executables land in one folder so that the launcher finds its siblings.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(idl)
foreach(lib core scenario control sparse network powerflow emt inverter feeder sim recording emt_plant models results sweep dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/libs/${lib}/CMakeLists.txt)
    add_subdirectory(libs/${lib})
  endif()
endforeach()
add_subdirectory(plant)
add_subdirectory(ibr_agent)
add_subdirectory(breaker_relay)
add_subdirectory(launcher)

if(NMG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NMG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(NMG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
