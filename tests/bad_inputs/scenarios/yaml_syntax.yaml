# A flow mapping never closed.
extends: ../../../configs/standin_7mg.yaml
time: {duration_s: 2.0
seed: 3
