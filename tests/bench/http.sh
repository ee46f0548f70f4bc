#!/usr/bin/env bash
# HTTP throughput of mirsplan-server on loopback, measured with wrk (Debian
# package): GET /v1/plans/{id} of a finished plan, and POST
# /v1/scenes/{id}/evaluate of the straight line of the cholecystectomy
# request on the real abdomen (100 poses, 59 parts).
# Usage: tests/bench/http.sh [build dir] [seconds per run]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
seconds=${2:-10}
shared=${MIRSPLAN_SHARED_DIR:-../shared}
command -v wrk >/dev/null || { apt-get install -y -qq wrk >/dev/null; }
work=$(mktemp -d)
trap 'kill "$server" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$work"' EXIT
"$build/server/mirsplan-server" --port 0 --data-dir :memory: --workers 2 >"$work/out" 2>/dev/null &
server=$!
for _ in $(seq 50); do grep -q listening "$work/out" && break; sleep 0.1; done
base=$(grep -o 'http://[^ ]*' "$work/out")
json() { /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)$1)"; }
scene=$(curl -sf -H 'Content-Type: application/json' --data-binary @"$shared/anatomy/hubmap-vh-male/scene.json" "$base/v1/scenes" | json "['id']")
request="$shared/anatomy/hubmap-vh-male/requests/cholecystectomy.json"
/usr/bin/python3 - "$request" "$scene" "$work" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
json.dump({"entry_point": r["entry_point"], "probe": r["probe"],
           "control_points": [r["start"], r["goal"]], "steps": r["steps"]}, open(sys.argv[3] + "/evaluate.json", "w"))
r["scene_id"] = sys.argv[2]
r["optimizer"] = {"max_evaluations": 500}
json.dump(r, open(sys.argv[3] + "/plan.json", "w"))
PY
plan=$(curl -sf -H 'Content-Type: application/json' --data-binary @"$work/plan.json" "$base/v1/plans?wait=60" | json "['id']")
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), server --workers 2; wrk -t2 -c16 -d${seconds}s"
echo "GET /v1/plans/{id}:"
wrk -t2 -c16 -d"${seconds}s" "$base/v1/plans/$plan" | grep -E "Requests/sec|Latency|requests in"
echo "POST /v1/scenes/{id}/evaluate (100 poses, real abdomen):"
WRK_BODY_FILE="$work/evaluate.json" wrk -t2 -c16 -d"${seconds}s" -s tests/bench/wrk-post.lua "$base/v1/scenes/$scene/evaluate" |
  grep -E "Requests/sec|Latency|requests in|Non-2xx"
