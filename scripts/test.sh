#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite from a fresh clone: install the Debian packages, check the C++ formatting
# (.clang-format, scripts/check-format.sh), build, run CTest, then the fuzz smoke run (every
# libFuzzer harness for a few seconds; scripts/fuzz-smoke.sh), then the Debian package built,
# installed with apt, used as an ordinary user and removed (scripts/test-package.sh).
# Renders go through Mesa's llvmpipe (EGL surfaceless); windowed tests start their own Xvfb.
#
#   scripts/test.sh --quick   the quick loop after a change, on a set-up clone: an incremental
#                             build, the `unit` tier (no GL context) and a smoke test per layer
#                             (renderer, CLI render, Shadertoy export, one replayed viewer session);
#                             ctest labels: unit, gl, replay, slow (tests/CMakeLists.txt)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = --quick ]; then
  scripts/build.sh release
  ctest --test-dir build/release -L unit --output-on-failure -j"$(nproc)"
  smoke='^(RenderProgressive\.|RenderGolden\.|RenderShadertoy\.ExportRunByAShadertoyHostMatchesTheNativeRender$'
  smoke+='|Cli\.CompileToStdoutIsTheSameAsToAFile$|RenderCommand\.RenderExtractGivesTheIdenticalGraph$'
  smoke+='|ViewerWindow\.ReplayDragConnectsPortsAndUndoRemovesTheLink$)'
  ctest --test-dir build/release -R "$smoke" --output-on-failure -j"$(nproc)"
  exit 0
fi
scripts/install-deps.sh
scripts/check-format.sh
# Warnings are errors in the CI build (a user's build with another compiler only warns).
cmake --preset release -DFX_WERROR=ON >/dev/null
scripts/build.sh release
ctest --test-dir build/release --output-on-failure -j"$(nproc)"
scripts/fuzz-smoke.sh
scripts/test-package.sh
