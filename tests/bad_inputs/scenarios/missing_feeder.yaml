# The feeder path written relative to the working folder instead of this file.
extends: emt_base.yaml
plant:
  emt:
    feeder: configs/ieee123/IEEE123Master.dss
