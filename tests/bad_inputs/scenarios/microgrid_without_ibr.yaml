# An eighth microgrid that nothing forms.
extends: ../../../configs/standin_7mg.yaml
microgrids:
  - {id: 1, name: MG1}
  - {id: 2, name: MG2}
  - {id: 3, name: MG3}
  - {id: 4, name: MG4}
  - {id: 5, name: MG5}
  - {id: 6, name: MG6}
  - {id: 7, name: MG7}
  - {id: 8, name: MG8}
