#!/usr/bin/env bash
# The optimiser benchmarks of docs/benchmarks.md, on the whole benchmark set: the
# shipped example, both HuBMAP requests and the cluttered abdomen
# (scene-gen --clutter 40). Each run compares the methods over seeds 1..N in
# the Table I cells (all 15 unless CELLS is given, e.g. 3x100,5x100) and
# updates tests/bench/optima/ when a run beats the best-known G there.
# Outputs go to build/bench/, named after the workload and OUT (a tag, empty
# by default). WORKLOADS picks some of example,clutter,kidney,cholecystectomy.
#   bash tests/bench/optimisers.sh [SEEDS] [METHODS] [CELLS]
set -euo pipefail
cd "$(dirname "$0")/../.."
seeds=${1:-40}
methods=${2:-DEFAULT,nelder-mead}
cells=${3:-}
workloads=,${WORKLOADS:-example,clutter,kidney,cholecystectomy},
tag=${OUT:+-$OUT}
cli=build/clients/cli/mirsplan
hubmap=${MIRSPLAN_SHARED_DIR:-../shared}/anatomy/hubmap-vh-male
mkdir -p build/bench
"$cli" scene-gen --clutter 40 --scene-out build/bench/clutter.scene.json --request-out build/bench/clutter.request.json
run() {  # name, then the workload's arguments
  local name=$1; shift
  [[ $workloads == *",$name,"* ]] || return 0
  local args=("$@" --compare "$methods" --seeds "$seeds")
  [[ -z $cells ]] || args+=(--cells "$cells")
  echo "== $name: bench table1 ${args[*]}" >&2
  "$cli" bench table1 "${args[@]}" > "build/bench/$name$tag.txt" 2> "build/bench/$name$tag.log"
  tail -n "$(( $(tr -cd , <<<"$methods" | wc -c) + 3 ))" "build/bench/$name$tag.txt"
}
run example
run clutter --scene build/bench/clutter.scene.json --request build/bench/clutter.request.json
run kidney --scene "$hubmap/scene.json" --request "$hubmap/requests/kidney-approach.json"
run cholecystectomy --scene "$hubmap/scene.json" --request "$hubmap/requests/cholecystectomy.json"
