#!/usr/bin/env bash
# Time to a noise level, direct vs path integrator (docs/PERFORMANCE.md, "time to noise"). Each
# graph is rendered with its render node's integrator set to direct and to path (the same camera,
# lights and material; a temporary copy of the graph), in one run so the two are timed under the
# same load. For each integrator: a reference with REF_SAMPLES samples, then renders with COUNTS
# samples, each timed (wall) and compared with the reference (oiiotool --diff RMS error, display
# values 0..1 of a 16-bit PNG). A Monte Carlo mean of n samples has error^2 = v / n; against a
# reference of R samples the measured error^2 is v (1/n + 1/R), so v is fitted from all the
# counts, and a render costs start + n * per-sample seconds (least squares over the counts). The
# summary prints, for each target RMS error in TARGETS, the samples and seconds each integrator
# needs and their ratio path / direct.
# Usage: scripts/noise-vs-time.sh [build dir] graph.json...
# Environment: SIZE (160x90), REF_SAMPLES (256), COUNTS ("1 2 4 8 16 32"), TARGETS ("0.02 0.01"),
# FXPLORER_ARGS (before `render`).
set -euo pipefail
fxplorer="${1:-build/release}/editor/fxplorer"
read -r -a extra <<< "${FXPLORER_ARGS:-}"
shift
size=${SIZE:-160x90}
ref_samples=${REF_SAMPLES:-256}
counts=${COUNTS:-1 2 4 8 16 32}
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
    python3 - "$graph" "$integrator" "$variant" <<'EOF'
import json, sys
g = json.load(open(sys.argv[1]))
out = next(n for n in g["nodes"] if n["id"] == g["output"])
out.setdefault("params", {})["integrator"] = sys.argv[2]
json.dump(g, open(sys.argv[3], "w"))
EOF
    "$fxplorer" "${extra[@]}" render "$variant" -o "$tmp/ref.png" --format png16 --size "$size" \
      --samples "$ref_samples" --quiet
    for n in $counts; do
      start=$(date +%s.%N)
      "$fxplorer" "${extra[@]}" render "$variant" -o "$tmp/n.png" --format png16 --size "$size" --samples "$n" --quiet
      end=$(date +%s.%N)
      rms=$(oiiotool "$tmp/n.png" "$tmp/ref.png" --diff 2>&1 | sed -n 's/.*RMS error = \([0-9.e+-]*\).*/\1/p')
      seconds=$(echo "$end - $start" | bc)
      printf '%s %s samples=%d seconds=%.2f rms=%s\n' "$name" "$integrator" "$n" "$seconds" "$rms"
      echo "$name $integrator $n $seconds $rms" >> "$results"
    done
  done
done
python3 - "$results" "$ref_samples" "$targets" <<'EOF'
import sys
from collections import defaultdict
rows = defaultdict(list)
for line in open(sys.argv[1]):
    name, integ, n, sec, rms = line.split()
    rows[(name, integ)].append((int(n), float(sec), float(rms)))
ref = float(sys.argv[2])
targets = [float(t) for t in sys.argv[3].split()]
fits = {}
for key, pts in rows.items():
    # error^2 = v (1/n + 1/R): least squares for v through the origin.
    xs = [1.0 / n + 1.0 / ref for n, _, _ in pts]
    v = sum(x * r * r for x, (_, _, r) in zip(xs, pts)) / sum(x * x for x in xs)
    # seconds = start + n * per_sample.
    k = len(pts)
    mn = sum(n for n, _, _ in pts) / k
    ms = sum(s for _, s, _ in pts) / k
    per = sum((n - mn) * (s - ms) for n, s, _ in pts) / sum((n - mn) ** 2 for n, _, _ in pts)
    fits[key] = (v, ms - per * mn, per)
print()
print("| scene | integrator | noise v (RMS at 1 sample) | start s | s per sample | " +
      " | ".join(f"RMS {t}: samples, s" for t in targets) + " |")
print("|---|---|---|---|---|" + "---|" * len(targets))
names = sorted({k[0] for k in fits})
for name in names:
    for integ in ("direct", "path"):
        if (name, integ) not in fits: continue
        v, start, per = fits[(name, integ)]
        cells = []
        for t in targets:
            n = max(1.0, v / (t * t))
            cells.append(f"{n:.0f}, {start + per * n:.1f}")
        print(f"| {name} | {integ} | {v ** 0.5:.4f} | {start:.2f} | {per:.3f} | " + " | ".join(cells) + " |")
print()
for name in names:
    if (name, "direct") in fits and (name, "path") in fits:
        d, p = fits[(name, "direct")], fits[(name, "path")]
        ratios = []
        for t in targets:
            nd, np_ = max(1.0, d[0] / t / t), max(1.0, p[0] / t / t)
            ratios.append(f"RMS {t}: {(p[1] + p[2] * np_) / (d[1] + d[2] * nd):.1f}x")
        print(f"{name}: path / direct time to the same noise: " + ", ".join(ratios) +
              f"; per sample {p[2] / d[2]:.1f}x, samples needed {p[0] / d[0]:.1f}x")
EOF
