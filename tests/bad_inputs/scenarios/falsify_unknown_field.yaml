# A staged attack on a field the consensus sample does not have (its unit suffix written too).
extends: ../../../configs/standin_7mg.yaml
faults:
  - {falsify: agent4, at_s: 2.0, until_s: 3.0, field: omega_secondary_rad_s, offset: 0.5}
