#!/usr/bin/env bash
# Protection coordination over fault locations (docs/protection.md, "Coordination over fault
# locations"): runs configs/sweep_fault_coordination.yaml (every breaker closed, one short at
# 7.5 s held 0.5 s, 10 buses x SLG/LL/3ph, in-process, averaged inverters) and tabulates, per
# fault, each tie's largest one-cycle current while the fault was on (relay<b>.csv
# current_a, what its relay measured) and the time from inception to its trip
# (events.csv breaker_tripped, with the element from the relay's protection_trip), and the
# verdict against the selective answer: the ties of the faulted microgrid trip, no other.
#
# Usage: scripts/coordination_study.sh [NMG [OUT_DIR]]
#   NMG      the nmg binary (default build/default/bin/nmg)
#   OUT_DIR  where coordination.csv and coordination.md go (default: the sweep folder)
#   SWEEP_DIR (environment) the sweep folder (default: a new folder from mktemp); an
#            existing one is resumed (nmg sweep runs only what has no result)
#   JOBS     (environment) runs at once (default 1)
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
nmg="${1:-$repo/build/default/bin/nmg}"
sweep_dir="${SWEEP_DIR:-$(mktemp -d /tmp/coordination.XXXXXX)}"
out_dir="${2:-$sweep_dir}"
mkdir -p "$out_dir"
echo "sweep folder: $sweep_dir" >&2
"$nmg" sweep "$repo/configs/sweep_fault_coordination.yaml" --out "$sweep_dir" --jobs "${JOBS:-1}" >&2

fault_at_s=7.5
fault_until_s=8.0
# The layout's partition (docs/feeder.md) for the study's buses, and each microgrid's ties
# (the scenario's breakers: 1 13-18 MG1-MG2, 2 13-152 MG1-MG4, 3 18-135 MG2-MG3,
# 4 60-160 MG4-MG5, 5 72-76 MG5-MG6, 6 97-197 MG5-MG7).
mg_of() {
  case "$1" in
    7|13) echo 1 ;; 18|29) echo 2 ;; 135|49) echo 3 ;; 152|57|60) echo 4 ;;
    160|67|97) echo 5 ;; 76|87) echo 6 ;; 197|108) echo 7 ;; *) echo 0 ;;
  esac
}
ties_of() {
  case "$1" in 1) echo "1 2" ;; 2) echo "1 3" ;; 3) echo "3" ;; 4) echo "2 4" ;; 5) echo "4 5 6" ;; 6) echo "5" ;; 7) echo "6" ;; esac
}

csv="$out_dir/coordination.csv"
header="bus,mg,fault"
for b in 1 2 3 4 5 6; do header+=",i_tie${b}_a"; done
for b in 1 2 3 4 5 6; do header+=",trip_tie${b}_ms"; done
header+=",verdict"
echo "$header" > "$csv"

# sweep.csv: id, faults[0].short.bus, faults[0].short.phases, seed, status, ...
tail -n +2 "$sweep_dir/sweep.csv" | while IFS=, read -r id bus phases _seed status _rest; do
  run="$sweep_dir/runs/$id"
  if [[ "$status" != ok ]]; then echo "run $id ($bus $phases): $status" >&2; exit 1; fi
  mg=$(mg_of "$bus")
  row="$bus,$mg,$phases"
  for b in 1 2 3 4 5 6; do
    row+=","$(awk -F, -v from="$fault_at_s" -v to="$fault_until_s" '
      NR == 1 { for (c = 1; c <= NF; ++c) if ($c == "current_a") col = c; next }
      $2 >= from && $2 <= to && $col > max { max = $col }
      END { printf "%.0f", max }' "$run/relay$b.csv")
  done
  tripped=""
  for b in 1 2 3 4 5 6; do
    t=$(awk -F, -v b="breaker $b: protection" -v from="$fault_at_s" '
      $4 == "plant" && $5 == "breaker_tripped" && index($6, b) == 1 && $1 >= from { printf "%.0f", ($1 - from) * 1000; exit }' \
      "$run/events.csv")
    row+=",$t"
    [[ -n "$t" ]] && tripped+=" $b"
  done
  expected=" $(ties_of "$mg")"
  over="" under=""
  for b in $tripped; do [[ " $expected " == *" $b "* ]] || over+=" $b"; done
  for b in $expected; do [[ " $tripped " == *" $b "* ]] || under+=" $b"; done
  verdict=""
  [[ -n "$over" ]] && verdict="trips outside its zone:$over"
  [[ -n "$under" ]] && verdict="${verdict:+$verdict; }does not trip:$under"
  verdict="${verdict:-selective}"
  echo "$row,$verdict" >> "$csv"
done

# The same as a Markdown table: current (A) and trip time (ms) per tie.
awk -F, 'NR == 1 { next }
  NR == 2 { print "| bus (MG) | fault | 13-18 | 13-152 | 18-135 | 60-160 | 72-76 | 97-197 | verdict |";
            print "|---|---|---|---|---|---|---|---|---|" }
  { line = "| " $1 " (MG" $2 ") | " $3 " |"
    for (b = 0; b < 6; ++b) { i = $(4 + b); t = $(10 + b); line = line " " i (t != "" ? " **" t " ms**" : "") " |" }
    print line " " $16 " |" }' "$csv" > "$out_dir/coordination.md"
cat "$out_dir/coordination.md"
