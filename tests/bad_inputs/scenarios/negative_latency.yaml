# A per-link override with a negative latency.
extends: ../../../configs/standin_7mg.yaml
communication:
  links:
    - {from: 1, to: 2, latency_ms: -3}
