# A required field left empty (YAML null): as good as missing.
extends: ../../../configs/standin_7mg.yaml
name:
