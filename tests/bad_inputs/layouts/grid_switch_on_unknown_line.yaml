# The IEEE 34 layout's new grid switch in series with a line the feeder does not have.
extends: ../../../configs/ieee34/nmg4_layout.yaml
grid_switch: {switch_line: sw_grid, series_on_line: l999, at_bus: "800"}
