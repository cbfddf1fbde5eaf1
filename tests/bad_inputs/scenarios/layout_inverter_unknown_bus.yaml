# The EMT base on layouts/inverter_unknown_bus.yaml.
extends: emt_base.yaml
layout: ../layouts/inverter_unknown_bus.yaml
