#!/usr/bin/env bash
# Checks that the tracked C++ sources (engine/, editor/, tests/, bench/) are formatted as
# .clang-format says, with clang-format 14 (Debian's clang-format-14). Lists every file that
# would change and exits 1 if any would; writes nothing. `--fix` formats them in place instead.
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format="${CLANG_FORMAT:-clang-format-14}"
mapfile -t files < <(git ls-files -- 'engine/*.cpp' 'engine/*.h' 'editor/*.cpp' 'editor/*.h' \
                                     'tests/*.cpp' 'tests/*.h' 'bench/*.cpp' 'bench/*.h')
if [ "${1:-}" = "--fix" ]; then
  "$clang_format" -i --style=file "${files[@]}"
  exit 0
fi
"$clang_format" --dry-run -Werror --style=file "${files[@]}"
