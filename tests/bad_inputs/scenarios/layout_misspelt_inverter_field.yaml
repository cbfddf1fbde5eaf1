# The EMT base on layouts/misspelt_inverter_field.yaml.
extends: emt_base.yaml
layout: ../layouts/misspelt_inverter_field.yaml
