# The EMT base on layouts/breaker_on_unknown_line.yaml.
extends: emt_base.yaml
layout: ../layouts/breaker_on_unknown_line.yaml
