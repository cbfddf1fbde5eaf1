add_executable(breaker_relay main.cpp relay_node.cpp)
target_link_libraries(breaker_relay PRIVATE nmg_dds nmg_gettid_cache nmg_models)
nmg_set_warnings(breaker_relay)
