# The plant's feeder cut off in the middle of a line definition.
extends: emt_base.yaml
plant:
  emt:
    feeder: ../feeders/truncated_master.dss
