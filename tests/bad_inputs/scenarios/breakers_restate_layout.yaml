# The breakers are the layout's: the scenario may not list them again.
extends: emt_base.yaml
breakers:
  - {id: 1, name: "13-18", mg_a: 1, mg_b: 2}
