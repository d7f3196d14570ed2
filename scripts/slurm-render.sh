#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Renders an fxplorer animation on a Slurm cluster (docs/animation.md): a job array whose tasks
# each render a chunk of frames with --resume (a requeued or resubmitted task redoes only the
# frames it lacks), then a job that waits for every task (afterok) and encodes the video.
#
#   scripts/slurm-render.sh graph.json OUT_DIR [--frames A-B] [--chunk K] [--size WxH]
#                           [--samples N] [--fps F] [-- sbatch args...]
#
# OUT_DIR/frames/f_NNNNN.png, OUT_DIR/video.mp4, job scripts and logs in OUT_DIR/slurm/. OUT_DIR
# and the graph must be on a filesystem every node sees. The fxplorer run is $FXPLORER, the one
# on PATH at submission, or build/release/editor/fxplorer of the clone this script is in. OUT_DIR
# may not hold a newline or other control character, '%' or '\' (Slurm's #SBATCH lines cannot
# carry them). Prints the array's and the encoder's job ids.
set -euo pipefail

usage() {
  sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

[ $# -ge 2 ] || usage
graph=$1
out=$2
shift 2
frames=""
chunk=10
render_args=()
fps_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames=${2:?--frames needs A-B}; shift 2 ;;
    --chunk) chunk=${2:?--chunk needs a number}; shift 2 ;;
    --size | --samples) render_args+=("$1" "${2:?$1 needs a value}"); shift 2 ;;
    --fps) fps_args=(--fps "${2:?--fps needs a value}"); shift 2 ;;
    --) shift; break ;;
    -h | --help) usage ;;
    *) echo "slurm-render.sh: unknown option '$1'" >&2; usage ;;
  esac
done
sbatch_args=("$@")

# Refused before anything is made: Slurm reads #SBATCH lines itself, not through a shell. It
# strips quotes and backslashes there (so a space or '#' is fine inside the quotes below), but a
# newline would end the line and start a new one of the script, '%' is a filename pattern (%j,
# %A) in --output, and a '\' switches those patterns off.
out=$(realpath -m -- "$out")  # absolute, as the job scripts name it (its parents count too)
if [[ "$out" == *[[:cntrl:]%\\]* ]]; then
  echo "slurm-render.sh: OUT_DIR $(printf %q "$out"): a newline or other control character, '%' or '\\' cannot go into Slurm's #SBATCH --output; choose another folder name" >&2
  exit 2
fi

# $FXPLORER, else the one on PATH, else the build of the clone this script is in (a fresh clone
# after ./scripts/run.sh has nothing on PATH).
clone_fxplorer=$(dirname "$(realpath "${BASH_SOURCE[0]}")")/../build/release/editor/fxplorer
fxplorer=${FXPLORER:-$(command -v fxplorer || true)}
[ -n "$fxplorer" ] || fxplorer=$clone_fxplorer
[ -x "$fxplorer" ] || {
  echo "slurm-render.sh: no fxplorer: set FXPLORER, put it on PATH, or build this clone (scripts/build.sh release)" >&2
  exit 2
}
command -v sbatch >/dev/null || { echo "slurm-render.sh: sbatch not found (Debian: slurm-client)" >&2; exit 2; }
[[ "$chunk" =~ ^[1-9][0-9]*$ ]] || { echo "slurm-render.sh: --chunk $chunk: expected a positive number" >&2; exit 2; }
[ -f "$graph" ] || { echo "slurm-render.sh: $graph: no such file" >&2; exit 2; }
fxplorer=$(realpath "$fxplorer")
graph=$(realpath "$graph")
mkdir -p "$out/frames" "$out/slurm"
pattern="$out/frames/f_%05d.png"

# The frame range: --frames A-B, or the whole animation (fxplorer checks the graph here, at
# submission, so a bad graph fails now and not on every node).
list=$("$fxplorer" render "$graph" -o "$pattern" ${frames:+--frames "$frames"} --list-frames)
first=$(head -n 1 <<<"$list")
last=$(tail -n 1 <<<"$list")
count=$(( last - first + 1 ))
[[ "$first" =~ ^[0-9]+$ && "$last" =~ ^[0-9]+$ ]] || { echo "slurm-render.sh: fxplorer listed no frames" >&2; exit 2; }
[ "$(wc -l <<<"$list")" -eq "$count" ] || { echo "slurm-render.sh: --frames must be a range A-B" >&2; exit 2; }
tasks=$(( (count + chunk - 1) / chunk ))

quote() { printf '%q ' "$@"; }
# A value in an #SBATCH line, as Slurm's own parser reads it (quotes and backslash escapes; an
# unquoted '#' would start a comment). Control characters, '%' and '\' were refused above.
sbatch_quote() { local v=${1//\"/\\\"}; printf '"%s"' "$v"; }

cat >"$out/slurm/render.sbatch" <<JOB
#!/usr/bin/env bash
#SBATCH --job-name=fx-render
#SBATCH --output=$(sbatch_quote "$out/slurm/render-%A_%a.log")
set -euo pipefail
a=\$(( $first + SLURM_ARRAY_TASK_ID * $chunk ))
b=\$(( a + $chunk - 1 )); [ \$b -le $last ] || b=$last
exec $(quote "$fxplorer" render "$graph" -o "$pattern" "${render_args[@]}") --frames "\$a-\$b" --resume
JOB

cat >"$out/slurm/encode.sbatch" <<JOB
#!/usr/bin/env bash
#SBATCH --job-name=fx-encode
#SBATCH --output=$(sbatch_quote "$out/slurm/encode-%j.log")
set -euo pipefail
exec $(quote "$fxplorer" video "$out/frames" -o "$out/video.mp4" "${fps_args[@]}")
JOB

render_job=$(sbatch --parsable --array=0-$((tasks - 1)) "${sbatch_args[@]}" "$out/slurm/render.sbatch")
render_job=${render_job%%;*}
encode_job=$(sbatch --parsable --dependency=afterok:"$render_job" --kill-on-invalid-dep=yes "${sbatch_args[@]}" \
  "$out/slurm/encode.sbatch")
encode_job=${encode_job%%;*}
echo "render: job array $render_job ($tasks task(s) of up to $chunk frame(s), frames $first-$last)"
echo "encode: job $encode_job (after every render task succeeds) -> $out/video.mp4"
