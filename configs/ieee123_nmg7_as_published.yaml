# The main job (ieee123_nmg7.yaml) with the paper's scheme exactly as published: no tie
# voltage matching in the agents and no voltage check across the breakers in the relays
# (both additions of this project, docs/control.md). Its closings show why they were added:
# with every PCC at V*, the ends of tie 72-76 differ by 4.2 % in positive sequence
# (docs/results.md, "Closing records").
extends: ieee123_nmg7.yaml
name: IEEE 123 NMG, 7 microgrids, the paper's scheme as published
agents:
  paper:
    tie_matching: {enabled: false}
relays:
  paper:
    tie_voltage_check: {max_difference_percent: 0}
