# nmg_sparse: the one KLU wrapper (real for the EMT, complex for the phasor solvers): analysis
# kept for the life of the matrix, factor / refactor with one condition-check policy; and the
# real factors copied out for a solve specialised to their fixed pattern (fixed_pattern_lu.hpp).
add_library(nmg_sparse STATIC
  src/fixed_pattern_lu.cpp
  src/klu_factors.cpp)
target_include_directories(nmg_sparse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nmg_sparse PUBLIC nmg::klu)
nmg_set_warnings(nmg_sparse)
