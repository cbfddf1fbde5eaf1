# Agent 4 sends, for 3 s, its last genuine sample from before 10 s over and over.
extends: base.yaml
name: attack, freeze (agent 4 samples held from 10 s to 13 s)
faults:
  - {falsify: agent4, at_s: 10.0, until_s: 13.0, freeze: true}
