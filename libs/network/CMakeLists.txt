# nmg_network: OpenDSS reader and the network data model (docs/network.md).
add_library(nmg_network
  src/dss_error.cpp
  src/dss_lexer.cpp
  src/dss_values.cpp
  src/dss_interpreter.cpp
  src/impedance_spec.cpp
  src/network_builder.cpp
  src/network.cpp
  src/opendss_reader.cpp
  src/regulators.cpp
  src/transformer_conventions.cpp)
target_include_directories(nmg_network PUBLIC include PRIVATE src)
target_link_libraries(nmg_network PUBLIC Eigen3::Eigen PRIVATE nmg_core)
nmg_set_warnings(nmg_network)
