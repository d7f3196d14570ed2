#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job from a fresh clone: install the Debian packages, build, and render the default
# example graph headless to mandelbulb.png (the graph travels inside the PNG's metadata).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release fxplorer  # the two executables (fxplorer and fxplorer-gl), nothing else
build/release/editor/fxplorer check graphs/examples/mandelbulb.json
build/release/editor/fxplorer render graphs/examples/mandelbulb.json -o mandelbulb.png --size 1280x720 --samples 16
echo "wrote mandelbulb.png"
