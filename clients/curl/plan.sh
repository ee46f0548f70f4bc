#!/usr/bin/env bash
# Plans on an uploaded scene in one call (POST /v1/plans?wait=...) and prints
# the summary; the first line is "plan <id>: <status>".
#
#   usage: plan.sh SCENE_ID REQUEST.json [WAIT_SECONDS]   (wait default 60)
#   e.g.:  clients/curl/plan.sh "$scene" clients/examples/synthetic-abdomen.request.json
#
# When the wait runs out first, it prints the plan's status and how to follow
# it. MIRSPLAN_URL (default http://127.0.0.1:8080), MIRSPLAN_TOKEN as for
# upload-scene.sh.
set -euo pipefail
[ $# -ge 2 ] && [ $# -le 3 ] || { echo "usage: $0 SCENE_ID REQUEST.json [WAIT_SECONDS]" >&2; exit 2; }
url="${MIRSPLAN_URL:-http://127.0.0.1:8080}"
auth=()
[ -z "${MIRSPLAN_TOKEN:-}" ] || auth=(-H "Authorization: Bearer $MIRSPLAN_TOKEN")
scene_id=$1 request=$2 wait=${3:-60}

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The plan request plus "scene_id".
python3 -c 'import json, sys
doc = json.load(open(sys.argv[1]))
doc["scene_id"] = sys.argv[2]
json.dump(doc, sys.stdout)' "$request" "$scene_id" >"$tmp/body.json"

code=$(curl -sS -o "$tmp/plan.json" -w '%{http_code}' "${auth[@]}" \
  -H 'Content-Type: application/json' --data-binary @"$tmp/body.json" "$url/v1/plans?wait=$wait")
if [ "$code" != 200 ] && [ "$code" != 202 ]; then
  echo "plan: HTTP $code from POST $url/v1/plans" >&2
  cat "$tmp/plan.json" >&2; echo >&2
  exit 1
fi
python3 - "$tmp/plan.json" "$url" <<'PY'
import json, sys
plan, url = json.load(open(sys.argv[1])), sys.argv[2]
print("plan %s: %s" % (plan["id"], plan["status"]))
result = plan.get("result")
if plan["status"] in ("queued", "running"):
    print("not finished yet; follow it with: curl -N %s/v1/plans/%s/events" % (url, plan["id"]))
elif result is None:
    error = plan.get("error") or {}
    print("no result: %s %s" % (error.get("reason", ""), error.get("message", "")))
else:
    change = 100.0 * (result["cost"] / result["initial_cost"] - 1.0) if result["initial_cost"] else 0.0
    print("cost G = %.3f (initial %.3f, %+.1f %%), G/S = %.4f%s"
          % (result["cost"], result["initial_cost"], change, result["cost_per_step"],
             ", time limit reached" if result["timed_out"] else ""))
    print("evaluations %d, restarts %d, %.0f ms" % (result["evaluations"], result["restarts"], result["elapsed_ms"]))
    print("feasible: %s" % ("yes" if result["feasible"] else "no"))
    for name, depth in sorted(result["max_penetration_by_object"].items()):
        if depth > 0:
            print("  %-20s %8.3f mm" % (name, depth))
PY
