# The gross falsification with the agents' plausibility guard on.
extends: gross.yaml
name: attack, falsify offset (agent 4 Omega + 30 rad/s, 10-13 s), plausibility guard on
agents:
  paper: {plausibility_guard: {enabled: true}}
