nmg_add_test(launcher_tests
  SOURCES launch_plan_test.cpp host_plan_test.cpp node_plan_test.cpp
  LIBS nmg_launch_plan
  LABELS unit)
