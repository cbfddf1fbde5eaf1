# The launch plan, the test-host plan and the real machines' node plan (pure: no DDS; hosts.yaml is
# the only file read), so their test links nothing else.
add_library(nmg_launch_plan STATIC launch_plan.cpp host_plan.cpp wire_rules.cpp node_plan.cpp hosts_file.cpp)
target_include_directories(nmg_launch_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nmg_launch_plan PUBLIC nmg_core nmg_scenario PRIVATE yaml-cpp)
nmg_set_warnings(nmg_launch_plan)

add_library(nmg_launcher STATIC
  supervisor.cpp
  domain_lock.cpp
  control_channel.cpp
  security_material.cpp
  results.cpp
  report_command.cpp
  interrupt_flag.cpp
  run_command.cpp
  bench_command.cpp
  network_commands.cpp
  fault_actions.cpp
  fault_command.cpp
  test_hosts.cpp
  tool_process.cpp
  wire_fault_actions.cpp
  clean_command.cpp
  node_command.cpp
  plan_command.cpp
  served_load_command.cpp
  params_command.cpp
  sweep_local.cpp
  sweep_slurm.cpp
  sweep_command.cpp)
target_include_directories(nmg_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nmg_launcher PUBLIC nmg_launch_plan nmg_sweep nmg_dds nmg_sim nmg_models nmg_scenario
  PRIVATE nmg_results nmg_emt_plant nmg_feeder nmg_powerflow nmg_network nlohmann_json::nlohmann_json)
nmg_set_warnings(nmg_launcher)

add_executable(nmg main.cpp)
target_link_libraries(nmg PRIVATE nmg_launcher CLI11::CLI11)
nmg_set_warnings(nmg)
# nmg starts these: build them whenever nmg is built.
add_dependencies(nmg plant ibr_agent breaker_relay)

# What the main job (scripts/run_main.sh, `nmg run`) needs and nothing else: no tests, no benchmarks.
add_custom_target(nmg_main_job)
add_dependencies(nmg_main_job nmg plant ibr_agent breaker_relay)
