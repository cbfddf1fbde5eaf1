# A replay whose recording would start after the attack does.
extends: ../../../configs/standin_7mg.yaml
faults:
  - {falsify: agent4, at_s: 2.0, until_s: 3.0, replay_from_s: 2.5}
