#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (the README's second command,
# and what CI runs). NMG_TEST_PRESETS="default asan" also runs the sanitizer build.
set -euo pipefail
cd "$(dirname "$0")/.."
for preset in ${NMG_TEST_PRESETS:-default}; do
  bash scripts/build.sh "$preset"
  ctest --preset "$preset"
done
