# The paper's case (ieee123_nmg7.yaml) with an electrical fault once every breaker is
# closed (issue 13): a single line-to-ground short on phase a of bus 60 at 8.0 s,
# cleared 100 ms later (six cycles: a typical feeder breaker's clearing time), 20 s run.
# The fault resistances are a choice: 0.01 ohm in the phase path, 0.1 ohm to ground (a
# low-resistance fault, so the inverters' current limits decide the fault current, not
# the resistance). Only what differs from the base file is written here (docs/scenario.md,
# "extends"); docs/faults.md lists the short's fields.
extends: ieee123_nmg7.yaml
name: IEEE 123 NMG, 7 microgrids, single line-to-ground fault at bus 60
time:
  duration_s: 20.0
faults:
  - {short: {bus: "60", phases: ag, r_ohm: 0.01, r_ground_ohm: 0.1}, at_s: 8.0, until_s: 8.1}
