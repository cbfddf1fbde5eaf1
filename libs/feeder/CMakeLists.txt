# nmg_layout: the NMG layout as plain data, without the feeder (the scenario reads it too).
add_library(nmg_layout STATIC src/nmg_layout.cpp)
target_include_directories(nmg_layout PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
nmg_set_warnings(nmg_layout)

# nmg_feeder: the EMT circuit of a feeder with an NMG layout laid over it, built from the network
# model; export of the assembled circuit as JSON (docs/feeder.md, docs/network_json.md).
add_library(nmg_feeder STATIC
  src/assembled_circuit.cpp
  src/circuit_description.cpp
  src/describe_network.cpp
  src/inverter_slot.cpp
  src/layout_check.cpp
  src/network_edits.cpp
  src/network_json_read.cpp
  src/network_json_write.cpp
  src/nmg_network.cpp
  src/power_accounting.cpp
  src/steady_state.cpp)
target_include_directories(nmg_feeder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nmg_feeder PUBLIC nmg_layout nmg_network nmg_powerflow nmg_emt PRIVATE nlohmann_json::nlohmann_json)
nmg_set_warnings(nmg_feeder)
