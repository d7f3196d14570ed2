#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Presented frames per second of `fxplorer view` under Xvfb: while still (accumulating), while
# orbiting (--orbit-demo) and while an F12 screenshot (1920x1080, 16 samples) renders in the
# background, at 960x540 and 1920x1080. The viewer's own tally is quoted (test-mode report on
# stderr: "presented fps: still ..., moving ..., while a screenshot renders ...").
#   scripts/bench-viewer-fps.sh [graph.json] [seconds per run]
# Needs a release build (scripts/build.sh) and xvfb-run. Results go to docs/PERFORMANCE.md.
# FXPLORER=path/to/fxplorer measures another build; VIEW_ARGS="--no-ui-cache" adds viewer flags.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fxplorer="${FXPLORER:-$root/build/release/editor/fxplorer}"
graph="${1:-$root/graphs/examples/mandelbulb.json}"
seconds="${2:-12}"
[ -x "$fxplorer" ] || { echo "bench-viewer-fps: build first (scripts/build.sh)" >&2; exit 2; }
command -v xvfb-run >/dev/null || { echo "bench-viewer-fps: xvfb-run is missing (scripts/install-deps.sh)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/config"
cp "$graph" "$work/g.json"
printf 'sleep %s\n' "$seconds" > "$work/still.replay"
printf 'wait 3\nkey f12\nwait 2\nkey enter\nsleep %s\n' "$seconds" > "$work/shot.replay"

# view ARGS -> the viewer's "presented fps" line
view() {
  (cd "$work" && XDG_CONFIG_HOME="$work/config" xvfb-run -a -s '-screen 0 1920x1080x24' "$fxplorer" view g.json ${VIEW_ARGS:-} "$@" \
     2>&1 >/dev/null | grep 'presented fps' | sed 's/^fxplorer view: //')
}
field() { sed -n "s/.*$1 \([0-9.]*\) .*/\1/p"; }

echo "| window | still fps | orbiting fps | while F12 renders fps |"
echo "|---|---|---|---|"
for size in 960x540 1920x1080; do
  still="$(view --size "$size" --replay still.replay | field still)"
  orbit="$(view --size "$size" --orbit-demo --frames $((seconds * 15)) | field moving)"
  shot="$(view --size "$size" --replay shot.replay | field 'while a screenshot renders')"
  echo "| $size | $still | $orbit | $shot |"
done
echo
echo "graph: ${graph#"$root"/}; $(nproc) cores; GL: llvmpipe (Xvfb); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
