# Protection coordination over fault locations (docs/protection.md): with all six ties
# closed, which relays trip and how fast for a short in every microgrid, at a tie bus and
# inside, single line-to-ground, line-to-line and three-phase. 16 buses x 3 faults = 48
# in-process runs of 8.1 s (averaged inverters), a few seconds each.
#   scripts/coordination_study.sh            # runs this sweep and writes the table
name: fault coordination over locations
base: ieee123_nmg7_coordination.yaml
mode: in-process
seeds: 1
timeout_s: 600
vary:
  # MG1: 7, 13 | MG2: 18, 29 | MG3: 135, 49 | MG4: 152, 57, 60 | MG5: 160, 67, 97 | MG6: 76, 87 | MG7: 197, 108
  faults[0].short.bus: ["7", "13", "18", "29", "135", "49", "152", "57", "60", "160", "67", "97", "76", "87", "197", "108"]
  faults[0].short.phases: [ag, bc, abc]
