#!/usr/bin/env bash
# The main job on the embedded defaults: builds mirsplan, starts
# mirsplan-server as it comes (127.0.0.1:8080, data in ./data), uploads the
# shipped synthetic abdomen, plans it with curl (POST /v1/plans?wait=) and
# prints the summary, then stops the server with SIGTERM.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash docker/build.sh
log=$(mktemp)
build/server/mirsplan-server >"$log" 2>"$log.err" &
server=$!
trap 'kill -TERM "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; rm -f "$log" "$log.err"' EXIT
for _ in $(seq 100); do
  grep -q listening "$log" && break
  kill -0 "$server" 2>/dev/null || { cat "$log.err" >&2; exit 1; }
  sleep 0.1
done
grep listening "$log"
export MIRSPLAN_URL=http://127.0.0.1:8080
scene=$(clients/curl/upload-scene.sh clients/examples/synthetic-abdomen.scene.json)
echo "scene $scene uploaded"
clients/curl/plan.sh "$scene" clients/examples/synthetic-abdomen.request.json 120
