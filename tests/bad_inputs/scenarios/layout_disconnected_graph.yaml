# The EMT base on layouts/disconnected_graph.yaml.
extends: emt_base.yaml
layout: ../layouts/disconnected_graph.yaml
