#!/usr/bin/env bash
# Imports the HuBMAP Visible Human Male organ meshes (../shared beside the
# checkout, or MIRSPLAN_SHARED_DIR) with clients/examples/hubmap-vh-male.manifest.json
# (the intestines and ureters decomposed as tubes, along their centrelines;
# the solid organs and the colon cut finer than the defaults, so that the
# model keeps within 1 % of the true surfaces: docs/fidelity.md), then plans
# the data set's two requests on the imported scene and, for comparison, on
# its hand-made scene.json, and checks each imported plan against the true
# organ surfaces (mirsplan fidelity).
#
# The HuBMAP body frame is +x left, +y superior, +z anterior ("LSA" in the
# manifest); the import writes LPS, so the request (given in the body frame)
# is turned into LPS too: (x, y, z) -> (x, -z, y).
#
# Output in OUT (default build/import-hubmap): manifest.json (beside a link
# to the meshes, for mirsplan fidelity and bench fidelity), scene.json,
# report.json, and per request R (cholecystectomy, kidney-approach):
# R.lps.json, plan-R-imported.json, plan-R-shipped.json, fidelity-R.json.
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
cp "$here/hubmap-vh-male.manifest.json" "$out/manifest.json"
ln -sfn "$data/meshes" "$out/meshes"
"$mirsplan" scene-import --manifest "$out/manifest.json" \
  --scene-out "$out/scene.json" --report "$out/report.json"

# The requests are given in the body frame: turn them into LPS too.
for request in cholecystectomy kidney-approach; do
  python3 - "$data/requests/$request.json" "$out/$request.lps.json" <<'PY'
import json, sys
request = json.load(open(sys.argv[1]))
lps = lambda p: [p[0], -p[2], p[1]]
for key in ("entry_point", "start", "goal"):
    if key in request:
        request[key] = lps(request[key])
box = request["bounding_box"]
corners = [lps(box["min"]), lps(box["max"])]
request["bounding_box"] = {"min": [min(c[k] for c in corners) for k in range(3)],
                           "max": [max(c[k] for c in corners) for k in range(3)]}
json.dump(request, open(sys.argv[2], "w"), indent=1)
PY
  echo "== $request on the imported scene ==" >&2
  "$mirsplan" plan --scene "$out/scene.json" --request "$out/$request.lps.json" \
    --out "$out/plan-$request-imported.json" --quiet
  echo "== $request on the shipped scene.json ==" >&2
  "$mirsplan" plan --scene "$data/scene.json" --request "$data/requests/$request.json" \
    --out "$out/plan-$request-shipped.json" --quiet
  echo "== $request on the imported scene against the true surfaces ==" >&2
  "$mirsplan" fidelity --manifest "$out/manifest.json" --scene "$out/scene.json" \
    --result "$out/plan-$request-imported.json" --request "$out/$request.lps.json" \
    --out "$out/fidelity-$request.json"
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
report = json.load(open(out + "/report.json"))
print("%-18s %-10s %6s %8s %9s %7s %9s %6s" % ("organ", "method", "parts", "excess", "coverage",
                                               "points", "line mm", "s"))
for o in report["objects"]:
    line = "%9.0f" % o["centreline_mm"] if "centreline_mm" in o else "%9s" % "-"
    print("%-18s %-10s %6d %7.1f%% %9.4f %7d %s %6.2f" % (o["name"], o["method"], o["parts"],
          100 * o["excess"], o["coverage"], o["points"], line, o["seconds"]))
print("import: %d parts, %d points, %.1f s" % (report["parts"], report["points"], report["seconds"]))
for request in ("cholecystectomy", "kidney-approach"):
    for name in ("imported", "shipped"):
        plan = json.load(open("%s/plan-%s-%s.json" % (out, request, name)))
        print("%s on the %s scene: cost %.4f (initial %.4f), feasible %s"
              % (request, name, plan["cost"], plan["initial_cost"], plan["feasible"]))
    totals = json.load(open("%s/fidelity-%s.json" % (out, request)))["totals"]
    print("%s against the true surfaces: %d contact pairs, %d phantom, %d missed"
          % (request, totals["pairs"], totals["phantom"], totals["missed"]))
PY
