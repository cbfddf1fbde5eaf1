# The stand-in plant has no circuit to take an on-demand short.
extends: ../../../configs/standin_7mg.yaml
fault_points: ["60"]
