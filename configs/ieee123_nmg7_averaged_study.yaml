# The base of the shipped studies (docs/studies.md): the averaged paper case run for 20 s,
# so that a slow closing (T_com of 3 s, half the samples lost) still has time to happen;
# with the paper's settings every breaker is closed at 5.3 s.
extends: ieee123_nmg7_averaged.yaml
name: IEEE 123 NMG, 7 microgrids, averaged inverters, 20 s
time:
  duration_s: 20.0
