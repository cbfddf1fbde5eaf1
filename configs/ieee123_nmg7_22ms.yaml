# Issue 5's variant at a 22.2 ms primary and secondary control step: the paper found the
# NMG unstable after the closings at this step (Sec. IV). docs/results.md reports ours.
extends: ieee123_nmg7.yaml
name: IEEE 123 NMG, 7 microgrids, 22.2 ms control step
time:
  control_period_ms: 22.2   # 4440 EMT steps of 5 us
