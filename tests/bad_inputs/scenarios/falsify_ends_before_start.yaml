# A staged attack whose window ends before it starts.
extends: ../../../configs/standin_7mg.yaml
faults:
  - {falsify: agent4, at_s: 3.0, until_s: 2.0, field: omega_secondary, offset: 0.5}
