#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The table of docs/import.md: every top-level example scene of Debian's mandelbulber2 package
# through `fxplorer import`; each one imported is rendered by fxplorer and by Mandelbulber2 itself
# (mandelbulber2 --nogui, its fog, glow, DOF, AO and reflections off) at 128x72, and the two hit
# masks compared: IoU = |both hit| / |either hit|; matched when IoU >= 0.9.
#   scripts/import-study.sh [examples folder] > table.md     (needs a release build, mandelbulber2, oiiotool)
# FXPLORER=path/to/fxplorer measures another build. Renders nothing of Mandelbulber2's into the tree.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fx="${FXPLORER:-$root/build/release/editor/fxplorer}"
examples="${1:-/usr/share/mandelbulber2/examples}"
[ -x "$fx" ] || { echo "import-study: build first (scripts/build.sh)" >&2; exit 2; }
command -v mandelbulber2 >/dev/null || { echo "import-study: mandelbulber2 is missing (scripts/install-deps.sh)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export QT_QPA_PLATFORM=offscreen HOME="$work"  # Mandelbulber2 writes its settings folder under $HOME
effects_off='glow_enabled=0#basic_fog_enabled=0#volumetric_fog_enabled=0#DOF_enabled=0'
effects_off+='#ambient_occlusion_enabled=0#raytraced_reflections=0#iteration_fog_enable=0'

# mask IN OUT: the image's alpha as 0/1 (hit or not)
mask() { oiiotool "$1" --ch A --subc 0.5 --mulc 1000 --clamp:min=0:max=1 -o "$2"; }
mean() { oiiotool --stats "$1" 2>&1 | sed -n 's/.*Stats Avg: \([-0-9.e]*\).*/\1/p' | head -1; }

imported=0 refused=0 matched=0 total=0
echo "| scene | formula | import | IoU | matched |"
echo "|---|---|---|---|---|"
for f in "$examples"/*.fract; do
  name="$(basename "$f")"
  total=$((total + 1))
  if out="$("$fx" import "$f" -o "$work/g.json" 2>&1)"; then
    imported=$((imported + 1))
    formula="$(printf '%s' "$out" | sed -n 's/.*: \(formula [^>]*\) ->.*/\1/p' | sed 's/ $//')"
    rm -f "$work/mb.png"
    if ! timeout 300 mandelbulber2 --nogui -r 128x72 -f png16alpha -O "$effects_off" -o "$work/mb.png" "$f" \
         > "$work/mb.log" 2>&1 || [ ! -f "$work/mb.png" ]; then
      echo "| $name | $formula | imported | Mandelbulber2 did not render it | |"
      continue
    fi
    "$fx" render "$work/g.json" -o "$work/fx.exr" --size 128x72 --samples 1 --passes alpha -q
    mask "$work/fx.exr" "$work/a.exr"
    mask "$work/mb.png" "$work/b.exr"
    oiiotool "$work/a.exr" "$work/b.exr" --mul -o "$work/i.exr"
    oiiotool "$work/a.exr" "$work/b.exr" --add "$work/i.exr" --sub -o "$work/u.exr"
    iou="$(awk -v i="$(mean "$work/i.exr")" -v u="$(mean "$work/u.exr")" 'BEGIN { printf "%.3f", (u > 0 ? i / u : 1) }')"
    ok="$(awk -v x="$iou" 'BEGIN { print (x >= 0.9 ? "yes" : "no") }')"
    [ "$ok" = yes ] && matched=$((matched + 1))
    echo "| $name | $formula | imported | $iou | $ok |"
  else
    refused=$((refused + 1))
    why="$(printf '%s' "$out" | head -1 | sed 's/^[^:]*\.fract:\([0-9]*:\)\{0,1\} //; s/; nothing written//; s/|/\\|/g')"
    echo "| $name | | refused: $why | | |"
  fi
done
echo
echo "$total scenes: $imported imported, $refused refused, $matched matched (IoU >= 0.9)."
