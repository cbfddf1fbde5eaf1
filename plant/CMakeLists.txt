add_executable(plant main.cpp plant_node.cpp)
target_link_libraries(plant PRIVATE nmg_dds nmg_gettid_cache nmg_models nlohmann_json::nlohmann_json spdlog::spdlog)
nmg_set_warnings(plant)
