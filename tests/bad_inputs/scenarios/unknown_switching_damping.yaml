# A switching damping that does not exist (the choices: critical_damping_adjustment, none).
extends: emt_base.yaml
plant:
  emt:
    switching_damping: cda
