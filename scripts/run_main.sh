#!/usr/bin/env bash
# Installs, builds and runs the main job (the README's first command): the
# default scenario, results in results/<scenario name>/.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario="${1:-configs/ieee123_nmg7.yaml}"
bash scripts/build.sh default
out="results/$(basename "$scenario" .yaml)"
./build/default/bin/nmg run "$scenario" --out "$out"
echo "results: $out (summary.json, fig6.png, events.csv, timeseries.csv, comtrade/)"
