# Loss written in percent: it is a probability in [0, 1].
extends: ../../../configs/standin_7mg.yaml
communication:
  agent_link: {latency_ms: 0, jitter_ms: 0, loss: 5}
