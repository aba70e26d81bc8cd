#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the seed corpora of every fuzz target into a directory (default build-fuzz/corpus):
# each .vac of conformance/ and each .vec of conformance/vpaint and of the team's shared VPaint
# files ($VAC_SHARED_DIR/data/vpaint, by default ../shared beside the checkout),
# as written and re-encoded in every encoding (canonical XML, binary, compressed binary,
# .vec), plus the regression files. Needs a regular build of vac_fuzz_seeds (build/).
#   fuzz/build_corpus.sh [OUT_DIR] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build-fuzz/corpus}"
build="${2:-build}"
cmake --build "$build" --target vac_fuzz_seeds >/dev/null
inputs=(conformance tests/data)
shared="${VAC_SHARED_DIR:-../shared}"
if [ -d "$shared/data/vpaint" ]; then inputs+=("$shared/data/vpaint"); fi
"$build/fuzz/vac_fuzz_seeds" "$out" "${inputs[@]}"
for t in fuzz/regressions/*/; do
  name="$(basename "$t")"
  mkdir -p "$out/$name"
  find "$t" -type f ! -name '.*' -exec cp {} "$out/$name/" \;
done
