#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The "Graph size" table of docs/PERFORMANCE.md: `check` and `compile` of chains of 1 000, 8 000
# and 20 000 sdf nodes and of a graph with a 1e5-key track, each capped at 300 s, without the
# validation cache (FXPLORER_CACHE_DIR= : glslang runs every time).
#   bench/time_graph_sizes.sh [FXPLORER [WORKDIR]]
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
fxplorer="${1:-$here/../build/release/editor/fxplorer}"
work="${2:-$(mktemp -d)}"
mkdir -p "$work"
for n in 1000 8000 20000; do python3 "$here/make_size_graphs.py" chain "$n" "$work/chain$n.json"; done
python3 "$here/make_size_graphs.py" track 100000 "$work/track1e5.json"
run() {  # label, command...
  local label="$1"
  shift
  FXPLORER_CACHE_DIR= /usr/bin/time -f "%e s wall, %U+%S s CPU, %M KiB" -o "$work/time.txt" timeout 300 "$@" >"$work/out.txt" 2>&1
  local rc=$?
  printf '%-34s rc %-3s %s\n' "$label" "$rc" "$(tail -1 "$work/time.txt")"
}
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
for n in 1000 8000 20000; do
  run "check chain $n" "$fxplorer" check "$work/chain$n.json"
  run "compile chain $n" "$fxplorer" compile "$work/chain$n.json" -o "$work/chain$n.frag"
done
run "check track 1e5 keys" "$fxplorer" check "$work/track1e5.json"
run "compile --target shadertoy track" "$fxplorer" compile "$work/track1e5.json" --target shadertoy -o "$work/track.glsl"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
