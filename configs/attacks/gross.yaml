# A gross falsification, past any inverter's frequency band: agent 4 adds 30 rad/s (4.8 Hz)
# to its Omega, beyond the guard's bound of 20.85 rad/s (docs/attacks.md).
extends: base.yaml
name: attack, falsify offset (agent 4 Omega + 30 rad/s, 10-13 s)
faults:
  - {falsify: agent4, at_s: 10.0, until_s: 13.0, field: omega_secondary, offset: 30}
