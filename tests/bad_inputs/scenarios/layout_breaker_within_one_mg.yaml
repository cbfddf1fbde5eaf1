# The EMT base on layouts/breaker_within_one_mg.yaml.
extends: emt_base.yaml
layout: ../layouts/breaker_within_one_mg.yaml
