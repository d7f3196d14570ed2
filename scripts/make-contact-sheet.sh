#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# docs/images/animation-contact-sheet.png: four frames (first, one third, two thirds, last) of
# each graphs/animations/*.json at 240x135, one animation a row, tiled by ffmpeg.
#   scripts/make-contact-sheet.sh [build/release/editor/fxplorer]
set -euo pipefail
cd "$(dirname "$0")/.."
fxplorer=${1:-build/release/editor/fxplorer}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
for graph in graphs/animations/*.json; do
  frames=$("$fxplorer" render "$graph" -o "$tmp/x_%04d.png" --list-frames)
  last=$(tail -n 1 <<<"$frames")
  for f in 0 $((last / 3)) $((2 * last / 3)) "$last"; do
    "$fxplorer" render "$graph" -o "$tmp/one.png" --frames "$f" --size 240x135 --samples 4 -q
    mv "$tmp/one.png" "$tmp/sheet_$(printf %02d $n).png"
    n=$((n + 1))
  done
done
mkdir -p docs/images
ffmpeg -nostdin -y -loglevel error -framerate 1 -i "$tmp/sheet_%02d.png" -vf "tile=4x$((n / 4)):padding=4:color=white" \
  -frames:v 1 docs/images/animation-contact-sheet.png
echo "wrote docs/images/animation-contact-sheet.png ($n frames)"
