#!/usr/bin/env bash
# Installs the dependencies and builds mirsplan (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash docker/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
