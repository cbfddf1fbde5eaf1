# The base of the T_com study (docs/studies.md): the 20 s study base with a consensus max age
# that a T_com of 3 s allows (the scenario refuses a max age at or below T_com). 6.5 s follows
# the base file's rule, one lost T_com sample plus 0.5 s, at the slowest T_com; without loss
# no sample gets older than T_com plus the latency, so the age never decides a lossless run.
extends: ieee123_nmg7_averaged_study.yaml
name: IEEE 123 NMG, 7 microgrids, averaged inverters, 20 s, consensus max age for T_com up to 3 s
agents:
  paper:
    consensus_max_age_ms: 6500
