#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs. Idempotent and quiet when
# everything is already present (only missing packages are fetched).
# --fuzz: also clang and its libFuzzer and sanitizer runtimes (docs/fuzzing.md).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config cpp
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libsuitesparse-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  openssl libssl-dev  # DDS-Security: the run's CA, identities and signed documents (docs/security.md)
  iproute2 nftables  # test hosts: network namespaces and wire faults (docs/deployment.md)
  slurm-wlm munge     # the Slurm backend's test starts a single-node Slurm (tests/slurm, docs/sweeps.md)
)
if [[ "${1:-}" == "--fuzz" ]]; then
  packages+=(clang libclang-rt-dev)  # the runtimes are only a recommendation of clang
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
