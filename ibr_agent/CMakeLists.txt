add_executable(ibr_agent main.cpp agent_node.cpp)
target_link_libraries(ibr_agent PRIVATE nmg_dds nmg_gettid_cache nmg_models)
nmg_set_warnings(ibr_agent)
