#!/usr/bin/env bash
# Installs, builds and runs the main job (the README's first command): the
# default scenario, results in results/<scenario name>/. Builds only what the
# run needs (nmg, plant, ibr_agent, breaker_relay), in build/default, where
# scripts/run_tests.sh later builds the rest.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario="${1:-configs/ieee123_nmg7.yaml}"
bash scripts/build.sh default nmg_main_job
out="results/$(basename "$scenario" .yaml)"
./build/default/bin/nmg run "$scenario" --out "$out"
echo "results: $out (summary.json, fig6.png, events.csv, timeseries.csv, comtrade/)"
