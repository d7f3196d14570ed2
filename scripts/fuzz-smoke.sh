#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI's fuzz smoke run: builds the fuzz preset (clang-14, ASan + UBSan) and runs every harness
# for FX_FUZZ_SMOKE_SECONDS (default 20) from its seeds, two at a time, with a fixed random seed
# (FX_FUZZ_SEED, default 1) so that CI replays the same mutations; fails on any crash,
# timeout or leak, printing the input's path and the harness's report. See docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/fuzz-env.sh
seconds=${FX_FUZZ_SMOKE_SECONDS:-20}
fuzz_build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run_one() {
  local harness=$1
  mkdir -p "$work/$harness/corpus" "$work/$harness/artifacts"
  # shellcheck disable=SC2046,SC2086
  "$FUZZ_BIN/fuzz_$harness" $(fuzz_flags "$harness") -seed="${FX_FUZZ_SEED:-1}" -max_total_time="$seconds" \
    -artifact_prefix="$work/$harness/artifacts/" "$work/$harness/corpus" $(fuzz_seeds "$harness") \
    >"$work/$harness/log" 2>&1
}

failed=()
for ((i = 0; i < ${#FUZZ_HARNESSES[@]}; i += 2)); do
  pids=()
  for harness in "${FUZZ_HARNESSES[@]:i:2}"; do
    run_one "$harness" &
    pids+=("$!:$harness")
  done
  for entry in "${pids[@]}"; do
    harness=${entry#*:}
    if wait "${entry%%:*}"; then
      echo "fuzz-smoke: $harness ok ($(grep -E '^#[0-9]+.*(DONE|pulse)' "$work/$harness/log" | tail -1))"
    else
      failed+=("$harness")
      echo "fuzz-smoke: $harness FAILED; its report:" >&2
      # The exception's message or the sanitizer's verdict first: the stack below can be long.
      grep -E "what\(\)|ERROR: |SUMMARY: |runtime error" "$work/$harness/log" | head -n 5 >&2 || true
      tail -n 25 "$work/$harness/log" >&2
      for input in "$work/$harness/artifacts/"*; do
        [ -e "$input" ] || continue
        mkdir -p "$FUZZ_BUILD/smoke-artifacts/$harness"
        cp "$input" "$FUZZ_BUILD/smoke-artifacts/$harness/"
        echo "fuzz-smoke: input kept as $FUZZ_BUILD/smoke-artifacts/$harness/$(basename "$input")" >&2
      done
    fi
  done
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz-smoke: ${#failed[@]} harness(es) failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz-smoke: all ${#FUZZ_HARNESSES[@]} harnesses ran ${seconds} s each with no finding"
