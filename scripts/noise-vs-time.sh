#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Time to a noise level, direct vs path integrator (docs/PERFORMANCE.md, "time to noise"). Each
# graph is rendered with its render node's integrator set to direct and to path (the same camera,
# lights and material; a temporary copy of the graph), in one run so the two are timed under the
# same load. For each integrator: the seconds per sample from `render --bench 5` (the fastest of
# five frames of BENCH_SAMPLES samples after a warm-up, the one least slowed by other load; no
# start-up or shader compile, which are about the same for both), a reference of REF_SAMPLES
# samples, and renders of COUNTS samples compared with it
# (oiiotool --diff RMS error, display values 0..1 of a 16-bit PNG). A Monte Carlo mean of n
# samples has error^2 = v / n; against a reference of R samples the measured error^2 is
# v (1/n + 1/R), so v is fitted (least squares) over the counts. The summary prints, for each
# target RMS error in TARGETS, the samples n = v / target^2 each integrator needs, n times its
# seconds per sample, and the ratio path / direct.
# Usage: scripts/noise-vs-time.sh [build dir] graph.json...
# Environment: SIZE (160x90), REF_SAMPLES (256), COUNTS ("1 2 4 8 16"), BENCH_SAMPLES (4),
# TARGETS ("0.02 0.01"), FXPLORER_ARGS (before `render`).
set -euo pipefail
fxplorer="${1:-build/release}/editor/fxplorer"
read -r -a extra <<< "${FXPLORER_ARGS:-}"
shift
size=${SIZE:-160x90}
ref_samples=${REF_SAMPLES:-256}
counts=${COUNTS:-1 2 4 8 16}
bench_samples=${BENCH_SAMPLES:-4}
targets=${TARGETS:-0.02 0.01}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
results="$tmp/results.txt"
: > "$results"
echo "size $size, reference $ref_samples samples, counts $counts"
for graph in "$@"; do
  name=$(basename "$graph" .json)
  for integrator in direct path; do
    variant="$tmp/$name-$integrator.json"
    python3 -c '
import json, sys
g = json.load(open(sys.argv[1]))
out = next(n for n in g["nodes"] if n["id"] == g["output"])
out.setdefault("params", {})["integrator"] = sys.argv[2]
json.dump(g, open(sys.argv[3], "w"))' "$graph" "$integrator" "$variant"
    ms=$("$fxplorer" "${extra[@]}" render "$variant" -o "$tmp/bench.png" --size "$size" --samples "$bench_samples" \
      --bench 5 2>&1 | sed -n 's/.*min \([0-9.]*\) ms.*/\1/p')
    per_sample=$(python3 -c "print($ms / 1000.0 / $bench_samples)")
    "$fxplorer" "${extra[@]}" render "$variant" -o "$tmp/ref.png" --format png16 --size "$size" \
      --samples "$ref_samples" --quiet
    for n in $counts; do
      "$fxplorer" "${extra[@]}" render "$variant" -o "$tmp/n.png" --format png16 --size "$size" --samples "$n" --quiet
      # oiiotool --diff exits non-zero when the images differ (they do): only its report is read.
      rms=$( (oiiotool "$tmp/n.png" "$tmp/ref.png" --diff 2>&1 || true) | sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p')
      printf '%s %s samples=%d rms=%s (%s s per sample)\n' "$name" "$integrator" "$n" "$rms" "$per_sample"
      echo "$name $integrator $n $per_sample $rms" >> "$results"
    done
  done
done
python3 -c '
import sys
from collections import defaultdict
rows = defaultdict(list)
for line in open(sys.argv[1]):
    name, integ, n, per, rms = line.split()
    rows[(name, integ)].append((int(n), float(per), float(rms)))
ref = float(sys.argv[2])
targets = [float(t) for t in sys.argv[3].split()]
fits = {}
for key, pts in rows.items():
    # error^2 = v (1/n + 1/R): least squares for v through the origin.
    xs = [1.0 / n + 1.0 / ref for n, _, _ in pts]
    v = sum(x * r * r for x, (_, _, r) in zip(xs, pts)) / sum(x * x for x in xs)
    fits[key] = (v, pts[0][1])
print()
print("| scene | integrator | ms per sample | RMS of 1 sample (fit) | " +
      " | ".join(f"to RMS {t}: samples, s" for t in targets) + " |")
print("|---|---|---|---|" + "---|" * len(targets))
names = sorted({k[0] for k in fits})
for name in names:
    for integ in ("direct", "path"):
        if (name, integ) not in fits: continue
        v, per = fits[(name, integ)]
        cells = [f"{max(1.0, v / t / t):.0f}, {max(1.0, v / t / t) * per:.3g}" for t in targets]
        print(f"| {name} | {integ} | {per * 1000:.1f} | {v ** 0.5:.4f} | " + " | ".join(cells) + " |")
print()
for name in names:
    if (name, "direct") in fits and (name, "path") in fits:
        (vd, pd), (vp, pp) = fits[(name, "direct")], fits[(name, "path")]
        ratios = [f"RMS {t}: {max(1.0, vp / t / t) * pp / (max(1.0, vd / t / t) * pd):.1f}x" for t in targets]
        print(f"{name}: path / direct render time to the same noise: " + ", ".join(ratios) +
              f" (per sample {pp / pd:.1f}x, samples {vp / vd:.1f}x)")
' "$results" "$ref_samples" "$targets"
