# Issue 5's variant without DAPI: the main job with the distributed-averaging terms of
# eqs. (6)-(7) off after connection (a = b = 0), so each IBR keeps only the decentralized
# secondary regulation it runs while islanded (eta, xi: frequency and voltage integral
# action on its own measurements), the comparison of Simpson-Porco et al. (2015).
# Phase consensus (eq. 8, d) still synchronizes the islands. docs/results.md compares it.
extends: ieee123_nmg7.yaml
name: IEEE 123 NMG, 7 microgrids, without DAPI (decentralized secondary)
agents:
  paper:
    dapi: {a_gain: 0.0, b_gain_v: 0.0}
