# Agent 4 freezes its samples at 4.5 s, before its MG connects (5.32 s without attack), and
# holds them for 3 s: its neighbours see an islanded MG4 while it joins them.
extends: base.yaml
name: attack, freeze during the closing cascade (agent 4, 4.5-7.5 s)
faults:
  - {falsify: agent4, at_s: 4.5, until_s: 7.5, freeze: true}
