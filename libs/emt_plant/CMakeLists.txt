# nmg_emt_plant: the EMT plant model of the plant process: the islanded IEEE 123 NMG with one
# grid-forming inverter per microgrid, behind nmg::sim::PlantModel (docs/emt_plant.md).
add_library(nmg_emt_plant STATIC
  src/breaker_current_meter.cpp
  src/closing_monitor.cpp
  src/emt_plant_config.cpp
  src/emt_plant_model.cpp
  src/plant_circuit.cpp
  src/served_load.cpp
  src/short_circuit.cpp
  src/short_circuit_monitor.cpp
  src/sliding_phasors.cpp
  src/tie_voltage_meter.cpp
  src/waveform_probe.cpp)
target_include_directories(nmg_emt_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nmg_emt_plant PUBLIC nmg_feeder nmg_inverter nmg_sim nmg_network nmg_emt)
nmg_set_warnings(nmg_emt_plant)
