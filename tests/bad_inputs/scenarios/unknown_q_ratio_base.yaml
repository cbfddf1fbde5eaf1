# Eq. (7)'s Q_i* is the connected share or the rating, nothing else.
extends: emt_base.yaml
agents:
  paper:
    dapi: {q_ratio_base: islanded}
