#!/usr/bin/env bash
# The reactive-power trade-off of eq. (7) (paper: Al-Karsani & Khanbaghi, DAPI secondary
# control): how the b-term's weight b_gain_v and the voltage gain xi trade Q sharing
# against voltage regulation, on the averaged paper case configs/ieee123_nmg7_averaged.yaml.
#
# Usage: scripts/q_tradeoff_sweep.sh [NMG [OUT_DIR [DURATION_S]]]
#   NMG        the nmg binary (default build/default/bin/nmg)
#   OUT_DIR    where q_tradeoff.csv and q_tradeoff.png go (default docs/figures)
#   DURATION_S simulated seconds per run (default 30)
#   RUNS_DIR   (environment) where the run folders go, one per variant (default: a new
#              folder from mktemp; its path is printed). Earlier outputs in a variant's
#              folder are removed by nmg run itself.
#
# Variants (each a scenario that `extends:` the averaged case, written to RUNS_DIR/scenarios,
# with an absolute feeder path since plant.emt.feeder is relative to the scenario file):
#   b_gain_v in {0, 0.5, 1, 2, 5, 10} at xi = 0.05 (Table II's xi);
#   xi in {0.02, 0.05, 0.1, 0.2} at b_gain_v = 1 (the b = 1, xi = 0.05 run is shared);
#   no DAPI: a_gain = b_gain_v = 0 (decentralized secondary only, docs/results.md);
#   droop only: dapi.enabled = false (no secondary control at all);
#   rated: b_gain_v = 1 with q_ratio_base: rated (Q_i/S_rated in eq. 7, the earlier reading).
# Every run is in-process (nmg run SCENARIO --out DIR --in-process --quiet): deterministic,
# the same time series as the 15-process DDS run. About 15 s of wall time per 30 s run on
# the 2-core machine; 12 runs.
#
# The CSV has one row per variant: the variant's parameters, then from its summary.json
# q_share_error, q_circulating_var, p_share_error, p_share_error_rated, p_circulating_w,
# v_dev_pu_max_after_connection, v_dev_pu_max_final, freq_dev_hz_final,
# all_breakers_closed_time_s, closings_flagged, stable (empty where the metric is null), then
# the run's wall time (s, measured by this script around nmg run).
# The PNG (gnuplot, pngcairo) plots q_share_error against the voltage deviation in % of V*,
# one labelled point per variant: left v_dev_pu_max_after_connection (the max from 1 s after
# the last closing to the end, so it holds the tail of that closing's transient; a run whose
# breakers never all close has none and is left out), right v_dev_pu_max_final (the last
# second: the steady state of the trade-off).
#
# Exits non-zero if a run fails, a summary lacks a field, or the plot fails.
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
nmg="${1:-$repo/build/default/bin/nmg}"
out="${2:-$repo/docs/figures}"
duration="${3:-30}"
runs="${RUNS_DIR:-$(mktemp -d /tmp/q_tradeoff.XXXXXX)}"

[[ -x "$nmg" ]] || { echo "q_tradeoff_sweep: $nmg is not an executable (build it: cmake --build build/default --target nmg)" >&2; exit 2; }
[[ "$duration" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "q_tradeoff_sweep: duration '$duration' is not a number of seconds" >&2; exit 2; }
command -v python3 >/dev/null || { echo "q_tradeoff_sweep: python3 is needed to read summary.json" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "q_tradeoff_sweep: gnuplot is needed (scripts/install_deps.sh)" >&2; exit 2; }
nmg="$(cd "$(dirname "$nmg")" && pwd)/$(basename "$nmg")"
mkdir -p "$out" "$runs/scenarios"
out="$(cd "$out" && pwd)"

base="$repo/configs/ieee123_nmg7_averaged.yaml"
feeder="$repo/configs/ieee123/IEEE123Master.dss"
csv="$out/q_tradeoff.csv"
png="$out/q_tradeoff.png"

# id | group | b_gain_v | xi | label | dapi overrides (YAML flow map)
variants=(
  "b0|b_sweep|0|0.05|b=0|{b_gain_v: 0, xi: 0.05}"
  "b0.5|b_sweep|0.5|0.05|b=0.5|{b_gain_v: 0.5, xi: 0.05}"
  "b1|b_sweep|1|0.05|b=1|{b_gain_v: 1, xi: 0.05}"
  "b2|b_sweep|2|0.05|b=2|{b_gain_v: 2, xi: 0.05}"
  "b5|b_sweep|5|0.05|b=5|{b_gain_v: 5, xi: 0.05}"
  "b10|b_sweep|10|0.05|b=10|{b_gain_v: 10, xi: 0.05}"
  "xi0.02|xi_sweep|1|0.02|xi=0.02|{b_gain_v: 1, xi: 0.02}"
  "xi0.1|xi_sweep|1|0.1|xi=0.1|{b_gain_v: 1, xi: 0.1}"
  "xi0.2|xi_sweep|1|0.2|xi=0.2|{b_gain_v: 1, xi: 0.2}"
  "no_dapi|no_dapi|0|0.05|no DAPI|{a_gain: 0, b_gain_v: 0}"
  "droop_only|droop_only|0|0|droop only|{enabled: false}"
  "rated_b1|rated|1|0.05|rated b=1|{b_gain_v: 1, xi: 0.05, q_ratio_base: rated}"
)

fields="q_share_error q_circulating_var p_share_error p_share_error_rated p_circulating_w v_dev_pu_max_after_connection v_dev_pu_max_final freq_dev_hz_final all_breakers_closed_time_s closings_flagged stable"
echo "variant,group,b_gain_v,xi,label,duration_s,${fields// /,},wall_time_s" > "$csv.tmp"
echo "q_tradeoff_sweep: ${#variants[@]} runs of ${duration} s, run folders in $runs"

for v in "${variants[@]}"; do
  IFS='|' read -r id group b xi label dapi <<< "$v"
  scenario="$runs/scenarios/$id.yaml"
  cat > "$scenario" <<EOF
extends: $base
name: "q_tradeoff $label"
time: {duration_s: $duration}
plant: {emt: {feeder: $feeder}}
agents: {paper: {dapi: $dapi}}
EOF
  dir="$runs/$id"
  start=$(date +%s.%N)
  if ! "$nmg" run "$scenario" --out "$dir" --in-process --quiet; then
    echo "q_tradeoff_sweep: run $id failed (scenario $scenario, folder $dir)" >&2
    exit 1
  fi
  wall=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$start" "$(date +%s.%N)")
  # One CSV row from summary.json; a missing field is an error, a null one an empty cell.
  row=$(python3 - "$dir/summary.json" $fields <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
if not s.get("completed"):
    sys.exit(f"{sys.argv[1]}: run not completed: {s.get('incomplete_reason')}")
cells = []
for f in sys.argv[2:]:
    if f not in s:
        sys.exit(f"{sys.argv[1]}: no field {f}")
    x = s[f]
    if x is None:
        cells.append("")
    elif isinstance(x, bool):
        cells.append("true" if x else "false")
    elif isinstance(x, list):
        cells.append(str(len(x)))
    elif isinstance(x, int):
        cells.append(str(x))
    else:
        cells.append(f"{x:.6g}")
print(",".join(cells))
PY
)
  echo "$id,$group,$b,$xi,$label,$duration,$row,$wall" >> "$csv.tmp"
  echo "  $id: $row (${wall} s)"
done
mv "$csv.tmp" "$csv"

# The plot: one gnuplot data block per group and x quantity (in % of V*), points labelled.
gp="$runs/q_tradeoff.gp"
python3 - "$csv" "$png" "$duration" > "$gp" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
# name, which rows, sort key, style, legend title, label offset (characters)
groups = [
    ("bsweep", lambda r: r["group"] == "b_sweep", "b_gain_v",
     "linespoints lw 2 pt 7 ps 1.6 lc rgb '#1f77b4'", "b_gain_v sweep (xi = 0.05)", "1.2,0.9"),
    ("xisweep", lambda r: r["group"] == "xi_sweep" or r["variant"] == "b1", "xi",
     "linespoints lw 2 pt 5 ps 1.6 lc rgb '#d62728'", "xi sweep (b_gain_v = 1)", "1.2,-0.9"),
    ("nodapi", lambda r: r["group"] == "no_dapi", "xi",
     "points pt 9 ps 2.4 lc rgb '#2ca02c'", "no DAPI (a = b = 0)", "1.2,1.8"),
    ("droop", lambda r: r["group"] == "droop_only", "xi",
     "points pt 13 ps 2.4 lc rgb '#9467bd'", "primary droop only", "1.2,0.9"),
    ("rated", lambda r: r["group"] == "rated", "xi",
     "points pt 11 ps 2.4 lc rgb '#ff7f0e'", "q_ratio_base: rated, b_gain_v = 1", "-10.5,0"),
]
panels = [("after", "v_dev_pu_max_after_connection",
           "max |V_i - V*| / V* from 1 s after the last closing to the end (%)"),
          ("final", "v_dev_pu_max_final", "max |V_i - V*| / V* in the last second (%)")]
points = {}  # (group, panel) -> lines; a group with no point in a panel is not plotted there
for name, pred, key, *_ in groups:
    for xk, xf, _ in panels:
        points[name, xk] = [f'{100 * float(r[xf]):.6g} {float(r["q_share_error"]):.6g} "{r["label"]}"'
                            for r in sorted((r for r in rows if pred(r)), key=lambda r: float(r[key]))
                            if r[xf] != "" and r["q_share_error"] != ""]  # null: breakers never all closed
        print(f"${name}_{xk} << EOD", *points[name, xk], "EOD", sep="\n")
never = [r["label"] for r in rows if r["all_breakers_closed_time_s"] == ""]
print(f"""set terminal pngcairo size 1800,850 noenhanced font 'sans,14'
set output '{sys.argv[2]}'
set multiplot layout 1,2 title 'Eq. (7): Q sharing against voltage regulation, averaged IEEE 123 NMG, {sys.argv[3]} s runs (scripts/q_tradeoff_sweep.sh)'
set ylabel 'q_share_error: last-second mean of max Q_i/S_i - min Q_i/S_i (pu)'
set grid
set yrange [0:*]
set offsets graph 0.06, graph 0.22, graph 0.1, graph 0.05
set key bottom left box opaque""")
for xk, _, xlabel in panels:
    print(f"set xlabel '{xlabel}'")
    if xk == "after" and never:
        print(f"set label 1 'not all breakers closed, no point: {', '.join(never)}' at graph 0.02, graph 0.97")
    else:
        print("unset label 1")
    parts = []
    for name, _, _, style, title, off in groups:
        if not points[name, xk]:
            continue
        color = style.split("lc rgb ")[1]
        parts.append(f"${name}_{xk} using 1:2 with {style} title '{title}'")
        parts.append(f"${name}_{xk} using 1:2:3 with labels offset {off} left tc rgb {color} notitle")
    print("plot " + ", \\\n     ".join(parts))
print("unset multiplot")
PY
gnuplot "$gp"
[[ -s "$png" ]] || { echo "q_tradeoff_sweep: gnuplot wrote no $png" >&2; exit 1; }
echo "q_tradeoff_sweep: wrote $csv and $png (gnuplot script $gp)"
