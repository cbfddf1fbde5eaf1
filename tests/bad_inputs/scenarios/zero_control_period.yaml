# A zero control period.
extends: ../../../configs/standin_7mg.yaml
time:
  control_period_ms: 0
