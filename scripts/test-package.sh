#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Debian package, end to end (scripts/test.sh runs it after CTest): build it, lintian with no
# error, install it with apt, then as an ordinary user in an empty folder run what a user runs —
# check and render the installed example, man fxplorer, the bash completion, the thumbnailer
# entry on a graph file, the graph file type, and the viewer from the desktop entry's Exec line
# under Xvfb — and finally remove it and check that nothing it installed is left.
# Needs root or sudo (apt-get). The screenshot stays in $FX_PACKAGE_SHOTS when that is set.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
fail() { echo "test-package: FAILED: $*" >&2; exit 1; }
# grep that reads to the end: `grep -q` stops at the first match, and under pipefail the writer's
# SIGPIPE would fail the pipeline.
has() { grep "$@" > /dev/null; }
step() { echo "test-package: $*"; }

deb="$(scripts/package.sh | tail -n 1)"
[ -f "$deb" ] || fail "no package was built"
step "built $deb ($(du -k "$deb" | cut -f1) KiB)"
step "Depends: $(dpkg-deb --field "$deb" Depends)"

# An ordinary user: `nobody` (or the caller, when not root), in an empty folder of its own.
work="$(mktemp -d)"
if [ "$(id -u)" -eq 0 ]; then
  chown nobody: "$work"
  as_user() { runuser -u nobody -- env -i PATH=/usr/bin:/bin HOME="$work" LANG=C.UTF-8 "$@"; }
else
  as_user() { env -i PATH=/usr/bin:/bin HOME="$work" LANG=C.UTF-8 "$@"; }
fi
# lintian, as the user (it warns against root) on a copy the user can read: every error is a
# failure; the warnings left are explained in docs/packaging.md.
cp "$deb" "$work/" && chmod a+r "$work/$(basename "$deb")"
lintian_out="$(as_user lintian --fail-on error "$work/$(basename "$deb")" 2>&1)" ||
  { echo "$lintian_out" >&2; fail "lintian reports errors"; }
step "lintian: ${lintian_out:-clean}"
rm "$work/$(basename "$deb")"

# A package of the same name already installed (by hand) would hide what this one leaves.
if dpkg-query -W -f='${Status}' fxplorer 2>/dev/null | has "install ok installed"; then
  $SUDO apt-get remove -y -qq --purge fxplorer >/dev/null
fi
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "./$deb" >/dev/null
trap '$SUDO apt-get remove -y -qq --purge fxplorer >/dev/null 2>&1 || true' EXIT
installed_files="$(mktemp)"
dpkg -L fxplorer | sort > "$installed_files"
step "installed $(wc -l < "$installed_files") paths"
[ "$(command -v fxplorer)" = /usr/bin/fxplorer ] || fail "fxplorer is not /usr/bin/fxplorer"

example=/usr/share/fxplorer/graphs/examples/mandelbulb.json
cd "$work"

as_user fxplorer --version | has "^fxplorer $(dpkg-deb --field "$root/$deb" Version) " ||
  fail "--version does not say the package's version"
as_user fxplorer check "$example" >/dev/null || fail "fxplorer check $example"
as_user fxplorer render "$example" -o "$work/mandelbulb.png" --size 320x180 --samples 2 >/dev/null ||
  fail "fxplorer render $example"
file "$work/mandelbulb.png" | has "PNG image data, 320 x 180" || fail "the render is not a 320x180 PNG"
as_user fxplorer extract "$work/mandelbulb.png" -o "$work/carried.json" >/dev/null || fail "extract the render's graph"
step "check, render and extract of the installed example as $(as_user id -un)"

as_user man -P cat fxplorer 2>/dev/null | has "fxplorer render" || fail "man fxplorer has no render section"
step "man fxplorer: $(as_user man -P cat fxplorer 2>/dev/null | wc -l) lines"

completion=/usr/share/bash-completion/completions/fxplorer
words="$(as_user bash -c "source $completion; COMP_WORDS=(fxplorer ren); COMP_CWORD=1; _fxplorer; echo \${COMPREPLY[*]}")"
[ "$words" = render ] || fail "completing 'fxplorer ren' gave '$words'"
words="$(as_user bash -c "source $completion; COMP_WORDS=(fxplorer compile --target ''); COMP_CWORD=3; _fxplorer; echo \${COMPREPLY[*]}")"
echo "$words" | has -w shadertoy || fail "completing 'fxplorer compile --target' gave '$words'"
step "bash completion: 'fxplorer ren' -> render; --target -> $words"

# The thumbnailer as a file manager runs it: the entry's Exec line with %s %i %o filled in.
exec_line="$(sed -n 's/^Exec=//p' /usr/share/thumbnailers/fxplorer.thumbnailer)"
cmd="${exec_line//%s/128}"
cmd="${cmd//%i/$work/carried.json}"
cmd="${cmd//%o/$work/thumb.png}"
as_user bash -c "$cmd" || fail "the thumbnailer: $cmd"
file "$work/thumb.png" | has "PNG image data, 128 x 96" || fail "the thumbnail is not 128x96: $(file "$work/thumb.png")"
step "thumbnailer: $cmd -> 128x96 PNG"

type="$(as_user gio info -a standard::content-type "$work/carried.json" 2>/dev/null | sed -n 's/.*standard::content-type: //p')"
[ "$type" = application/x-fxplorer-graph ] || fail "a graph file's type is '$type', not application/x-fxplorer-graph"
desktop-file-validate /usr/share/applications/fxplorer.desktop || fail "desktop-file-validate"
step "file type: $type; the desktop entry validates"

# The viewer from the menu entry: its Exec line with %f, and the test's frame count and screenshot.
exec_line="$(sed -n 's/^Exec=//p' /usr/share/applications/fxplorer.desktop)"
cmd="${exec_line//%f/$example} --size 960x540 --frames 40 --screenshot $work/viewer.png"
as_user xvfb-run -a -s "-screen 0 1280x800x24" bash -c "$cmd" >/dev/null 2>"$work/viewer.log" ||
  { cat "$work/viewer.log" >&2; fail "the desktop entry's viewer: $cmd"; }
file "$work/viewer.png" | has "PNG image data, 960 x 540" || fail "no 960x540 viewer screenshot"
if [ -n "${FX_PACKAGE_SHOTS:-}" ]; then mkdir -p "$FX_PACKAGE_SHOTS" && cp "$work/viewer.png" "$FX_PACKAGE_SHOTS/"; fi
step "viewer from the desktop entry: $cmd"

cd "$root"
$SUDO apt-get remove -y -qq --purge fxplorer >/dev/null
trap - EXIT
left=()
while read -r path; do
  [ -e "$path" ] || [ -L "$path" ] || continue
  if [ -d "$path" ] && [ ! -L "$path" ]; then
    # A folder that others share (/usr/share/man/man1, the icon theme's) stays; its own do not.
    case "$path" in /usr/share/fxplorer* | /usr/libexec/fxplorer* | /usr/share/doc/fxplorer*) left+=("$path") ;; esac
    continue
  fi
  left+=("$path")
done < "$installed_files"
[ ${#left[@]} -eq 0 ] || fail "left after removal: ${left[*]}"
[ -e /usr/bin/fxplorer ] && fail "/usr/bin/fxplorer is left"
[ -f "$work/mandelbulb.png" ] && [ -f "$work/viewer.png" ] || fail "the user's files went with the package"
step "removed: nothing it installed is left; the user's files stay ($(ls "$work" | wc -l) in $work)"
rm -rf "$work" "$installed_files"
step "passed"
