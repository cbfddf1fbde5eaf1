add_executable(plant main.cpp)
target_link_libraries(plant PRIVATE nmg_dds nmg_gettid_cache nmg_models)
nmg_set_warnings(plant)
