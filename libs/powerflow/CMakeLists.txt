# nmg_powerflow: phasor power flow of the unbalanced network (docs/network.md).
add_library(nmg_powerflow
  src/klu_solver.cpp
  src/nodal_model.cpp
  src/powerflow.cpp
  src/voltage_csv.cpp)
target_include_directories(nmg_powerflow PUBLIC include PRIVATE src)
target_link_libraries(nmg_powerflow PUBLIC nmg_network PRIVATE nmg::klu)
nmg_set_warnings(nmg_powerflow)
