# A regulator tap beyond the +-16 steps of a 32-step regulator.
extends: emt_base.yaml
plant:
  emt:
    regulator_taps: "creg1a=40"
