# nmg_control_reference: a Kron-reduced phasor network of ideal inverters in
# closed loop with nmg_control, in one process, without DDS or the plant.
add_library(nmg_control_reference STATIC
  src/phasor_network.cpp
  src/reference_nmg.cpp)
target_include_directories(nmg_control_reference PUBLIC include)
target_link_libraries(nmg_control_reference PUBLIC nmg_control Eigen3::Eigen)
nmg_set_warnings(nmg_control_reference)
