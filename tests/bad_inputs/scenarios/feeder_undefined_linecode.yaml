# The plant's feeder with a new line of an undefined line code.
extends: emt_base.yaml
plant:
  emt:
    feeder: ../feeders/undefined_linecode.dss
