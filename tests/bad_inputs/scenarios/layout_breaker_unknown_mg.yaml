# The EMT base on layouts/breaker_unknown_mg.yaml.
extends: emt_base.yaml
layout: ../layouts/breaker_unknown_mg.yaml
