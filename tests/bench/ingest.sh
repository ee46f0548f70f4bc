#!/usr/bin/env bash
# Ingest of a 1,000,000-point scene (issue 10, item 4): mirsplan bench ingest
# (parse, hulls + lookup tables, broad phase, stored text; old way and new
# way side by side), then POST /v1/scenes end to end with curl against
# mirsplan-server on loopback, with the server's own split of the request
# (its log line: parse, hulls and broad phase, store). Median of 5 POSTs.
# Usage: tests/bench/ingest.sh [build dir] [points per organ]
# MIRSPLAN_BASELINE_SERVER=path/to/an/older/mirsplan-server adds its POST
# times in the same run, for a before/after comparison.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
points=${2:-100000}
work=$(mktemp -d)
servers=()
trap 'for p in "${servers[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$work"' EXIT
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/clients/cli/mirsplan" scene-gen --points "$points" --scene-out "$work/scene.json" \
  --request-out "$work/request.json" 2>&1
"$build/clients/cli/mirsplan" bench ingest --scene "$work/scene.json"
median() { sort -n | awk '{v[NR]=$1} END {print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }

# POST the scene 5 times to a fresh server (data in a temporary folder); prints the median.
post_times() {
  local binary=$1 name=$2 out="$work/$2.out" log="$work/$2.log"
  "$binary" --port 0 --data-dir "$work/$name-data" --workers "$(nproc)" >"$out" 2>"$log" &
  servers+=($!)
  for _ in $(seq 100); do grep -q listening "$out" && break; sleep 0.1; done
  local base
  base=$(grep -o 'http://[^ ]*' "$out")
  for _ in 1 2 3 4 5; do
    curl -sf -o /dev/null -w '%{time_total}\n' -H 'Content-Type: application/json' \
      --data-binary @"$work/scene.json" "$base/v1/scenes"
  done | median
}

echo "POST /v1/scenes ($(stat -c %s "$work/scene.json") bytes), median of 5, seconds:"
if [ -n "${MIRSPLAN_BASELINE_SERVER:-}" ]; then
  echo "  baseline ($MIRSPLAN_BASELINE_SERVER): $(post_times "$MIRSPLAN_BASELINE_SERVER" baseline)"
fi
echo "  $build/server/mirsplan-server: $(post_times "$build/server/mirsplan-server" current)"
echo "  its split of each request (log):"
grep -o 'parse [0-9]* ms, hulls and broad phase [0-9]* ms, store [0-9]* ms' "$work/current.log" |
  sed 's/^/    /'
