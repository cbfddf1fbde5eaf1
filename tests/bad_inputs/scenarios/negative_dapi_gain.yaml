# A negative xi turns eq. (7)'s voltage restoration into a divergence.
extends: emt_base.yaml
agents:
  paper:
    dapi: {xi: -0.05}
