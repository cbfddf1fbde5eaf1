# A feeder whose load has a property the reader does not honour (kVA).
extends: emt_base.yaml
plant:
  emt:
    feeder: ../feeders/load_kva.dss
