# nmg_emt: the EMT engine (MNA, trapezoidal companion models, KLU). Pure numerics:
# no DDS, no I/O, no allocation in the time loop.
add_library(nmg_emt STATIC
  src/basic_elements.cpp
  src/breaker.cpp
  src/circuit.cpp
  src/component.cpp
  src/controlled_source.cpp
  src/impedance_load.cpp
  src/klu_solver.cpp
  src/line_section.cpp
  src/phasor.cpp
  src/simulation.cpp
  src/sparse_system.cpp
  src/stamp.cpp
  src/transformer.cpp)
target_include_directories(nmg_emt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nmg_emt PUBLIC Eigen3::Eigen PRIVATE nmg_sparse)
nmg_set_warnings(nmg_emt)
