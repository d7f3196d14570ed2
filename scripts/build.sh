#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Configures and builds fxplorer (CMake preset, default "release") into build/<preset>.
# Targets after the preset build only those (scripts/run.sh: `release fxplorer`, the two
# executables); none builds everything, the tests and benchmarks included.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
shift || true
cmake --preset "$preset" >/dev/null
if [ $# -gt 0 ]; then
  cmake --build --preset "$preset" -j"$(nproc)" --target "$@"
else
  cmake --build --preset "$preset" -j"$(nproc)"
fi
