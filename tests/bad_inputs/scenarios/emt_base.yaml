# The averaged-inverter paper case with its feeder reachable from here: the valid base of
# the EMT cases (relative paths in merged fields are taken from the variant's folder).
extends: ../../../configs/ieee123_nmg7_averaged.yaml
plant:
  emt:
    feeder: ../../../configs/ieee123/IEEE123Master.dss
