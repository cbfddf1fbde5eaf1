# A feeder with a PV system added: not an element the EMT plant models.
extends: emt_base.yaml
plant:
  emt:
    feeder: ../feeders/pv_system.dss
