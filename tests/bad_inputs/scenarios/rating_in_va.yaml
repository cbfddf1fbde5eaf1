# An IBR rating written in VA into a kVA field (1 GVA).
extends: ../../../configs/standin_7mg.yaml
ibrs:
  - {id: 1, mg: 1, rating_kva: 1000000000}
  - {id: 2, mg: 2}
  - {id: 3, mg: 3}
  - {id: 4, mg: 4}
  - {id: 5, mg: 5}
  - {id: 6, mg: 6}
  - {id: 7, mg: 7}
