# The EMT base on layouts/inverter_single_phase_bus.yaml.
extends: emt_base.yaml
layout: ../layouts/inverter_single_phase_bus.yaml
