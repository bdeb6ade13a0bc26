#!/usr/bin/env bash
# Installs every Debian package shearcell needs (kernel, workflow, analysis, tests) and builds
# the kernel into build/bin/shearcell. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")"
packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libhdf5-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev hdf5-tools
  python3 python3-numpy python3-scipy python3-xarray python3-h5py python3-h5netcdf
  python3-matplotlib python3-yaml python3-jsonschema python3-pytest snakemake
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
