# The network of seven microgrids on the IEEE 123-node feeder (BRIEF section 3; an assumption:
# the paper's partition, its ref. [17], is not available). Read by every process of a scenario
# that names it (`layout:`), by `nmg served-load` and by `nmg export-network --layout`; checked
# against the scenario's feeder by `nmg validate` (docs/feeder.md, "The NMG layout").
# Microgrid k has id k + 1 and so has its IBR; breaker k has id k + 1 on the breaker topic.
#
# Every microgrid's inverter unless it says otherwise:
inverter_defaults:
  rating_kva: 1000          # BRIEF section 3: 1 MVA, 480 V grid-forming inverters
  transformer:              # delta on the inverter's side, grounded wye on the feeder's (docs/feeder.md)
    lv_kv: 0.48             # BRIEF: the inverters' 480 V
    hv_kv: 4.16             # the IEEE 123 feeder's primary voltage
    x_percent: 5.0          # leakage reactance on the rating: a typical 1 MVA pad-mount unit (chosen)
    r_percent: 0.5          # total winding resistance, half on each winding (chosen)
# Buses of each microgrid (the order is kept as written): BRIEF section 3's table (its loads, kW / kvar, are checked in
# tests/feeder/nmg_layout_test.cpp). Inverter bus (PCC): the microgrid's three-phase 4.16 kV
# bus with the smallest load-weighted mean line distance to its loads, along the feeder with
# the breakers open (docs/feeder.md, "PCC buses").
microgrids:
  - name: mg1                # loads 400 / 200
    buses: ["1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12", "13", "14", "15", "16", "17", "149", "9r", "34"]
    inverter: {bus: "8"}             # load centre: mean line distance 0.73 kft to MG1's loads (runner-up 7, 0.75)
  - name: mg2                # loads 360 / 180
    buses: ["18", "19", "20", "21", "22", "23", "24", "25", "26", "27", "28", "29", "30", "31", "32", "33", "25r", "250"]
    inverter: {bus: "25"}            # 0.86 kft (23: 0.89); RG3's input, so RG3 regulates the 25r laterals
  - name: mg3                # loads 755 / 470
    buses: ["35", "36", "37", "38", "39", "40", "41", "42", "43", "44", "45", "46", "47", "48", "49", "50", "51", "135", "151"]
    inverter: {bus: "47"}            # 0.51 kft (48: 0.58)
  - name: mg4                # loads 550 / 300
    buses: ["52", "53", "54", "55", "56", "57", "58", "59", "60", "61", "62", "63", "64", "65", "66", "152", "61s", "610"]
    inverter: {bus: "64"}            # 0.91 kft (63: 0.93)
  - name: mg5                # loads 360 / 180
    buses: ["67", "68", "69", "70", "71", "72", "73", "74", "75", "160", "160r", "450", "97", "98", "99", "100"]
    inverter: {bus: "67"}            # 0.86 kft (97: 0.95)
  - name: mg6                # loads 745 / 430
    buses: ["76", "77", "78", "79", "80", "81", "82", "83", "84", "85", "86", "87", "88", "89", "90", "91", "92", "93", "94", "95", "96"]
    inverter: {bus: "76"}            # 1.04 kft (77: 1.18); where 72-76's line lands, beside the 245 kW delta load S76
  - name: mg7                # loads 320 / 160
    buses: ["101", "102", "103", "104", "105", "106", "107", "108", "109", "110", "111", "112", "113", "114", "197", "300"]
    inverter: {bus: "105"}           # 1.07 kft (108: 1.11)
# Between microgrids, all open at the start (BRIEF section 3). 13-18 and 72-76 are new breakers
# in series with lines L13 and L73 at their bus_a end (the lines keep their impedance); the
# others are the feeder's switches Sw2-Sw5. The order is the breaker ids 1-6 (the brief's).
breakers:
  - {name: "13-18",  mg_a: mg1, mg_b: mg2, bus_a: "13", bus_b: "18",  switch_line: br13-18, series_on_line: l13}
  - {name: "13-152", mg_a: mg1, mg_b: mg4, bus_a: "13", bus_b: "152", switch_line: sw2}
  - {name: "18-135", mg_a: mg2, mg_b: mg3, bus_a: "18", bus_b: "135", switch_line: sw3}
  - {name: "60-160", mg_a: mg4, mg_b: mg5, bus_a: "60", bus_b: "160", switch_line: sw4}
  - {name: "72-76",  mg_a: mg5, mg_b: mg6, bus_a: "72", bus_b: "76",  switch_line: br72-76, series_on_line: l73}
  - {name: "97-197", mg_a: mg5, mg_b: mg7, bus_a: "97", bus_b: "197", switch_line: sw5}
# The feeder's normally-open ties (IEEE123Switches.dss ends them on dummy buses 300_open and
# 94_open; they are landed on their real buses so that a scenario could close them).
ties:
  - {switch_line: sw7, bus_a: "151", bus_b: "300"}
  - {switch_line: sw8, bus_a: "54", bus_b: "94"}
grid_switch: {switch_line: sw1, closed: false}   # open: the NMG is islanded (paper Sec. IV)
substation_buses: ["150", "150r"]                # behind Sw1: the source and regulator RG1
# The agents' neighbours: microgrids that share a breaker (an assumption: the paper shows no
# graph). `graph: explicit` with `edges: [[mg1, mg2], ...]` names them instead.
communication: {graph: mg_adjacency}
