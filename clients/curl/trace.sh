#!/usr/bin/env bash
# Prints a finished plan's penetration-depth trace, one "u pd" line per sampled
# pose (pd is the stiffness-weighted depth), after a "# u pd" header: ready
# for gnuplot or a spreadsheet.
#
#   usage: trace.sh PLAN_ID
#
# MIRSPLAN_URL (default http://127.0.0.1:8080), MIRSPLAN_TOKEN as for
# upload-scene.sh.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 PLAN_ID" >&2; exit 2; }
url="${MIRSPLAN_URL:-http://127.0.0.1:8080}"
auth=()
[ -z "${MIRSPLAN_TOKEN:-}" ] || auth=(-H "Authorization: Bearer $MIRSPLAN_TOKEN")

body=$(mktemp)
trap 'rm -f "$body"' EXIT
code=$(curl -sS -o "$body" -w '%{http_code}' "${auth[@]}" "$url/v1/plans/$1")
if [ "$code" != 200 ]; then
  echo "trace: HTTP $code from GET $url/v1/plans/$1" >&2
  cat "$body" >&2; echo >&2
  exit 1
fi
python3 - "$body" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
if not plan.get("result"):
    sys.exit("trace: plan %s is %s and has no result yet" % (plan["id"], plan["status"]))
print("# u pd")
for sample in plan["result"]["trace"]:
    print(repr(sample["u"]), repr(sample["pd"]))
PY
