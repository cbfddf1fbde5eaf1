# DDS domain ids stop at 232.
extends: ../../../configs/standin_7mg.yaml
dds: {domain_id: 250}
