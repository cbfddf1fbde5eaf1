# The EMT base on layouts/transformer_voltage_off.yaml.
extends: emt_base.yaml
layout: ../layouts/transformer_voltage_off.yaml
