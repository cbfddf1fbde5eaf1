# A bridge model name that does not exist.
extends: emt_base.yaml
plant:
  emt:
    bridge: average
