#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A long fuzz run of one harness: scripts/fuzz.sh HARNESS SECONDS [libFuzzer flags...]
# e.g. scripts/fuzz.sh graph 600, or scripts/fuzz.sh paste 600 -fork=1 -ignore_crashes=1.
# The corpus grows in build/fuzz/corpus/HARNESS (kept between runs); crashes, timeouts and
# leaks are written to build/fuzz/artifacts/HARNESS/. See docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/fuzz-env.sh
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz.sh HARNESS SECONDS [libFuzzer flags...]; harnesses: ${FUZZ_HARNESSES[*]}" >&2
  exit 2
fi
harness=$1 seconds=$2
shift 2
seeds=$(fuzz_seeds "$harness")
fuzz_build
corpus=$FUZZ_BUILD/corpus/$harness artifacts=$FUZZ_BUILD/artifacts/$harness
mkdir -p "$corpus" "$artifacts"
# shellcheck disable=SC2046,SC2086  # the flag and seed lists are meant to split into words
exec "$FUZZ_BIN/fuzz_$harness" $(fuzz_flags "$harness") -max_total_time="$seconds" \
  -artifact_prefix="$artifacts/" "$@" "$corpus" $seeds
