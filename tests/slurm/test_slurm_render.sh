#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CTest "slurm" (ctest -L slurm): a real single-node Slurm on this machine, started from a
# temporary slurm.conf with no systemd: munged, slurmctld and slurmd as root, their state, logs
# and sockets in a temporary folder. A short animation goes through scripts/slurm-render.sh;
# every frame must come back byte-identical to a local render and the video must have them all.
# Its output folder has a space and a '#' in its name: Slurm reads the quoted #SBATCH --output
# line of the job scripts itself, and the logs must land there.
# The daemons this script started are stopped by their pids on any exit.
#   test_slurm_render.sh FXPLORER SOURCE_DIR
set -euo pipefail
fxplorer=$(realpath "$1")
src=$(realpath "$2")
graph=$src/graphs/animations/sierpinski-dive.json
frames=0-6
render_args=(--size 32x18 --samples 1)

fail() { echo "test_slurm_render: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "must run as root (it starts munged, slurmctld and slurmd); .ci/run does"
for tool in munged slurmctld slurmd sbatch squeue sinfo ffprobe; do
  command -v "$tool" >/dev/null || fail "$tool not found: run scripts/install-deps.sh (slurm-wlm, munge, ffmpeg)"
done

tmp=$(mktemp -d /tmp/fx-slurm.XXXXXX)
out="$tmp/out dir #1"
pids=()
cleanup() {
  local status=$?
  if [ -f "$tmp/slurm.conf" ]; then SLURM_CONF=$tmp/slurm.conf scancel --quiet --user=root 2>/dev/null || true; fi
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ $status -ne 0 ]; then
    for log in "$tmp"/*.log "$out"/slurm/*.log; do [ -f "$log" ] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }; done
  fi
  rm -rf "$tmp"
  exit $status
}
trap cleanup EXIT

# Free TCP ports for slurmctld and slurmd, so a Slurm already running here is not disturbed.
free_port() {
  local p
  while :; do
    p=$((20000 + RANDOM % 30000))
    (echo >/dev/tcp/127.0.0.1/$p) 2>/dev/null || { echo $p; return; }
  done
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
host=$(hostname -s)

dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 0400 "$tmp/munge.key"
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/munge"
chmod 0700 "$tmp/munge"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/seed" >"$tmp/munged.out" 2>&1 &
pids+=($!)

cat >"$tmp/slurm.conf" <<CONF
ClusterName=fxtest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool/%n
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=fx Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf

for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || fail "munged did not start"
slurmctld -D -i -f "$SLURM_CONF" -L "$tmp/slurmctld.log" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -L "$tmp/slurmd.log" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)

deadline=$((SECONDS + 30))
until sinfo -h -N -o '%t' 2>/dev/null | grep -Eq '^(idle|mix|alloc)'; do
  [ $SECONDS -lt $deadline ] || fail "the node did not come up in 30 s: $(sinfo -h -N 2>&1 || true)"
  sleep 0.3
done

# Submit through the script, with an sbatch argument passed through.
FXPLORER=$fxplorer "$src/scripts/slurm-render.sh" "$graph" "$out" --frames "$frames" --chunk 3 "${render_args[@]}" \
  -- --time=5 >"$tmp/submit.txt"
cat "$tmp/submit.txt"
grep -q "3 task(s)" "$tmp/submit.txt" || fail "expected 3 array tasks for 7 frames in chunks of 3"
render_id=$(sed -n 's/^render: job array \([0-9]*\) .*/\1/p' "$tmp/submit.txt")
encode_id=$(sed -n 's/^encode: job \([0-9]*\) .*/\1/p' "$tmp/submit.txt")

deadline=$((SECONDS + 90))
until [ -z "$(squeue -h -o %i)" ]; do
  [ $SECONDS -lt $deadline ] || fail "jobs still queued after 90 s: $(squeue 2>&1)"
  sleep 0.5
done
[ -f "$out/video.mp4" ] || fail "the encode job wrote no video"
for log in render-"$render_id"_0.log render-"$render_id"_2.log encode-"$encode_id".log; do
  [ -f "$out/slurm/$log" ] || fail "no log $log in '$out/slurm' (Slurm read #SBATCH --output otherwise): $(ls "$out/slurm")"
done

# Every frame there, and the same bytes as a local render.
"$fxplorer" render "$graph" -o "$tmp/local/f_%05d.png" --frames "$frames" "${render_args[@]}" -q
n=0
for f in "$tmp"/local/f_*.png; do
  name=$(basename "$f")
  [ -f "$out/frames/$name" ] || fail "frame $name missing from the farm's output"
  cmp -s "$f" "$out/frames/$name" || fail "frame $name differs from the local render"
  n=$((n + 1))
done
[ $n -eq 7 ] || fail "expected 7 local frames, got $n"
[ "$(ls "$out/frames" | wc -l)" -eq 7 ] || fail "the farm wrote other files: $(ls "$out/frames")"
count=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$out/video.mp4")
[ "$count" -eq 7 ] || fail "the video has $count frames, expected 7"
echo "test_slurm_render: ok: 7 frames from 3 array tasks identical to a local render; video of 7 frames"
