#!/usr/bin/env bash
# The main job on the embedded defaults: builds mirsplan, plans the shipped
# synthetic abdomen and prints the summary; the result document goes to
# build/example-result.json.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash docker/build.sh
build/clients/cli/mirsplan plan \
  --scene clients/examples/synthetic-abdomen.scene.json \
  --request clients/examples/synthetic-abdomen.request.json \
  --out build/example-result.json
echo "result: build/example-result.json"
