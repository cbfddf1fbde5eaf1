#!/usr/bin/env bash
# Staged attacks on the paper's case (docs/attacks.md): runs configs/attacks/*.yaml
# in-process (averaged inverters, 30 s) and tabulates, per run, what the attack did while
# it lasted and whether the NMG recovered after it: from plant.csv, the largest frequency
# deviation of any IBR and the largest spread of the IBRs' active power (max_i P_i/S_i -
# min_i P_i/S_i, per unit of the 1 MVA rating) inside the window and after it; the time
# after the window's end from which every IBR stays within the recovery band (|f - f*| <
# 0.01 Hz, Table I's frequency tolerance, and a P spread under 0.02 pu, the paper's "P
# within 2 %"); from events.csv, the breakers' protection trips and the guard's refusals;
# from plant.csv, how many breakers are closed at the end; from summary.json, when every
# breaker was first closed at once and the last second's metrics.
#
# Usage: scripts/attack_study.sh [NMG [OUT_DIR]]
#   NMG      the nmg binary (default build/default/bin/nmg)
#   OUT_DIR  where the runs and attacks.md go (default: a new folder from mktemp); runs
#            that already have a summary.json are not run again
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
nmg="${1:-$repo/build/default/bin/nmg}"
out_dir="${2:-$(mktemp -d /tmp/attacks.XXXXXX)}"
mkdir -p "$out_dir"
echo "runs in: $out_dir" >&2

recovery_band_hz=0.01
recovery_band_p_pu=0.02
rating_w=1.0e6
# name, attack window [at, until) s (the base run is measured over the same window as the attacks)
runs="base:10:13 offset:10:13 scale:10:13 replay:10:13 freeze:10:13 theta_during_sync:3:6 freeze_during_sync:4.5:7.5
gross:10:13 gross_guarded:10:13 offset_guarded:10:13"

table="$out_dir/attacks.md"
{
  echo "| run | max \|f - f*\| in window (Hz) | max P spread in window (pu) | max \|f - f*\| after (Hz) | max P spread after (pu) | recovered after end (s) | breakers all closed (s) | breaker trips | closed at end | samples refused | freq_dev_hz_final | p_share_error |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table"

for entry in $runs; do
  IFS=: read -r name at until <<< "$entry"
  run="$out_dir/$name"
  if [[ ! -f "$run/summary.json" ]]; then
    nice -n 10 "$nmg" run "$repo/configs/attacks/$name.yaml" --out "$run" --in-process --quiet --no-plots >&2
  fi
  # Over plant.csv: f and P of every IBR per row, the window's and the after-window's worst,
  # and the last row after the window's end outside the recovery band.
  window=$(awk -F, -v at="$at" -v until="$until" -v band_f="$recovery_band_hz" -v band_p="$recovery_band_p_pu" \
               -v rating="$rating_w" '
    NR == 1 {
      for (c = 1; c <= NF; ++c) {
        if ($c ~ /^ibr[0-9]+_f_hz$/) f[++nf] = c
        if ($c ~ /^ibr[0-9]+_p_w$/) p[++np] = c
      }
      next
    }
    {
      t = $2; df = 0; pmax = -1e30; pmin = 1e30
      for (k = 1; k <= nf; ++k) { d = $f[k] - 60; if (d < 0) d = -d; if (d > df) df = d }
      for (k = 1; k <= np; ++k) { x = $p[k] / rating; if (x > pmax) pmax = x; if (x < pmin) pmin = x }
      spread = pmax - pmin
      if (t >= at && t < until) { if (df > wf) wf = df; if (spread > wp) wp = spread }
      if (t >= until) {
        if (df > af) af = df; if (spread > ap) ap = spread
        if (df >= band_f || spread >= band_p) last_out = t
      }
    }
    END {
      recovered = last_out == "" ? 0 : last_out - until
      printf "%.4f | %.3f | %.4f | %.3f | %.2f", wf, wp, af, ap, recovered
    }' "$run/plant.csv")
  trips=$(grep -c ',breaker_tripped,' "$run/events.csv" || true)
  closed_at_end=$(awk -F, 'NR == 1 { for (c = 1; c <= NF; ++c) if ($c == "breakers_closed_mask") col = c; next }
    { mask = $col } END { n = 0; for (m = mask; m > 0; m = int(m / 2)) n += m % 2; print n }' "$run/plant.csv")
  refused=$(grep -c ',consensus_refused,' "$run/events.csv" || true)
  summary=$(awk '
    /"all_breakers_closed_time_s"/ { gsub(/[ ,]/, "", $2); closed = $2 }
    /"freq_dev_hz_final"/ { gsub(/[ ,]/, "", $2); fd = $2 }
    /"p_share_error":/ { gsub(/[ ,]/, "", $2); ps = $2 }
    END { printf "%s | %s | %s", closed, fd, ps }' FS=: "$run/summary.json")
  closed=${summary%% |*}
  echo "| $name | $window | $closed | $trips | $closed_at_end | $refused | ${summary#* | } |" >> "$table"
done
cat "$table"
