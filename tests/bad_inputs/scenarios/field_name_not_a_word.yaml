# Braces typed twice: the second IBR's fields become a mapping where a field name should be.
extends: ../../../configs/standin_7mg.yaml
ibrs:
  - {id: 1, mg: 1}
  - {id: 2, {mg: 2}}
  - {id: 3, mg: 3}
  - {id: 4, mg: 4}
  - {id: 5, mg: 5}
  - {id: 6, mg: 6}
  - {id: 7, mg: 7}
