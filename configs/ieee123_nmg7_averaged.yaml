# The main job (ieee123_nmg7.yaml) with averaged inverter bridges at a 20 us EMT step:
# the same case about five times faster, and the CI's reduced case
# (tests/integration/paper_run_test.cpp). Only what differs is written here; the
# rest comes from the base file (docs/scenario.md, "extends").
extends: ieee123_nmg7.yaml
name: IEEE 123 NMG, 7 microgrids, averaged inverters (quick variant)
time:
  emt_step_us: 20     # the averaged bridge's step (docs/inverter.md): no carrier to resolve
plant:
  emt:
    bridge: averaged
