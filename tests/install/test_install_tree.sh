#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest install_tree: `cmake --install` into a temporary prefix, check the layout, run the
# installed program (check, render, thumbnail, --man-page, view's default graph), then move the
# prefix and run it again: nothing installed may name the build or source tree.
# Usage: test_install_tree.sh BUILD_DIR
set -euo pipefail
build="$1"
fail() { echo "install_tree: FAILED: $*" >&2; exit 1; }
# grep that reads to the end: `grep -q` stops at the first match, and under pipefail the writer's
# SIGPIPE would fail the pipeline.
has() { grep "$@" > /dev/null; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" || { cat "$tmp/install.log" >&2; fail "cmake --install"; }

for path in bin/fxplorer libexec/fxplorer/fxplorer-gl share/fxplorer/graphs/examples/mandelbulb.json \
            share/fxplorer/nodes/core/prelude.glsl share/man/man1/fxplorer.1.gz \
            share/bash-completion/completions/fxplorer share/applications/fxplorer.desktop \
            share/mime/packages/fxplorer.xml share/thumbnailers/fxplorer.thumbnailer \
            share/icons/hicolor/256x256/apps/fxplorer.png share/icons/hicolor/16x16/apps/fxplorer.png \
            share/doc/fxplorer/README.md share/doc/fxplorer/copyright share/doc/fxplorer/changelog.gz; do
  [ -e "$tmp/prefix/$path" ] || fail "not installed: $path"
done
[ -e "$tmp/prefix/bin/fxplorer-gl" ] && fail "fxplorer-gl is in bin/: it belongs in libexec/fxplorer"
if grep -rlF "$build" "$tmp/prefix/share" >/dev/null 2>&1; then fail "an installed file names the build tree"; fi

# The same checks from two places: where it was installed, then the prefix moved.
run_installed() {
  local prefix="$1" work="$2"
  mkdir -p "$work"
  cd "$work"
  local fx="$prefix/bin/fxplorer" example="$prefix/share/fxplorer/graphs/examples/mandelbulb.json"
  # An empty environment but for PATH and HOME: no FXPLORER_NODES, no cache of the build.
  local env=(env -i PATH=/usr/bin:/bin HOME="$work" FXPLORER_CACHE_DIR=)
  "${env[@]}" "$fx" --version | has '^fxplorer ' || fail "$fx --version"
  "${env[@]}" "$fx" check "$example" > /dev/null || fail "$fx check"
  "${env[@]}" "$fx" render "$example" -o "$work/m.png" --size 96x54 --samples 1 > /dev/null 2> "$work/render.log" ||
    { cat "$work/render.log" >&2; fail "$fx render (finds libexec/fxplorer/fxplorer-gl)"; }
  file "$work/m.png" | has "PNG image data, 96 x 54" || fail "render: $(file "$work/m.png")"
  "${env[@]}" "$fx" thumbnail --size 64 "$work/m.png" "$work/t.png" > /dev/null || fail "thumbnail of a render"
  file "$work/t.png" | has "PNG image data, 64 x 48" || fail "thumbnail: $(file "$work/t.png")"
  "${env[@]}" "$fx" --man-page | has '^\.TH FXPLORER 1' || fail "--man-page through the light fxplorer"
  # The viewer with no graph named, from an empty folder: the installed example, not a clone's.
  "${env[@]}" xvfb-run -a -s "-screen 0 1280x800x24" "$fx" view --size 480x270 --frames 12 --screenshot "$work/v.png" \
    > /dev/null 2> "$work/view.log" || { cat "$work/view.log" >&2; fail "$fx view (the default graph)"; }
  file "$work/v.png" | has "PNG image data, 480 x 270" || fail "view: $(file "$work/v.png")"
  cd - > /dev/null
}
run_installed "$tmp/prefix" "$tmp/work1"
mv "$tmp/prefix" "$tmp/moved"
run_installed "$tmp/moved" "$tmp/work2"
# The installed page is the one the binary writes (the build made it with the same program).
zcat "$tmp/moved/share/man/man1/fxplorer.1.gz" | cmp -s - <("$tmp/moved/bin/fxplorer" --man-page) ||
  fail "the installed manual page differs from fxplorer --man-page"
echo "install_tree: passed (installed to a prefix, run there and after moving it)"
