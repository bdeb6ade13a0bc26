#!/usr/bin/env bash
# The project's test command: installs what is missing, builds, then runs
#   1. the kernel's unit tests (ctest),
#   2. the same unit tests once more under AddressSanitizer + UBSan (clang; kernel/sanitize.sh),
#   3. the libFuzzer targets over the config and checkpoint readers for a bounded time
#      (kernel/fuzz/run.sh; SHEARCELL_FUZZ_SECONDS per target, default 20; a crash is kept
#      under kernel/tests/fuzz_regressions/ and fails the run),
#   4. the pipeline's tests (pytest: reductions, workflow, checks, faults, LAMMPS and ParaView
#      round trips, and the smoke workflow end to end).
# The SLURM test brings up a cluster on this machine and runs about 15 minutes: it is not part
# of this command; `/usr/bin/python3 -m pytest -m slurm tests/test_slurm.py` (docs/slurm.md).
set -euo pipefail
cd "$(dirname "$0")"
./install.sh --tests
ctest --test-dir build --output-on-failure -j "$(nproc)"
JOBS="$(nproc)" kernel/sanitize.sh build-asan
JOBS="$(nproc)" kernel/fuzz/run.sh "${SHEARCELL_FUZZ_SECONDS:-20}" build-asan
/usr/bin/python3 -m pytest -q --durations=25 tests
