# Consensus comes every T_com = 1 s: a 900 ms age limit makes every sample stale
# before the next one arrives, and the consensus sums would drop every neighbour.
extends: emt_base.yaml
agents:
  paper:
    consensus_max_age_ms: 900
