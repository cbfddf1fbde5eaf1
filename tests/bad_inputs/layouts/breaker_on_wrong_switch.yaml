# Breaker 13-152 on Sw4, which joins 60 and 160.
extends: ../../../configs/ieee123/nmg7_layout.yaml
breakers:
  - {name: "13-18",  mg_a: mg1, mg_b: mg2, bus_a: "13", bus_b: "18",  switch_line: br13-18, series_on_line: l13}
  - {name: "13-152", mg_a: mg1, mg_b: mg4, bus_a: "13", bus_b: "152", switch_line: sw4}
  - {name: "18-135", mg_a: mg2, mg_b: mg3, bus_a: "18", bus_b: "135", switch_line: sw3}
  - {name: "60-160", mg_a: mg4, mg_b: mg5, bus_a: "60", bus_b: "160", switch_line: sw4}
  - {name: "72-76",  mg_a: mg5, mg_b: mg6, bus_a: "72", bus_b: "76",  switch_line: br72-76, series_on_line: l73}
  - {name: "97-197", mg_a: mg5, mg_b: mg7, bus_a: "97", bus_b: "197", switch_line: sw5}
