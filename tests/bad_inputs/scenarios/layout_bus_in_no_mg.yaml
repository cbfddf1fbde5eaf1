# The EMT base on layouts/bus_in_no_mg.yaml.
extends: emt_base.yaml
layout: ../layouts/bus_in_no_mg.yaml
