#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every source file of libvac starts with its licence line (after a shebang):
#   // SPDX-License-Identifier: MIT      C++ sources and headers, .def, .proto, .map
#   # SPDX-License-Identifier: MIT       shell, Python, CMake
#   scripts/spdx.sh --check [DIR]   lists the files without it; exit 1 when there is one
#   scripts/spdx.sh --fix [DIR]     adds it as the first line (after a shebang)
# DIR (default: the checkout) is walked through git when it is the top of a git work tree
# (tracked and unignored files), otherwise with find. Data files (conformance files, test inputs, corpora) are not source files.
set -euo pipefail
mode="${1:-}"
root="${2:-$(cd "$(dirname "$0")/.." && pwd)}"
if [ "$mode" != --check ] && [ "$mode" != --fix ]; then
  echo "usage: scripts/spdx.sh --check|--fix [DIR]" >&2
  exit 2
fi
cd "$root"

tag="SPDX-License-Identifier: MIT"

# The comment leader of a source file, or nothing when it is not a source file.
leader() {
  case "$1" in
    *.cpp|*.hpp|*.h|*.cc|*.def|*.proto|*.hpp.in) echo "//" ;;
    *.map) echo "/*" ;;
    *.sh|*.py|*.cmake|*/CMakeLists.txt|CMakeLists.txt|*.cmake.in) echo "#" ;;
    *) ;;
  esac
}

list_files() {
  if [ "$(git rev-parse --show-toplevel 2>/dev/null || true)" = "$(pwd -P)" ]; then
    git ls-files --cached --others --exclude-standard
  else
    find . -type f ! -path './.git/*' ! -path './build*' | sed 's|^\./||'
  fi
}

missing=0
while IFS= read -r f; do
  case "$f" in
    conformance/*/*|tests/data/*|fuzz/regressions/*|build*/*) continue ;;
  esac
  [ -f "$f" ] || continue
  lead="$(leader "$f")"
  [ -n "$lead" ] || continue
  # The line must be the first one, or the second after a shebang.
  if head -n 2 "$f" | grep -q "$tag"; then continue; fi
  if [ "$mode" = --check ]; then
    echo "$f"
    missing=$((missing + 1))
    continue
  fi
  line="$lead $tag"
  [ "$lead" = "/*" ] && line="/* $tag */"
  tmp="$(mktemp)"
  if head -n 1 "$f" | grep -q '^#!'; then
    { head -n 1 "$f"; echo "$line"; tail -n +2 "$f"; } >"$tmp"
  else
    { echo "$line"; cat "$f"; } >"$tmp"
  fi
  chmod --reference="$f" "$tmp"
  mv "$tmp" "$f"
done < <(list_files | sort)

if [ "$mode" = --check ] && [ "$missing" -gt 0 ]; then
  echo "spdx: $missing source files without the line '$tag' (scripts/spdx.sh --fix adds it)" >&2
  exit 1
fi
