# Breaker 13-18 said to join MG1 and MG3; in the plant's layout it joins MG1 and MG2, so the
# relays and agents would act on another topology than the plant's.
extends: emt_base.yaml
breakers:
  - {id: 1, name: "13-18",  mg_a: 1, mg_b: 3}
  - {id: 2, name: "13-152", mg_a: 1, mg_b: 4}
  - {id: 3, name: "18-135", mg_a: 2, mg_b: 3}
  - {id: 4, name: "60-160", mg_a: 4, mg_b: 5}
  - {id: 5, name: "72-76",  mg_a: 5, mg_b: 6}
  - {id: 6, name: "97-197", mg_a: 5, mg_b: 7}
