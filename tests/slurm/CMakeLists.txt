# `nmg sweep --backend slurm` against a real single-node Slurm that the script starts and
# stops itself (slurm_sweep_test.sh). Needs root and Debian's slurm-wlm and munge
# (scripts/install_deps.sh); skipped, with the reason, without them. Alone: it starts two
# runs at once and two daemons. The TIMEOUT is above the sum of the script's own waits, so
# its cleanup (daemons killed, folder removed) always runs before ctest would kill it.
add_test(NAME slurm_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:nmg> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES
  SKIP_RETURN_CODE 77
  LABELS "integration;slurm"
  TIMEOUT 400
  RUN_SERIAL TRUE
  ENVIRONMENT "TEST_TMPDIR=${NMG_TEST_SCRATCH_DIR}")
