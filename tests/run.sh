#!/usr/bin/env bash
# The whole test suite on a fresh Debian bookworm machine: installs the
# dependencies, builds, runs the containerised integration test (the image
# users run, built with podman and tested over HTTP), the unit tests under
# ASan+UBSan (-Werror) and TSan (tests/sanitizers.sh), then every test under
# CTest. Each stage's time is printed at the end, after CTest's summary, and
# so are the compiler cache's hits (ccache) when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."

times=()
started=$SECONDS
current=""
report() {
  local rc=$?
  echo "== stage times (exit $rc${current:+, failed in $current})"
  printf '   %s\n' "${times[@]}"
  printf '   %-22s %5ds\n' total $((SECONDS - started))
  if command -v ccache >/dev/null; then
    echo "== compiler cache: $(ccache --show-stats 2>/dev/null | grep -iE '^ *hits:' | head -1 | tr -s ' ')"
  fi
}
trap report EXIT
stage() {  # <name> <command...>
  local t0=$SECONDS
  current=$1
  "${@:2}"
  current=""
  times+=("$(printf '%-22s %5ds' "$1" $((SECONDS - t0)))")
}

ctest_all() { (cd build && ctest --output-on-failure -j"$(nproc)" --timeout 900); }

stage build bash docker/build.sh
stage container bash tests/container/run.sh
stage sanitizers bash tests/sanitizers.sh
stage ctest ctest_all
