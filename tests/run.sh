#!/usr/bin/env bash
# The whole test suite on a fresh Debian bookworm machine: installs the
# dependencies, builds, runs the containerised integration test (the image
# users run, built with podman and tested over HTTP), the unit tests under
# ASan+UBSan (-Werror) and TSan (tests/sanitizers.sh), then every test under
# CTest, whose summary closes the output.
set -euo pipefail
cd "$(dirname "$0")/.."
bash docker/build.sh
bash tests/container/run.sh
bash tests/sanitizers.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
