# The subtle offset with the agents' plausibility guard on: inside every bound, so it passes.
extends: offset.yaml
name: attack, falsify offset (agent 4 Omega + 0.5 rad/s, 10-13 s), plausibility guard on
agents:
  paper: {plausibility_guard: {enabled: true}}
