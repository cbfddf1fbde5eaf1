# Protection coordination over fault locations (docs/protection.md): with all six ties
# closed, which relays trip and how fast for a short in every microgrid (MG1-MG3 at a tie bus
# and inside, MG4 at its tie bus 152, MG5-MG7 inside), single line-to-ground, line-to-line
# and three-phase. 10 buses x 3 faults = 30 in-process runs of 8.1 s (averaged inverters),
# about 15 s each on an idle 2-core machine (45 s under load).
#   scripts/coordination_study.sh            # runs this sweep and writes the table
name: fault coordination over locations
base: ieee123_nmg7_coordination.yaml
mode: in-process
seeds: 1
timeout_s: 600
vary:
  # MG1: 7, 13 | MG2: 18, 29 | MG3: 135, 49 | MG4: 152 | MG5: 67 | MG6: 87 | MG7: 108
  faults[0].short.bus: ["7", "13", "18", "29", "135", "49", "152", "67", "87", "108"]
  faults[0].short.phases: [ag, bc, abc]
