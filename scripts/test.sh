#!/usr/bin/env bash
# The whole test suite from a fresh clone: install the Debian packages, build, run CTest.
# Renders go through Mesa's llvmpipe (EGL surfaceless); windowed tests start their own Xvfb.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
ctest --test-dir build/release --output-on-failure -j"$(nproc)"
