# The IEEE 34 case on layouts/grid_switch_on_unknown_line.yaml.
extends: ../../../configs/ieee34_nmg4_averaged.yaml
layout: ../layouts/grid_switch_on_unknown_line.yaml
