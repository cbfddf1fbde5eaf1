# The EMT base on layouts/unequal_ratings.yaml.
extends: emt_base.yaml
layout: ../layouts/unequal_ratings.yaml
