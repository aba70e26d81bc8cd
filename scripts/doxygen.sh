#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the API reference (docs/Doxyfile) into OUT (default build/docs): every public
# declaration documented, any Doxygen warning an error. Exit 77 (a CTest skip) when doxygen
# is not installed; scripts/deps.sh installs it, and CI has it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/build/docs}"
if ! command -v doxygen >/dev/null 2>&1; then
  echo "doxygen not found: the API reference is not checked (scripts/deps.sh installs it)"
  exit 77
fi
mkdir -p "$out"
cd "$root"
VAC_DOXYGEN_OUT="$out" doxygen docs/Doxyfile
echo "API reference: $out/html/index.html"
