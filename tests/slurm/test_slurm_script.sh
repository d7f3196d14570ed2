#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CTest "slurm_script": scripts/slurm-render.sh against a stub sbatch on PATH that records each
# job script it is given (no Slurm needed). An OUT_DIR with a space and a '#' is written so that
# the job runs (the recorded render script is run here with bash, as a task would be, and renders
# its frames into that folder); a newline (which would become a line of the job script) and a
# '%' (a Slurm filename pattern) are refused with one line and exit 2, before anything is made or
# submitted; with no FXPLORER and none on PATH, a clone's build/release/editor/fxplorer is found.
#   test_slurm_script.sh FXPLORER SOURCE_DIR
set -euo pipefail
fxplorer=$(realpath "$1")
src=$(realpath "$2")
graph=$src/graphs/animations/sierpinski-dive.json
script=$src/scripts/slurm-render.sh

fail() { echo "test_slurm_script: $*" >&2; exit 1; }
tmp=$(mktemp -d /tmp/fx-slurm-script.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

mkdir -p "$tmp/bin" "$tmp/record"
cat >"$tmp/bin/sbatch" <<'STUB'
#!/usr/bin/env bash
# Records the job script (the last argument) and the arguments; prints a job id as --parsable does.
n=$(ls "$FX_SBATCH_RECORD" | grep -c '\.sbatch$' || true)
cp "${!#}" "$FX_SBATCH_RECORD/$n.sbatch"
printf '%q ' "$@" >"$FX_SBATCH_RECORD/$n.args"
echo $((1000 + n))
STUB
chmod +x "$tmp/bin/sbatch"
export FX_SBATCH_RECORD=$tmp/record
base_path=$tmp/bin:/usr/bin:/bin
render_args=(--frames 0-1 --chunk 2 --size 16x9 --samples 1)

# 1. A space and a '#': submitted, the log path quoted the way Slurm reads #SBATCH lines, and the
#    task's command line renders into that folder.
out="$tmp/out dir #1"
PATH=$base_path FXPLORER=$fxplorer "$script" "$graph" "$out" "${render_args[@]}" >"$tmp/submit.txt" 2>"$tmp/err.txt" ||
  fail "a folder with a space was refused: $(cat "$tmp/err.txt")"
[ -f "$tmp/record/0.sbatch" ] && [ -f "$tmp/record/1.sbatch" ] || fail "expected two submitted job scripts"
grep -qxF "#SBATCH --output=\"$out/slurm/render-%A_%a.log\"" "$tmp/record/0.sbatch" ||
  fail "render.sbatch's --output is not the quoted log path: $(grep SBATCH "$tmp/record/0.sbatch")"
grep -qxF "#SBATCH --output=\"$out/slurm/encode-%j.log\"" "$tmp/record/1.sbatch" ||
  fail "encode.sbatch's --output is not the quoted log path: $(grep SBATCH "$tmp/record/1.sbatch")"
[ "$(grep -c '^#SBATCH' "$tmp/record/0.sbatch")" -eq 2 ] || fail "render.sbatch has other #SBATCH lines"
SLURM_ARRAY_TASK_ID=0 bash "$tmp/record/0.sbatch" >/dev/null 2>"$tmp/task.txt" ||
  fail "the recorded render task failed: $(cat "$tmp/task.txt")"
for f in f_00000.png f_00001.png; do
  [ -s "$out/frames/$f" ] || fail "the task did not render $f into '$out/frames'"
done

# 2. Names Slurm's #SBATCH lines cannot carry: refused, one line, exit 2, nothing made or submitted.
refused() {
  local name=$1 what=$2 status=0
  rm -f "$tmp/record"/*
  PATH=$base_path FXPLORER=$fxplorer "$script" "$graph" "$name" "${render_args[@]}" >/dev/null 2>"$tmp/err.txt" ||
    status=$?
  [ $status -eq 2 ] || fail "$what: expected exit 2, got $status"
  [ "$(wc -l <"$tmp/err.txt")" -eq 1 ] || fail "$what: expected one line on stderr, got: $(cat "$tmp/err.txt")"
  grep -q "OUT_DIR" "$tmp/err.txt" || fail "$what: the error does not name OUT_DIR: $(cat "$tmp/err.txt")"
  [ -z "$(ls "$tmp/record")" ] || fail "$what: sbatch was called"
  [ ! -e "$name" ] || fail "$what: the folder was made"
}
refused "$tmp/evil"$'\n'"touch $tmp/injected" "a newline"
[ ! -e "$tmp/injected" ] || fail "a newline in OUT_DIR ran a command"
refused "$tmp/100%j" "a '%'"

# 3. A fresh clone: no FXPLORER, none on PATH; the clone's build/release/editor/fxplorer is used.
clone=$tmp/clone
mkdir -p "$clone/scripts" "$clone/build/release/editor"
cp "$script" "$clone/scripts/"
# A wrapper, so that the job script names the clone's path (fxplorer-gl is found beside the real one).
printf '#!/bin/sh\nexec %q "$@"\n' "$fxplorer" >"$clone/build/release/editor/fxplorer"
chmod +x "$clone/build/release/editor/fxplorer"
PATH=$base_path command -v fxplorer >/dev/null && fail "an fxplorer is on $base_path: this case tests none"
rm -f "$tmp/record"/*
(cd "$tmp" && env -u FXPLORER PATH=$base_path "$clone/scripts/slurm-render.sh" "$graph" "$tmp/clone-out" \
  "${render_args[@]}" >/dev/null 2>"$tmp/err.txt") || fail "the clone's fxplorer was not found: $(cat "$tmp/err.txt")"
grep -qF "exec $clone/build/release/editor/fxplorer render" "$tmp/record/0.sbatch" ||
  fail "the job does not run the clone's fxplorer: $(grep '^exec' "$tmp/record/0.sbatch")"
# Without that build: one line saying what to do, exit 2.
rm "$clone/build/release/editor/fxplorer"
status=0
env -u FXPLORER PATH=$base_path "$clone/scripts/slurm-render.sh" "$graph" "$tmp/clone-out2" >/dev/null 2>"$tmp/err.txt" ||
  status=$?
[ $status -eq 2 ] && grep -q "build" "$tmp/err.txt" && [ "$(wc -l <"$tmp/err.txt")" -eq 1 ] ||
  fail "no fxplorer anywhere: expected one line and exit 2, got $status: $(cat "$tmp/err.txt")"
echo "test_slurm_script: ok: a space and '#' submitted and rendered; a newline and '%' refused; a clone's fxplorer found"
