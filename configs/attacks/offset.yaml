# Agent 4 adds 0.5 rad/s (0.08 Hz) to the Omega it sends its neighbours (IBR 1 and 5) for 3 s.
extends: base.yaml
name: attack, falsify offset (agent 4 Omega + 0.5 rad/s, 10-13 s)
faults:
  - {falsify: agent4, at_s: 10.0, until_s: 13.0, field: omega_secondary, offset: 0.5}
