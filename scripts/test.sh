#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite from a fresh clone: install the Debian packages, check the C++ formatting
# (.clang-format, scripts/check-format.sh), build, run CTest, then the fuzz smoke run (every
# libFuzzer harness for a few seconds; scripts/fuzz-smoke.sh), then the Debian package built,
# installed with apt, used as an ordinary user and removed (scripts/test-package.sh).
# Renders go through Mesa's llvmpipe (EGL surfaceless); windowed tests start their own Xvfb.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/check-format.sh
scripts/build.sh release
ctest --test-dir build/release --output-on-failure -j"$(nproc)"
scripts/fuzz-smoke.sh
scripts/test-package.sh
