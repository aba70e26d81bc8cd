#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Formats the C++ sources with .clang-format (clang-format 14, as on Debian 12).
#   scripts/format.sh           rewrite every file that is not formatted
#   scripts/format.sh --check   change nothing; list the files that are not formatted and
#                               exit 1 when there is one (for CI)
#   scripts/format.sh [--check] FILE...   only these files
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
clang_format="${CLANG_FORMAT:-clang-format}"
command -v "$clang_format" >/dev/null || { echo "format.sh: $clang_format not found (scripts/deps.sh installs it)" >&2; exit 2; }
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'include/*.hpp' 'tools/*.cpp' 'tests/*.cpp' 'tests/*.hpp' \
                                    'bench/*.cpp' 'bench/*.hpp' 'fuzz/*.cpp' 'fuzz/*.hpp' 'examples/*.cpp' \
                                    'python/*.cpp' 'python/*.hpp')
fi
bad=0
for f in "${files[@]}"; do
  if [ "$check" = 1 ]; then
    if ! "$clang_format" --style=file "$f" | cmp -s - "$f"; then
      echo "not formatted: $f"
      bad=1
    fi
  else
    "$clang_format" --style=file -i "$f"
  fi
done
if [ "$check" = 1 ] && [ "$bad" = 1 ]; then
  echo "run scripts/format.sh to format them" >&2
  exit 1
fi
exit 0
