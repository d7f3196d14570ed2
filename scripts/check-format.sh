#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Checks that the tracked C++ sources (engine/, editor/, tests/, bench/) are formatted as
# .clang-format says, with clang-format 14 (Debian's clang-format-14). Lists every file that
# would change and exits 1 if any would; writes nothing. `--fix` formats them in place instead.
# It also checks that every tracked source file (C++, shell, CMake) names its licence in its
# first lines (`SPDX-License-Identifier: MIT`, LICENSE); `--fix` does not add that line.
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
mapfile -t sources < <(git ls-files -- '*.cpp' '*.h' '*.sh' '*.cmake' 'CMakeLists.txt' '*/CMakeLists.txt' .ci/run \
                                       editor/web/page_template.html | grep -v '^tests/data/')
missing=0
for f in "${sources[@]}"; do
  if ! head -n 3 "$f" | grep 'SPDX-License-Identifier: MIT' > /dev/null; then
    echo "$f: no 'SPDX-License-Identifier: MIT' line in its first three lines (LICENSE)" >&2
    missing=1
  fi
done
exit "$missing"
