# The unit suffix forgotten: control_period instead of control_period_ms.
extends: ../../../configs/standin_7mg.yaml
time:
  control_period: 11.1
