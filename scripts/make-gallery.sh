#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates docs/gallery.md and docs/gallery/*.png: a small render of every example graph,
# made by fxplorer's own render command. Usage: scripts/make-gallery.sh [build dir]
set -euo pipefail
cd "$(dirname "$0")/.."
fxplorer="${1:-build/release}/editor/fxplorer"
out=docs/gallery
mkdir -p "$out"
{
  echo "# Gallery"
  echo
  echo "Every example graph, rendered by \`scripts/make-gallery.sh\` (\`fxplorer render --size 320x180 --samples 8\`"
  echo "on Mesa llvmpipe). Each PNG carries its graph: \`fxplorer extract docs/gallery/<name>.png -o graph.json\`."
  for dir in graphs/examples graphs/seed graphs/composed graphs/bench; do
    echo
    echo "## ${dir#graphs/}"
    for graph in "$dir"/*.json; do
      name=$(basename "$graph" .json)
      png="$out/${dir#graphs/}-$name.png"
      "$fxplorer" render "$graph" -o "$png" --size 320x180 --samples 8 --quiet
      title=$(python3 -c 'import json,sys; g=json.load(open(sys.argv[1])); print(g.get("title","")); print(g.get("description",""))' "$graph")
      echo
      echo "### $(echo "$title" | head -1)"
      echo
      echo "$(echo "$title" | tail -1) — [\`$graph\`](../$graph)"
      echo
      echo "![$name](gallery/$(basename "$png"))"
    done
  done
  # The path-traced 1920x1080 section (graphs/pathtraced) is rendered by hand and kept as it is.
  echo
  sed -n '/^<!-- path-traced heroes -->/,$p' docs/gallery.md
} > docs/gallery.md.tmp
mv docs/gallery.md.tmp docs/gallery.md
echo "wrote docs/gallery.md"
