# nmg_dds: everything that touches Fast DDS (participants, QoS per topic
# class, transports, typed endpoints, heartbeats and liveliness, the common
# life of a node process, and the lockstep loops of the leader (the plant)
# and the followers (agents, relays)). No physics or control: the models are
# given to the nodes by the executables.
add_library(nmg_dds STATIC
  src/dds_context.cpp
  src/qos.cpp
  src/conversions.cpp
  src/liveness.cpp
  src/node_runtime.cpp
  src/follower_node.cpp
  src/leader_node.cpp
  src/shm_cleanup.cpp
  src/writer_owner.cpp
  src/topic_grants.cpp
  src/security_documents.cpp
  src/participant_security.cpp)
target_include_directories(nmg_dds PUBLIC include)
target_link_libraries(nmg_dds PUBLIC nmg_idl nmg_sim nmg_recording nmg_scenario nmg_core fastrtps fastcdr Threads::Threads
  PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json OpenSSL::Crypto)
nmg_set_warnings(nmg_dds)

# Linked into each node executable (an object library: nothing references it,
# the dynamic linker binds Fast DDS's calls to it). See the file for why.
add_library(nmg_gettid_cache OBJECT src/gettid_cache.cpp)
target_link_libraries(nmg_gettid_cache PRIVATE ${CMAKE_DL_LIBS})
nmg_set_warnings(nmg_gettid_cache)
