#!/usr/bin/env bash
# Installs the dependencies and builds PRESET (default: default) with CMake presets:
# every target, or only the TARGETs given (e.g. nmg_main_job: what `nmg run` needs).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"
shift || true
bash scripts/install_deps.sh
cmake --preset "$preset" >/dev/null
targets=()
if (($#)); then targets=(--target "$@"); fi
cmake --build --preset "$preset" -j "$(nproc)" "${targets[@]}"
