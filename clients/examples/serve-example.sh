#!/usr/bin/env bash
# The main job on the embedded defaults: builds mirsplan (the web UI too),
# starts mirsplan-server as it comes (127.0.0.1:8080, data in ./data),
# uploads the shipped synthetic abdomen, plans it with curl (POST
# /v1/plans?wait=), prints the summary and the planning UI's URL of that
# plan. From a terminal the server then keeps serving the UI until Ctrl-C;
# otherwise (CI, a pipe) it stops with SIGTERM. MIRSPLAN_KEEP_SERVING=1 or 0
# overrides that choice.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash docker/build.sh
log=$(mktemp)
build/server/mirsplan-server >"$log" 2>"$log.err" &
server=$!
trap 'kill -TERM "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; rm -f "$log" "$log.err" "$log.plan"' EXIT
for _ in $(seq 100); do
  grep -q listening "$log" && break
  kill -0 "$server" 2>/dev/null || { cat "$log.err" >&2; exit 1; }
  sleep 0.1
done
grep listening "$log"
export MIRSPLAN_URL=http://127.0.0.1:8080
scene=$(clients/curl/upload-scene.sh clients/examples/synthetic-abdomen.scene.json)
echo "scene $scene uploaded"
clients/curl/plan.sh "$scene" clients/examples/synthetic-abdomen.request.json 120 | tee "$log.plan"
plan=$(sed -n '1s/^plan \([^:]*\):.*/\1/p' "$log.plan")
echo
echo "Planning UI: $MIRSPLAN_URL/   (this plan: $MIRSPLAN_URL/#/plans/$plan)"
keep=${MIRSPLAN_KEEP_SERVING:-}
[ -n "$keep" ] || { [ -t 0 ] && [ -t 1 ] && keep=1 || keep=0; }
if [ "$keep" = 1 ]; then
  echo "mirsplan-server keeps serving; open the URL in a browser. Ctrl-C stops it."
  trap 'echo; echo stopping' INT
  wait "$server" || true
fi
