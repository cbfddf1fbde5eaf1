# An explicit communication graph in two pieces: {1, 2, 3} and {4, 5, 6, 7}.
extends: ../../../configs/standin_7mg.yaml
communication:
  graph: explicit
  edges: [[1, 2], [2, 3], [4, 5], [5, 6], [5, 7]]
