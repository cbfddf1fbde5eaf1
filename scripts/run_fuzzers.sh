#!/usr/bin/env bash
# Installs clang when missing, builds the libFuzzer targets (the "fuzz" preset) and runs each
# for SECONDS (default 600), one after the other, each on its corpus in build/fuzz/corpus/,
# seeded from the shipped scenarios and feeders. A crash, a hang (10 s) or a sanitizer report
# stops that target with exit code 1 and leaves its input in build/fuzz/artifacts/
# (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
out=build/fuzz

bash scripts/install_deps.sh --fuzz
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

# A feeder with its Redirect/Compile files written in place: a seed that reaches past the
# first Redirect, as the target reads no other file.
shopt -s nocasematch  # OpenDSS commands are case-insensitive
inline_redirects() {
  local dir named
  dir=$(dirname "$1")
  tr -d '\r' <"$1" | while IFS= read -r line; do
    if [[ "$line" =~ ^[[:space:]]*(redirect|compile)[[:space:]]+([^[:space:]!]+) ]]; then
      named="$dir/${BASH_REMATCH[2]}"  # OpenDSS files name each other in any case
      inline_redirects "$(find "$(dirname "$named")" -maxdepth 1 -iname "$(basename "$named")" | head -1)"
    else
      printf '%s\n' "$line"
    fi
  done
}

seed_corpora() {
  local scenario="$out/corpus/scenario" opendss="$out/corpus/opendss" f
  mkdir -p "$scenario" "$opendss" "$out/artifacts"
  cp configs/*.yaml tests/integration/scenarios/*.yaml "$scenario/"
  # The bad inputs, with their bases where the target keeps the shipped scenarios.
  for f in tests/bad_inputs/scenarios/*.yaml; do
    sed -e 's#\.\./\.\./\.\./configs/##' -e 's#extends: emt_base\.yaml#extends: ieee123_nmg7_averaged.yaml#' \
      "$f" >"$scenario/bad_$(basename "$f")"
  done
  cp configs/ieee123/*.dss configs/ieee123/*.DSS configs/ieee13/*.dss tests/bad_inputs/feeders/*.dss "$opendss/"
  inline_redirects configs/ieee123/IEEE123Master.dss >"$opendss/ieee123_inlined.dss"
  inline_redirects configs/ieee13/IEEE13Nodeckt.dss >"$opendss/ieee13_inlined.dss"
}

seed_corpora
status=0
for target in scenario opendss; do
  echo "run_fuzzers: fuzz_$target for $seconds s"
  "$out/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -dict="fuzz/$target.dict" -artifact_prefix="$out/artifacts/$target-" "$out/corpus/$target" || status=1
done
exit $status
