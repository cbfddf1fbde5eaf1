# MG2's inverter on bus 8, which is in MG1.
extends: emt_base.yaml
ibrs:
  - {id: 1, mg: 1, bus: "8",   p_star_kw: 380.4, q_star_kvar: 210.4}
  - {id: 2, mg: 2, bus: "8",   p_star_kw: 344.1, q_star_kvar: 188.8}
  - {id: 3, mg: 3, bus: "47",  p_star_kw: 689.0, q_star_kvar: 492.1}
  - {id: 4, mg: 4, bus: "64",  p_star_kw: 517.4, q_star_kvar: 314.3}
  - {id: 5, mg: 5, bus: "67",  p_star_kw: 344.7, q_star_kvar: 188.5}
  - {id: 6, mg: 6, bus: "76",  p_star_kw: 783.6, q_star_kvar: -272.5}
  - {id: 7, mg: 7, bus: "105", p_star_kw: 308.3, q_star_kvar: 166.0}
