#!/usr/bin/env bash
# Imports the HuBMAP Visible Human Male organ meshes (../shared beside the
# checkout, or MIRSPLAN_SHARED_DIR) with clients/examples/hubmap-vh-male.manifest.json,
# then plans the cholecystectomy request on the imported scene and, for
# comparison, on the data set's hand-made scene.json.
#
# The HuBMAP body frame is +x left, +y superior, +z anterior ("LSA" in the
# manifest); the import writes LPS, so the request (given in the body frame)
# is turned into LPS too: (x, y, z) -> (x, -z, y).
#
# Output in OUT (default build/import-hubmap): scene.json, report.json,
# cholecystectomy.lps.json, plan-imported.json, plan-shipped.json.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
shared="${MIRSPLAN_SHARED_DIR:-$root/../shared}"
data="$shared/anatomy/hubmap-vh-male"
mirsplan="${MIRSPLAN_CLI:-$root/build/clients/cli/mirsplan}"
out="${OUT:-$root/build/import-hubmap}"
[ -x "$mirsplan" ] || bash "$root/docker/build.sh"
mkdir -p "$out"

# The manifest names meshes/<organ>.stl relative to its folder: lay it
# beside the data set's meshes without copying them.
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$here/hubmap-vh-male.manifest.json" "$work/manifest.json"
ln -s "$data/meshes" "$work/meshes"
"$mirsplan" scene-import --manifest "$work/manifest.json" \
  --scene-out "$out/scene.json" --report "$out/report.json"

python3 - "$data/requests/cholecystectomy.json" "$out/cholecystectomy.lps.json" <<'PY'
import json, sys
request = json.load(open(sys.argv[1]))
lps = lambda p: [p[0], -p[2], p[1]]
for key in ("entry_point", "start", "goal"):
    request[key] = lps(request[key])
box = request["bounding_box"]
corners = [lps(box["min"]), lps(box["max"])]
request["bounding_box"] = {"min": [min(c[k] for c in corners) for k in range(3)],
                           "max": [max(c[k] for c in corners) for k in range(3)]}
json.dump(request, open(sys.argv[2], "w"), indent=1)
PY

echo "== imported scene ==" >&2
"$mirsplan" plan --scene "$out/scene.json" --request "$out/cholecystectomy.lps.json" \
  --out "$out/plan-imported.json" --quiet
echo "== shipped scene.json ==" >&2
"$mirsplan" plan --scene "$data/scene.json" --request "$data/requests/cholecystectomy.json" \
  --out "$out/plan-shipped.json" --quiet
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
report = json.load(open(out + "/report.json"))
print("%-18s %6s %8s %9s %7s %6s" % ("organ", "parts", "excess", "coverage", "points", "s"))
for o in report["objects"]:
    print("%-18s %6d %7.1f%% %9.4f %7d %6.2f" % (o["name"], o["parts"], 100 * o["excess"],
                                               o["coverage"], o["points"], o["seconds"]))
print("import: %d parts, %d points, %.1f s" % (report["parts"], report["points"], report["seconds"]))
for name in ("imported", "shipped"):
    plan = json.load(open("%s/plan-%s.json" % (out, name)))
    print("cholecystectomy on the %s scene: cost %.4f (initial %.4f), feasible %s"
          % (name, plan["cost"], plan["initial_cost"], plan["feasible"]))
PY
