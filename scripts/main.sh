#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job: install dependencies, build (release), validate a shipped example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/tools/vac-validate conformance/valid/inbetween-cells.vac
