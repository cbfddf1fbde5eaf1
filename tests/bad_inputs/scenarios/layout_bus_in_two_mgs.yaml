# The EMT base on layouts/bus_in_two_mgs.yaml.
extends: emt_base.yaml
layout: ../layouts/bus_in_two_mgs.yaml
