# nmg_core: pure building blocks shared by every process (time, ids, link
# model, arrival gating). No DDS; the only I/O is reading an input file
# whole, with errors that name it (input_file.h).
add_library(nmg_core STATIC
  src/link_model.cpp
  src/periodic_schedule.cpp
  src/fault_schedule.cpp
  src/replacement_slots.cpp
  src/input_error.cpp
  src/input_file.cpp
  src/stall_blame.cpp
  src/test_hooks.cpp
  src/exchange_stats.cpp)
target_include_directories(nmg_core PUBLIC include)
nmg_set_warnings(nmg_core)
