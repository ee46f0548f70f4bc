#!/usr/bin/env bash
# The README's "Use mirsplan from C++" as a user does it: install the build
# into a prefix, move the prefix (the package must be relocatable), build the
# README's code block against it as a separate project, run it, and check its
# cost against `mirsplan plan` on the same problem (one-organ.*.json).
#   bash tests/consumer/run.sh BUILD_DIR MIRSPLAN_CLI
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=$1
cli=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The README's blocks must be this project's files, byte for byte.
python3 - "$repo/README.md" "$here" <<'PY'
import re, sys
readme, here = open(sys.argv[1]).read(), sys.argv[2]
section = readme.split("## Use mirsplan from C++", 1)[1].split("\n## ", 1)[0]
blocks = dict(re.findall(r"```(cpp|cmake)\n(.*?)```", section, re.S))
for lang, name in (("cpp", "main.cpp"), ("cmake", "CMakeLists.txt")):
    if blocks.get(lang) != open(f"{here}/{name}").read():
        sys.exit(f"README.md's {lang} block under 'Use mirsplan from C++' differs from tests/consumer/{name}")
PY

cmake --install "$build" --prefix "$work/staging" --component Development > "$work/install.log"
mv "$work/staging" "$work/prefix"
for header in mirsplan/mirsplan.h mirsplan/version.h mirsplan/api/documents.h; do
  [[ -f $work/prefix/include/$header ]] || { echo "not installed: include/$header" >&2; exit 1; }
done
for private in gjk.h epa_polytope.h separation_cache.h ccd_adapter.h multistart.h; do
  if find "$work/prefix" -name "$private" | grep -q .; then
    echo "a private header was installed: $private" >&2; exit 1
  fi
done

cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
consumer=$("$work/build/plan_one_organ")
echo "consumer: $consumer"

"$cli" plan --scene "$here/one-organ.scene.json" --request "$here/one-organ.request.json" \
  --out "$work/result.json" --quiet
python3 - "$consumer" "$work/result.json" <<'PY'
import json, re, sys
m = re.match(r"cost (\S+) \(initial (\S+)\), (\d+) evaluations, feasible: (yes|no)$", sys.argv[1])
if not m:
    sys.exit("unexpected consumer output: " + sys.argv[1])
cli = json.load(open(sys.argv[2]))
cost, initial, evaluations = float(m[1]), float(m[2]), int(m[3])
print(f"cli:      cost {cli['cost']!r} (initial {cli['initial_cost']!r}), {cli['evaluations']} evaluations")
# Same library, same request, deterministic search: the same numbers.
assert cost == cli["cost"], (cost, cli["cost"])
assert initial == cli["initial_cost"], (initial, cli["initial_cost"])
assert evaluations == cli["evaluations"], (evaluations, cli["evaluations"])
assert (m[4] == "yes") == cli["feasible"]
assert 0 < cost < initial, (cost, initial)
PY
echo "consumer package test passed"
