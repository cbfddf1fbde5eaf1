# The EMT base on layouts/inverter_in_other_mg.yaml.
extends: emt_base.yaml
layout: ../layouts/inverter_in_other_mg.yaml
