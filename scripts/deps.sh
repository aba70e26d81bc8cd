#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages libvac needs to build and test (only those missing).
set -euo pipefail
packages=(
  g++ clang cmake ninja-build pkg-config ccache binutils
  libpugixml-dev zlib1g-dev
  libprotobuf-dev protobuf-compiler  # the tests' oracle and the benchmarks; no library links it
  libgtest-dev libgmock-dev libbenchmark-dev
  libxml2-utils librsvg2-bin libpng-dev python3
  chromium
  clang-format clang-tidy
  libxml2-dev
  python3-jsonschema
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
  python3-setuptools python3-wheel python3-pip python3-venv
  doxygen
  locales
)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
# A locale whose decimal mark is a comma, for the locale-independence test (tests/locale_test.cpp).
if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO localedef -i de_DE -f UTF-8 de_DE.UTF-8 || echo "deps.sh: could not make de_DE.UTF-8; tests/locale_test.cpp will skip"
fi
