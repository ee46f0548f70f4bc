#!/usr/bin/env bash
# The whole test suite on a fresh Debian bookworm machine: installs the
# dependencies, builds, and runs every test under CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash docker/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
