#!/usr/bin/env bash
# Measured, not asserted (issue 11): time from opening the HuBMAP scene's page
# to the scene drawn, and the frame rate while orbiting, in headless Chromium
# (SwiftShader WebGL); the median of MIRSPLAN_MEASURE_RUNS runs (default 5).
# Usage: clients/web/e2e/measure.sh SERVER_BINARY WEB_ROOT
# The HuBMAP scene is read from $MIRSPLAN_SHARED_DIR/anatomy/hubmap-vh-male/scene.json
# (default: ../shared beside the checkout).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "browser: $(${MIRSPLAN_CHROMIUM:-/usr/bin/chromium} --version 2>/dev/null | head -n 1), headless"
MIRSPLAN_E2E_CONFIG=e2e/measure.config.ts exec "$here/run.sh" "$@"
