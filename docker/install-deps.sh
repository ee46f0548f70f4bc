#!/usr/bin/env bash
# Installs what mirsplan needs to build and test on Debian bookworm, from
# Debian's archive only. Used by the README's commands, .ci/run and the
# Dockerfile. Skips apt entirely when everything is already there.
set -euo pipefail

packages=(
  cmake g++ make pkg-config ccache
  libeigen3-dev libccd-dev libqhull-dev libnlopt-dev nlohmann-json3-dev
  libcpp-httplib-dev libspdlog-dev libsqlite3-dev libpq-dev libssl-dev
  libnifti2-dev zlib1g-dev libbullet-dev
  nodejs
)
# The test suites' packages are listed in docker/test-packages.txt;
# MIRSPLAN_NO_TEST_DEPS=1 (the Dockerfile's build stage) leaves them out.
if [ "${MIRSPLAN_NO_TEST_DEPS:-0}" != 1 ]; then
  list="$(dirname "$0")/test-packages.txt"
  packages+=($(sed 's/#.*//' "$list"))
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
apt_install() {
  local as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  echo "installing: $*" >&2
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}
[ ${#missing[@]} -eq 0 ] || apt_install "${missing[@]}"
# The web UI is built with npm. Some nodejs packages bring it (and conflict
# with Debian's npm package); Debian bookworm's own nodejs 18 does not. So
# npm is asked for only after nodejs is in, and only when it did not come along.
command -v npm >/dev/null || apt_install npm
