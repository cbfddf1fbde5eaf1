# A feeder whose load has a property the reader does not honour (vminpu).
extends: emt_base.yaml
plant:
  emt:
    feeder: ../feeders/load_vminpu.dss
