#!/usr/bin/env bash
# The optimiser benchmarks of the README, on the whole benchmark set: the
# shipped example, both HuBMAP requests and the cluttered abdomen
# (scene-gen --clutter 40). Each run compares the methods over seeds 1..N in
# every Table I cell and updates tests/bench/optima/ when a run beats the
# best-known G there. Outputs go to build/bench/.
#   bash tests/bench/optimisers.sh [SEEDS] [METHODS]
set -euo pipefail
cd "$(dirname "$0")/../.."
seeds=${1:-40}
methods=${2:-DEFAULT,nelder-mead}
cli=build/clients/cli/mirsplan
hubmap=${MIRSPLAN_SHARED_DIR:-../shared}/anatomy/hubmap-vh-male
mkdir -p build/bench
"$cli" scene-gen --clutter 40 --scene-out build/bench/clutter.scene.json --request-out build/bench/clutter.request.json
run() {  # name, then the workload's arguments
  local name=$1; shift
  echo "== $name: bench table1 $* --compare $methods --seeds $seeds" >&2
  "$cli" bench table1 "$@" --compare "$methods" --seeds "$seeds" > "build/bench/$name.txt" 2> "build/bench/$name.log"
  tail -n "$(( $(tr -cd , <<<"$methods" | wc -c) + 3 ))" "build/bench/$name.txt"
}
run example
run clutter --scene build/bench/clutter.scene.json --request build/bench/clutter.request.json
run kidney --scene "$hubmap/scene.json" --request "$hubmap/requests/kidney-approach.json"
run cholecystectomy --scene "$hubmap/scene.json" --request "$hubmap/requests/cholecystectomy.json"
