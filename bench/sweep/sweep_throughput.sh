#!/bin/bash
# The issue 19 benchmark: runs per hour of `nmg sweep` for the averaged paper case
# (configs/ieee123_nmg7_averaged.yaml), with --jobs 1 and --jobs 2, in process or over DDS,
# and the ratio of the two. Prints the load average too: on a shared machine the other
# processes' load sets the figures (docs/sweeps.md, "Benchmark").
#   bash bench/sweep/sweep_throughput.sh [in-process|dds] [runs per sweep, default 4]
set -eu
mode=${1:-in-process}
runs=${2:-4}
repo=$(cd "$(dirname "$0")/../.." && pwd)
nmg=${NMG:-$repo/build/default/bin/nmg}
work=$(mktemp -d /tmp/nmg-sweep-bench-XXXXXX)
trap 'rm -rf "$work"' EXIT
cat > "$work/bench.yaml" <<YAML
name: averaged paper case, $runs seeds
base: $repo/configs/ieee123_nmg7_averaged.yaml
mode: $mode
seeds: $runs
timeout_s: 1800
YAML
per_hour() { awk -v n="$runs" -v t="$1" 'BEGIN { printf "%.0f", n * 3600 / t }'; }
declare -A rate
for jobs in 1 2; do
  echo "load average before --jobs $jobs: $(cut -d' ' -f1-3 /proc/loadavg)"
  start=$(date +%s.%N)
  "$nmg" sweep "$work/bench.yaml" --out "$work/jobs$jobs" --jobs "$jobs" 2> "$work/jobs$jobs.log"
  end=$(date +%s.%N)
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  grep -q "$runs ok" "$work/jobs$jobs.log" || { cat "$work/jobs$jobs.log"; exit 1; }
  rate[$jobs]=$(per_hour "$wall")
  echo "$mode --jobs $jobs: $runs runs in $wall s wall = ${rate[$jobs]} runs/hour"
done
awk -v a="${rate[1]}" -v b="${rate[2]}" 'BEGIN { printf "ratio --jobs 2 / --jobs 1: %.2f\n", b / a }'
