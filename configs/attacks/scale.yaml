# Agent 4 sends ten times its Q/Q* for 3 s: eq. (7)'s reactive sharing is misled.
extends: base.yaml
name: attack, falsify scale (agent 4 Q/Q* x 10, 10-13 s)
faults:
  - {falsify: agent4, at_s: 10.0, until_s: 13.0, field: q_ratio, scale: 10}
