# The IEEE 34 case on layouts/grid_switch_not_at_substation.yaml.
extends: ../../../configs/ieee34_nmg4_averaged.yaml
layout: ../layouts/grid_switch_not_at_substation.yaml
