# A bus declared twice for on-demand shorts.
extends: ../../../configs/standin_7mg.yaml
fault_points: ["60", "60"]
