# nmg_control: the paper's control laws as pure blocks (droop, DAPI, phase
# consensus, soft start, sync checks, breaker latch) and their composition
# for one IBR agent and one breaker relay. No DDS, no clocks, no I/O.
add_library(nmg_control STATIC
  src/zoh_integrator.cpp
  src/consensus_sum.cpp
  src/droop_eq4_5.cpp
  src/dapi_eq6_7.cpp
  src/phase_consensus_eq8.cpp
  src/soft_start.cpp
  src/dwell_timer.cpp
  src/sync_check_local_fig2.cpp
  src/sync_check_stage2_fig3.cpp
  src/breaker_latch_fig4.cpp
  src/relay_logic.cpp
  src/overcurrent_50_51.cpp
  src/topology_gains.cpp
  src/participation.cpp
  src/tie_voltage_matching.cpp
  src/consensus_attack.cpp
  src/consensus_plausibility.cpp
  src/ibr_controller.cpp)
target_include_directories(nmg_control PUBLIC include)
# For the message structs (nmg/core/messages.h) the laws read and write.
target_link_libraries(nmg_control PUBLIC nmg_core)
nmg_set_warnings(nmg_control)

# The in-process reference mode: a quasi-static phasor network of ideal
# inverters stepped with the real controllers, for tests and benchmarks.
add_subdirectory(reference)
