# While the breakers are closing (3.27, 4.12 and, MG4's two, 5.32 s without attack): agent 4
# adds 0.2 rad (11.5 deg) to the PCC angle it sends, which eq. (8) aligns its neighbours to.
extends: base.yaml
name: attack, falsify offset during the closing cascade (agent 4 theta + 0.2 rad, 3-6 s)
faults:
  - {falsify: agent4, at_s: 3.0, until_s: 6.0, field: theta, offset: 0.2}
