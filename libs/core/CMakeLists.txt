# nmg_core: pure building blocks shared by every process (time, ids, link
# model, arrival gating). No DDS, no I/O.
add_library(nmg_core STATIC
  src/link_model.cpp
  src/periodic_schedule.cpp
  src/fault_schedule.cpp
  src/replacement_slots.cpp
  src/input_error.cpp)
target_include_directories(nmg_core PUBLIC include)
nmg_set_warnings(nmg_core)
