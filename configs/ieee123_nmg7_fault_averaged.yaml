# The fault case (ieee123_nmg7_fault.yaml) with averaged inverter bridges at a 20 us
# step: the CI's reduced version, about five times faster.
extends: ieee123_nmg7_fault.yaml
name: IEEE 123 NMG, 7 microgrids, SLG fault at bus 60, averaged inverters
time:
  emt_step_us: 20
plant:
  emt:
    bridge: averaged
