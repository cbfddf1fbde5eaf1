# Agent 4 replays, for 3 s, the whole samples it sent from 1 s on: those of its islanded
# black start (Omega, Q/Q*, theta and frequency of an MG not yet connected).
extends: base.yaml
name: attack, replay (agent 4 samples of 1-4 s, at 10-13 s)
faults:
  - {falsify: agent4, at_s: 10.0, until_s: 13.0, replay_from_s: 1.0}
