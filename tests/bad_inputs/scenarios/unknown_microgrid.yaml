# A breaker to microgrid 8 of a 7-microgrid scenario.
extends: ../../../configs/standin_7mg.yaml
breakers:
  - {id: 1, name: "13-18", mg_a: 1, mg_b: 8}
