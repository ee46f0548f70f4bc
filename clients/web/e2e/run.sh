#!/usr/bin/env bash
# The web UI's browser tests against the real server (issue 11).
# Usage: clients/web/e2e/run.sh SERVER_BINARY WEB_ROOT [playwright test arguments...]
#   SERVER_BINARY  mirsplan-server
#   WEB_ROOT       the built UI (npm run build writes clients/web/dist)
# Starts mirsplan-server on a free loopback port with its data in a temporary
# folder, serving WEB_ROOT at /, runs Playwright (Debian's chromium) with the
# server's URL in MIRSPLAN_WEB_URL, stops the server and removes the folder on
# any exit. The exit status is the tests'.
# Environment:
#   MIRSPLAN_SCREENSHOT_DIR  save the README's screenshots there (e.g. docs)
#   MIRSPLAN_E2E_CONFIG      Playwright config (default e2e/playwright.config.ts;
#                            e2e/measure.sh uses e2e/measure.config.ts)
#   MIRSPLAN_E2E_OUTPUT      keep Playwright's traces of failures there
#                            (default: inside the temporary folder, removed)
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 SERVER_BINARY WEB_ROOT [playwright test arguments...]" >&2
  exit 2
fi
server=$(realpath "$1")
web_root=$(realpath "$2")
shift 2
web_dir=$(cd "$(dirname "$0")/.." && pwd)
config=${MIRSPLAN_E2E_CONFIG:-e2e/playwright.config.ts}
playwright="$web_dir/node_modules/.bin/playwright"
[ -x "$server" ] || { echo "$0: no server binary at $server" >&2; exit 2; }
[ -f "$web_root/index.html" ] || { echo "$0: no index.html in $web_root (build the UI first)" >&2; exit 2; }
[ -x "$playwright" ] || { echo "$0: no $playwright (run npm ci in $web_dir)" >&2; exit 2; }
if [ -n "${MIRSPLAN_SCREENSHOT_DIR:-}" ]; then
  mkdir -p "$MIRSPLAN_SCREENSHOT_DIR"
  MIRSPLAN_SCREENSHOT_DIR=$(realpath "$MIRSPLAN_SCREENSHOT_DIR")
  export MIRSPLAN_SCREENSHOT_DIR
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/mirsplan-e2e.XXXXXX")
server_pid=
cleanup() {
  local status=$?
  if [ -n "$server_pid" ]; then
    kill "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
  fi
  if [ "$status" -ne 0 ] && [ -s "$work/server.log" ]; then
    echo "--- mirsplan-server log (last 40 lines) ---" >&2
    tail -n 40 "$work/server.log" >&2
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

"$server" --host 127.0.0.1 --port 0 --data-dir "$work/data" --web-root "$web_root" --workers 2 \
  >"$work/server.out" 2>"$work/server.log" &
server_pid=$!
for _ in $(seq 200); do
  grep -q listening "$work/server.out" && break
  if ! kill -0 "$server_pid" 2>/dev/null; then
    echo "$0: mirsplan-server exited before listening" >&2
    server_pid=
    exit 1
  fi
  sleep 0.05
done
url=$(grep -o 'http://[^ ]*' "$work/server.out" | head -n 1)
[ -n "$url" ] || { echo "$0: mirsplan-server did not print its URL" >&2; exit 1; }
echo "mirsplan-server $url (web root $web_root)"

cd "$web_dir"
set +e
MIRSPLAN_WEB_URL="$url" MIRSPLAN_E2E_OUTPUT="${MIRSPLAN_E2E_OUTPUT:-$work/results}" \
  "$playwright" test -c "$config" "$@"
status=$?
set -e
exit "$status"
