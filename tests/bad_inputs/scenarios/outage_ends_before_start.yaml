# An outage window written [end, start].
extends: ../../../configs/standin_7mg.yaml
communication:
  relay_link: {outages_s: [[3.0, 2.0]]}
