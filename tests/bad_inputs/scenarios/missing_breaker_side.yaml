# A breaker with only one side given.
extends: ../../../configs/standin_7mg.yaml
breakers:
  - {id: 1, name: "13-18", mg_a: 1, mg_b: 2}
  - {id: 2, name: "13-152", mg_a: 1}
