# A bus declared for on-demand shorts must be in the feeder.
extends: emt_base.yaml
fault_points: ["60", "6000"]
