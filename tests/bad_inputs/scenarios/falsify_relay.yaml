# A staged attack on a relay: relays send no consensus samples.
extends: ../../../configs/standin_7mg.yaml
faults:
  - {falsify: relay2, at_s: 2.0, until_s: 3.0, field: q_ratio, scale: 2}
