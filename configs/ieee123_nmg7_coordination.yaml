# The base of the protection coordination study (sweep_fault_coordination.yaml,
# docs/protection.md "Coordination over fault locations"): the averaged paper case, every
# breaker closed by 6.40 s (docs/results.md), then one short at 7.5 s held 0.5 s, long enough for the
# inverse-time elements (0.3-0.5 s at 3-10 x pickup) as well as the definite-time ones,
# unless a trip isolates it first. 0.01 ohm in each faulted phase and none to ground (the
# sweep changes the bus and the phases; an r_ground_ohm would not fit the faults without g).
extends: ieee123_nmg7_averaged.yaml
name: IEEE 123 NMG, 7 microgrids, averaged, one short at 6 s (coordination study)
time:
  duration_s: 8.1
faults:
  - {short: {bus: "60", phases: ag, r_ohm: 0.01}, at_s: 7.5, until_s: 8.0}
