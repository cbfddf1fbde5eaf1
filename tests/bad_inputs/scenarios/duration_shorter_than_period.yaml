# A run shorter than one control period has no tick.
extends: ../../../configs/standin_7mg.yaml
time: {duration_s: 0.005}
