# The EMT base on layouts/breaker_side_in_other_mg.yaml.
extends: emt_base.yaml
layout: ../layouts/breaker_side_in_other_mg.yaml
