# Staged attacks on the paper's case (docs/attacks.md): the averaged variant run for 30 s,
# so that every breaker has closed (5.32 s) and the NMG has settled before the attacks at
# 10 s, and there are 17 s after their end to see whether it recovers. Each attack file
# extends this one; this file alone is the run without attack they are compared with.
extends: ../ieee123_nmg7_averaged.yaml
name: IEEE 123 NMG, 7 microgrids, averaged, 30 s (attack baseline)
time:
  duration_s: 30.0
