# An explicit communication graph that leaves MG7 out: phase consensus needs a connected graph.
extends: ../../../configs/ieee123/nmg7_layout.yaml
communication:
  graph: explicit
  edges: [[mg1, mg2], [mg1, mg4], [mg2, mg3], [mg4, mg5], [mg5, mg6]]
