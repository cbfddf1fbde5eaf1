# The plant's feeder cut off inside a bracket.
extends: emt_base.yaml
plant:
  emt:
    feeder: ../feeders/truncated_bracket.dss
