# A link override between IBRs that are no communication neighbours (MG1 and MG7 share no breaker).
extends: ../../../configs/standin_7mg.yaml
communication:
  links:
    - {from: 1, to: 7, latency_ms: 20}
