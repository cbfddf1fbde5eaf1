# Every dependency is a Debian 12 package (scripts/install_deps.sh).
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED)  # DDS-Security: checks the signed documents (docs/security.md)

# SuiteSparse 5 on Debian 12 ships no CMake config: locate KLU by hand.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(COLAMD_LIBRARY colamd REQUIRED)
find_library(BTF_LIBRARY btf REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(nmg::klu INTERFACE IMPORTED)
target_include_directories(nmg::klu SYSTEM INTERFACE ${KLU_INCLUDE_DIR})
target_link_libraries(nmg::klu INTERFACE ${KLU_LIBRARY} ${AMD_LIBRARY} ${COLAMD_LIBRARY}
  ${BTF_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

if(NMG_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(NMG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
