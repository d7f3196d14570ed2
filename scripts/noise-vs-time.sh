#!/usr/bin/env bash
# Time to a noise level, direct vs path integrator (docs/PERFORMANCE.md): each graph is rendered
# once with many samples as the reference, then with 1, 2, 4, ... samples; the RMS error against
# the reference (oiiotool --diff, display values 0..1) and the wall time of each render are
# printed. Usage: scripts/noise-vs-time.sh [build dir] graph.json...
set -euo pipefail
fxplorer="${1:-build/release}/editor/fxplorer"
read -r -a extra <<< "${FXPLORER_ARGS:-}"
shift
size=${SIZE:-160x90}
ref_samples=${REF_SAMPLES:-256}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for graph in "$@"; do
  name=$(basename "$graph" .json)
  "$fxplorer" "${extra[@]}" render "$graph" -o "$tmp/$name-ref.exr" --size "$size" --samples "$ref_samples" --quiet
  for n in ${COUNTS:-1 2 4 8 16 32 64}; do
    start=$(date +%s.%N)
    "$fxplorer" "${extra[@]}" render "$graph" -o "$tmp/$name-$n.exr" --size "$size" --samples "$n" --quiet
    end=$(date +%s.%N)
    rms=$(oiiotool "$tmp/$name-$n.exr" "$tmp/$name-ref.exr" --diff 2>&1 | sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p')
    printf '%s samples=%d seconds=%.2f rms=%s\n' "$name" "$n" "$(echo "$end - $start" | bc)" "$rms"
  done
done
