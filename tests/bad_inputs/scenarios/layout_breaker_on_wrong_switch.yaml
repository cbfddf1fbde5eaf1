# The EMT base on layouts/breaker_on_wrong_switch.yaml.
extends: emt_base.yaml
layout: ../layouts/breaker_on_wrong_switch.yaml
