# MG4's transformer rated 24.9 kV on its 4.16 kV PCC bus.
extends: ../../../configs/ieee123/nmg7_layout.yaml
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
    inverter: {bus: "64", transformer: {hv_kv: 24.9}}            # 0.91 kft (63: 0.93)
  - name: mg5                # loads 360 / 180
    buses: ["67", "68", "69", "70", "71", "72", "73", "74", "75", "160", "160r", "450", "97", "98", "99", "100"]
    inverter: {bus: "67"}            # 0.86 kft (97: 0.95)
  - name: mg6                # loads 745 / 430
    buses: ["76", "77", "78", "79", "80", "81", "82", "83", "84", "85", "86", "87", "88", "89", "90", "91", "92", "93", "94", "95", "96"]
    inverter: {bus: "76"}            # 1.04 kft (77: 1.18); where 72-76's line lands, beside the 245 kW delta load S76
  - name: mg7                # loads 320 / 160
    buses: ["101", "102", "103", "104", "105", "106", "107", "108", "109", "110", "111", "112", "113", "114", "197", "300"]
    inverter: {bus: "105"}           # 1.07 kft (108: 1.11)
