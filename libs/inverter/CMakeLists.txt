# nmg_inverter: the grid-forming battery inverter of the EMT plant (bridge, LCL,
# dual-loop dq control, PCC measurements). Pure numerics on top of nmg_emt.
add_library(nmg_inverter STATIC
  src/bridge_branch.cpp
  src/carrier_pwm.cpp
  src/grid_forming_inverter.cpp
  src/inner_loops.cpp
  src/inverter_params.cpp
  src/inverter_with_transformer.cpp
  src/pcc_meter.cpp
  src/notch_filter.cpp
  src/reference_angle.cpp)
target_include_directories(nmg_inverter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nmg_inverter PUBLIC nmg_emt)
nmg_set_warnings(nmg_inverter)
