# 7 us does not divide 11.1 ms: the plant could not stop on a control tick.
extends: ../../../configs/standin_7mg.yaml
time:
  emt_step_us: 7
