# The IEEE 34 NMG (ieee34_nmg4.yaml) with averaged inverter bridges at a 20 us EMT step, and
# the CI's reduced case (tests/integration/ieee34_run_test.cpp).
extends: ieee34_nmg4.yaml
name: IEEE 34 NMG, 4 microgrids, averaged inverters (quick variant)
time:
  emt_step_us: 20     # the averaged bridge's step (docs/inverter.md)
plant:
  emt:
    bridge: averaged
