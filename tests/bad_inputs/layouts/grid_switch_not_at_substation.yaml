# The IEEE 34 layout's new grid switch put at 802, a bus of mg1, not at the substation's 800.
extends: ../../../configs/ieee34/nmg4_layout.yaml
grid_switch: {switch_line: sw_grid, series_on_line: l2, at_bus: "802"}
