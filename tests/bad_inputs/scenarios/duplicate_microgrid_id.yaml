# Two microgrids with id 2 (a copied line not renumbered).
extends: ../../../configs/standin_7mg.yaml
microgrids:
  - {id: 1, name: MG1}
  - {id: 2, name: MG2}
  - {id: 2, name: MG3}
  - {id: 4, name: MG4}
  - {id: 5, name: MG5}
  - {id: 6, name: MG6}
  - {id: 7, name: MG7}
