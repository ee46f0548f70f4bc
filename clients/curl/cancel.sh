#!/usr/bin/env bash
# Cancels a queued or running plan (it ends "cancelled", keeping its best
# result so far), or removes a finished one.
#
#   usage: cancel.sh PLAN_ID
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
code=$(curl -sS -o "$body" -w '%{http_code}' "${auth[@]}" -X DELETE "$url/v1/plans/$1")
case "$code" in
  202) status=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["status"])' "$body")
       echo "plan $1: cancelling (status $status)" ;;
  204) echo "plan $1: removed" ;;
  *)   echo "cancel: HTTP $code from DELETE $url/v1/plans/$1" >&2
       cat "$body" >&2; echo >&2
       exit 1 ;;
esac
