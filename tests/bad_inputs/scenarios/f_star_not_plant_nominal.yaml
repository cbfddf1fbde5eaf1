# The droop's f* must be the frequency the plant's inverters are built for (60 Hz).
extends: emt_base.yaml
agents:
  paper:
    droop: {f_star_hz: 50}
