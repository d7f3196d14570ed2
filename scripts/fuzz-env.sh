# SPDX-License-Identifier: MIT
# Sourced by scripts/fuzz.sh and scripts/fuzz-smoke.sh: where each harness's seeds, dictionary
# and working corpus live, and the libFuzzer flags every run uses (docs/fuzzing.md).
FUZZ_BUILD=build/fuzz
FUZZ_BIN=$FUZZ_BUILD/tests/fuzz
FUZZ_HARNESSES=(graph node_file paste image group)
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

# The committed seeds, then the project's own files of that kind (read only: libFuzzer writes
# new inputs to the first corpus folder only).
fuzz_seeds() {
  case "$1" in
    graph | paste) echo "tests/fuzz/corpus/$1 graphs" ;;
    node_file) echo "tests/fuzz/corpus/$1 nodes" ;;
    image) echo "tests/fuzz/corpus/$1" ;;
    group) echo "tests/fuzz/corpus/$1 nodes/groups" ;;
    *) echo "unknown harness '$1' (expected one of ${FUZZ_HARNESSES[*]})" >&2; return 2 ;;
  esac
}

fuzz_flags() {
  local dict=$1 max_len=16384
  [ "$1" = paste ] && dict=graph
  [ "$1" = group ] && dict=graph
  [ "$1" = image ] && max_len=65536
  # A timeout is a finding too (quadratic paths); 30 s leaves room for ASan's slowdown.
  echo "-dict=tests/fuzz/dict/$dict.dict -max_len=$max_len -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 -print_funcs=0"
}

fuzz_build() {
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
}
