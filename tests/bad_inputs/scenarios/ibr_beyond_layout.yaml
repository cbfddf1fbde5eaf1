# An eighth IBR: the layout has one per microgrid, seven.
extends: emt_base.yaml
ibrs:
  - {id: 8, p_star_kw: 100.0, q_star_kvar: 50.0}
