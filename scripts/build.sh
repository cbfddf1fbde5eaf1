#!/usr/bin/env bash
# Installs the dependencies and builds PRESET (default: default) with CMake presets.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"
bash scripts/install_deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
