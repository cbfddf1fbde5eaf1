# The paper's agents need each IBR's islanded setpoints; IBR 4 has none.
extends: emt_base.yaml
ibrs:
  - {id: 1, p_star_kw: 380.4, q_star_kvar: 210.4}
  - {id: 2, p_star_kw: 344.1, q_star_kvar: 188.8}
  - {id: 3, p_star_kw: 689.0, q_star_kvar: 492.1}
  - {id: 5, p_star_kw: 344.7, q_star_kvar: 188.5}
  - {id: 6, p_star_kw: 783.6, q_star_kvar: -272.5}
  - {id: 7, p_star_kw: 308.3, q_star_kvar: 166.0}
