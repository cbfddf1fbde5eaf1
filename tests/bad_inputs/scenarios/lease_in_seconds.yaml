# The liveliness lease written in seconds into a millisecond field.
extends: ../../../configs/standin_7mg.yaml
dds:
  lease_ms: 2
