#!/usr/bin/env bash
# Installs every Debian package shearcell needs and builds the kernel into build/bin/shearcell.
# Safe to run again; runs `apt-get update` only when something is missing.
#   ./install.sh           the main job: kernel, workflow, analysis, figures
#   ./install.sh --tests   also what the tests need (sanitizers, fuzzer, external viewers and tools)
set -euo pipefail
cd "$(dirname "$0")"

# The main job (snakemake --cores all figures).
packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libhdf5-dev nlohmann-json3-dev libgtest-dev hdf5-tools
  python3 python3-numpy python3-scipy python3-xarray python3-h5py python3-h5netcdf
  python3-matplotlib python3-yaml python3-jsonschema python3-pytest snakemake
  ffmpeg                        # the movies target (workflow/rules/movies.smk, docs/viewing.md)
)
# Only for the tests (./test.sh): each line says which tests need it.
test_packages=(
  clang libclang-rt-14-dev      # kernel/fuzz (libFuzzer) and the AddressSanitizer/UBSan unit-test build
  paraview python3-paraview     # tests/test_xdmf.py: pvbatch opens the XDMF sidecars (docs/viewing.md)
  slurm-wlm munge               # tests/test_slurm.py (-m slurm): tools/slurm-local's one-node cluster (docs/slurm.md)
  xvfb                          # tools/gallery.sh: ParaView's window for the README screenshot
  lammps                        # tests/test_lammps_export.py (round trip) and bench/lammps_race.py (the same state raced)
)

want=("${packages[@]}")
[ "${1:-}" = "--tests" ] && want+=("${test_packages[@]}")
missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
