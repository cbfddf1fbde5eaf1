# An IBR's bus is the layout's: the scenario gives only its setpoints.
extends: emt_base.yaml
ibrs:
  - {id: 1, bus: "8", p_star_kw: 380.4, q_star_kvar: 210.4}
