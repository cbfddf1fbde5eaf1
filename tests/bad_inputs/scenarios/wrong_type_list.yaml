# A list field given as one mapping.
extends: ../../../configs/standin_7mg.yaml
microgrids: {id: 1, name: MG1}
