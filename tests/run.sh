#!/usr/bin/env bash
# The whole test suite on a fresh Debian bookworm machine: installs the
# dependencies, builds, runs every test under CTest, then the containerised
# integration test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash docker/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
cd ..
# The image users run, built with podman and tested over HTTP.
bash tests/container/run.sh
