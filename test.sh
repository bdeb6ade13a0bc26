#!/usr/bin/env bash
# The project's test command: installs what is missing, builds, then runs the kernel's
# unit tests (ctest) and the pipeline's tests (pytest: reductions, workflow, checks, and the
# smoke workflow end to end).
set -euo pipefail
cd "$(dirname "$0")"
./install.sh --tests
ctest --test-dir build --output-on-failure -j "$(nproc)"
/usr/bin/python3 -m pytest -q tests
