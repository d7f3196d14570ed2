#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Draws fxplorer's icon with fxplorer: the example Mandelbulb rendered square at each hicolor size
# (16 to 256 px) into editor/desktop/icons/fxplorer-<size>.png, which the install rules put in
# share/icons/hicolor/<size>x<size>/apps/fxplorer.png. Run after a build; the icons are committed,
# so building the package needs no GL.
set -euo pipefail
cd "$(dirname "$0")/.."
fx="${FXPLORER:-build/release/editor/fxplorer}"
out=editor/desktop/icons
mkdir -p "$out"
# Close in on the bulb so it fills the square; the sky stays as the background.
camera="2.6,1.17,-1.43,0,0,0,45"
for size in 16 24 32 48 64 128 256; do
  samples=64
  [ "$size" -ge 128 ] && samples=32
  "$fx" render graphs/examples/mandelbulb.json -o "$out/fxplorer-$size.png" --size "${size}x${size}" \
    --samples "$samples" --camera "$camera" >/dev/null
  echo "$out/fxplorer-$size.png"
done
