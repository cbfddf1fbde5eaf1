# rating in kW instead of rating_kva: an unknown field, never silently ignored.
extends: ../../../configs/standin_7mg.yaml
ibrs:
  - {id: 1, mg: 1, rating_kw: 1000}
  - {id: 2, mg: 2}
  - {id: 3, mg: 3}
  - {id: 4, mg: 4}
  - {id: 5, mg: 5}
  - {id: 6, mg: 6}
  - {id: 7, mg: 7}
