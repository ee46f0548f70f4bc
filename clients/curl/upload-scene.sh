#!/usr/bin/env bash
# Uploads a scene document to mirsplan-server and prints the new scene's id.
#
#   usage: upload-scene.sh SCENE.json
#   e.g.:  scene=$(clients/curl/upload-scene.sh clients/examples/synthetic-abdomen.scene.json)
#
# MIRSPLAN_URL (default http://127.0.0.1:8080) is the server; MIRSPLAN_TOKEN,
# when set, is sent as the bearer token.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 SCENE.json" >&2; exit 2; }
url="${MIRSPLAN_URL:-http://127.0.0.1:8080}"
auth=()
[ -z "${MIRSPLAN_TOKEN:-}" ] || auth=(-H "Authorization: Bearer $MIRSPLAN_TOKEN")

body=$(mktemp)
trap 'rm -f "$body"' EXIT
code=$(curl -sS -o "$body" -w '%{http_code}' "${auth[@]}" \
  -H 'Content-Type: application/json' --data-binary @"$1" "$url/v1/scenes")
if [ "$code" != 201 ]; then
  echo "upload-scene: HTTP $code from POST $url/v1/scenes" >&2
  cat "$body" >&2; echo >&2
  exit 1
fi
python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["id"])' "$body"
