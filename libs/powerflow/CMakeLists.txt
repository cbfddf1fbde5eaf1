# nmg_powerflow: phasor power flow (docs/network.md) and short-circuit study (docs/faultstudy.md)
# of the unbalanced network.
add_library(nmg_powerflow
  src/klu_solver.cpp
  src/nodal_model.cpp
  src/powerflow.cpp
  src/load_models.cpp
  src/line_to_line.cpp
  src/voltage_csv.cpp
  src/thevenin_equivalents.cpp
  src/fault_currents.cpp
  src/short_circuit.cpp
  src/fault_csv.cpp)
target_include_directories(nmg_powerflow PUBLIC include PRIVATE src)
target_link_libraries(nmg_powerflow PUBLIC nmg_network PRIVATE nmg_sparse)
nmg_set_warnings(nmg_powerflow)
