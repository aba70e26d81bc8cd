#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every test: a release build (including the installed-package tests), a shared-library
# build (its installed-package tests: components, pkg-config, exported symbols, examples), an
# AddressSanitizer + UndefinedBehaviorSanitizer build, each running its CTest suite, and a
# short bounded libFuzzer run of every fuzz target. Every build treats warnings as errors.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
jobs="$(nproc)"
start=$SECONDS
phase() { echo "test.sh: $1 after $((SECONDS - start)) s"; }

# ccache, when there, lets the shared build reuse the release build's objects (same flags).
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$PWD"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

# Every source file carries its licence line (scripts/spdx.sh --fix adds a missing one).
bash scripts/spdx.sh --check
# Every C++ source is formatted with .clang-format (scripts/format.sh formats them).
bash scripts/format.sh --check

# The release build also builds the Python package (python/) for Debian's python3, which
# deps.sh gives pybind11, NumPy and pytest; CTest runs its pytest suite (python.pytest).
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DVAC_WERROR=ON -DVAC_BUILD_PYTHON=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}"
cmake --build build -j"$jobs"
(cd build && ctest -j"$jobs" --output-on-failure --timeout 900)
phase "release build and tests"

cmake -S . -B build-shared -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DVAC_WERROR=ON \
  "${launcher[@]}"
cmake --build build-shared -j"$jobs"
(cd build-shared && ctest -j"$jobs" --output-on-failure --timeout 900)
phase "shared build and installed-package tests"

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DVAC_SANITIZE=ON -DVAC_WERROR=ON "${launcher[@]}"
cmake --build build-asan -j"$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
(cd build-asan && ctest -j"$jobs" --output-on-failure --timeout 900)
phase "sanitizer build and tests"

# A short bounded libFuzzer run of every fuzz target (clang; fuzz/README.md).
VAC_WERROR=ON bash fuzz/run.sh 60
phase "fuzzing"
