# A second network of microgrids: the IEEE 34-node feeder (ieee34Mod1.dss, 24.9 kV) as four
# islanded microgrids, one 1 MVA grid-forming inverter each (docs/ieee34_nmg.md says why this
# feeder, why this partition and what differs from the IEEE 123 case). A choice of this
# project: no publication partitions IEEE 34 into microgrids.
#
# Loads, kW / kvar, as the file gives them at nominal voltage (each distributed load is half at
# each end of its segment in Mod1); the islands' served load is checked against them in
# tests/models/paper_scenario_test.cpp.
inverter_defaults:
  rating_kva: 1000          # as in the IEEE 123 case: every microgrid's load is below it
  transformer:              # delta on the inverter's side, grounded wye on the feeder's
    lv_kv: 0.48             # the inverters' 480 V
    hv_kv: 24.9             # the feeder's primary voltage
    x_percent: 5.0          # as the IEEE 123 case's units (a typical 1 MVA unit, chosen)
    r_percent: 0.5
microgrids:
  # The trunk from the substation to 854 with its laterals: 345 / 176, of which 152 kW is
  # single-phase on phase a (818-820-822). Regulator 1 (814-814r) lies inside it.
  - name: mg1
    buses: ["802", "806", "808", "810", "812", "814", "814r", "850", "816", "818", "820", "822",
            "824", "826", "828", "830", "854", "856"]
    inverter: {bus: "816"}  # load centre: mean line distance 50.7 kft to mg1's loads (824: 52.6)
  # Behind regulator 2: 832 to 848 with the two capacitors (750 kvar): 664 / 466.
  - name: mg2
    buses: ["852", "852r", "832", "858", "864", "834", "842", "844", "846", "848", "888"]
    inverter: {bus: "844"}  # 2.4 kft (834: 2.6); beside the 405 kW load S844
  # The 860-836-840-862-838 branch: 310 / 183.
  - name: mg3
    buses: ["860", "836", "840", "862", "838"]
    inverter: {bus: "860"}  # 1.5 kft (836: 1.9)
  # The 4.16 kV branch behind XFM1 (in mg2): the 450 kW delta load S890, 450 / 225.
  - name: mg4
    buses: ["890"]
    inverter:
      bus: "890"
      transformer: {hv_kv: 4.16}   # the branch's voltage
# The feeder has no switches: every breaker is new, in series with a line at its bus_a end (the
# line keeps its impedance and goes with mg_b). 854-852 sits at the 36.8 kft line L27's
# upstream end, 834-860 on L17, 888-890 on the 4.16 kV line L32.
breakers:
  - {name: "854-852", mg_a: mg1, mg_b: mg2, bus_a: "854", bus_b: "852", switch_line: br854-852, series_on_line: l27}
  - {name: "834-860", mg_a: mg2, mg_b: mg3, bus_a: "834", bus_b: "860", switch_line: br834-860, series_on_line: l17}
  - {name: "888-890", mg_a: mg2, mg_b: mg4, bus_a: "888", bus_b: "890", switch_line: br888-890, series_on_line: l32}
# A new grid switch at 800, in series with L1 (800-802): open, the NMG is islanded.
grid_switch: {switch_line: sw_grid, series_on_line: l1, at_bus: "800", closed: false}
substation_buses: ["sourcebus", "800"]   # the 69 kV source and the substation transformer SubXF
communication: {graph: mg_adjacency}      # a star: mg2 is every other microgrid's neighbour
