#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Short bounded libFuzzer run of every fuzz target (scripts/test.sh calls it): a clang build in
# build-fuzz (libFuzzer + ASan + UBSan), then each target on its seeds and regression files for
# a fixed number of executions with a fixed seed, so that a run is the same sequence of inputs on
# every machine and a pass here is a pass in CI; SECONDS only caps a slow machine. Fails on any
# crash, leak, timeout, out-of-memory or sanitizer report; the input that did it is left in
# build-fuzz/artifacts/<target>/.
#   fuzz/run.sh [SECONDS] [REGULAR_BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
regular="${2:-build}"
jobs="$(nproc)"

# VAC_WERROR=ON in the environment (CI) treats warnings as errors.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVAC_SANITIZE=ON -DVAC_FUZZ_LIBFUZZER=ON -DVAC_BUILD_TESTS=OFF -DVAC_BUILD_TOOLS=OFF \
  -DVAC_INSTALL=OFF -DVAC_WERROR="${VAC_WERROR:-OFF}" >/dev/null
cmake --build build-fuzz -j"$jobs"

corpus=build-fuzz/ci-corpus
rm -rf "$corpus"
bash fuzz/build_corpus.sh "$corpus" "$regular"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Executions per target: about 20-30 s each on a calm 2-core machine.
runs_of() {
  case "$1" in
    binary) echo 400000 ;;
    roundtrip) echo 60000 ;;
    xml_differential) echo 300000 ;;
    xml) echo 20000 ;;
    extreme) echo 12000 ;;
    *) echo 9000 ;;
  esac
}
failed=()
while read -r t; do
  [ -n "$t" ] || continue
  dict=fuzz/vac.dict
  [ "$t" = vec ] && dict=fuzz/vec.dict
  mkdir -p "$corpus/$t" "build-fuzz/artifacts/$t"
  regressions=()
  [ -d fuzz/regressions/"$t" ] && regressions=(fuzz/regressions/"$t")
  log="build-fuzz/ci-$t.log"
  runs="$(runs_of "$t")"
  echo "fuzz: $t, $runs runs (at most ${seconds}s)"
  if build-fuzz/fuzz/fuzz_"$t" -seed=1 -runs="$runs" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
       -max_len=32768 -dict="$dict" -print_final_stats=1 \
       -artifact_prefix="build-fuzz/artifacts/$t/" "$corpus/$t" "${regressions[@]}" >"$log" 2>&1; then
    grep -E "^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+.*DONE" "$log" | sed "s/^/  $t: /" || true
  else
    echo "fuzz: $t FAILED (log $log):"
    tail -n 40 "$log"
    failed+=("$t")
  fi
done < build-fuzz/fuzz/targets.txt
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failing targets: ${failed[*]}"
  exit 1
fi
