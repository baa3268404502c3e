#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need, only those that are missing.
# Needs root for apt-get (no sudo is assumed); does nothing when everything is there.
# With arguments: those packages instead (make fuzz: clang and its libFuzzer runtime).
set -euo pipefail
packages=(
  cmake ninja-build g++ make pkg-config
  libeigen3-dev libyaml-cpp-dev zlib1g-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  calculix-ccx libnlopt-cxx-dev libpagmo-dev libsuitesparse-dev
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-matplotlib python3-pandas python3-pytest python3-distributed
  python3-pip python3-setuptools python3-wheel python3-venv
)
if [ $# -gt 0 ]; then
  packages=("$@")
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: need root to run apt-get for: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
