# A number field given as text.
extends: ../../../configs/standin_7mg.yaml
time:
  duration_s: ten
