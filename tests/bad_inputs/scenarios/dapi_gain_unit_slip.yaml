# b in mV per unit Q ratio (1000x the default) is a unit slip, not a tuning.
extends: emt_base.yaml
agents:
  paper:
    dapi: {b_gain_v: 5000}
