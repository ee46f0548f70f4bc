#!/usr/bin/env bash
# clients/examples/import-hubmap.sh end to end on the real meshes in ../shared:
# every organ covered, the excess goals met (issue 28's for the tubes), both
# of the data set's requests planned feasibly on the imported scene and
# checked against the true surfaces; and, imported again with the default
# options (the example cuts them finer), the solid organs' parts byte for
# byte those of the cell decomposition before tubes were decomposed along
# their centrelines.
# Usage: tests/import_hubmap.sh MIRSPLAN_CLI
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
MIRSPLAN_CLI="$1" OUT="$out" bash "$here/../clients/examples/import-hubmap.sh" > "$out/table.txt"
cat "$out/table.txt"
# The solid organs alone, with the import's default options.
mkdir "$out/defaults"
ln -s "$out/meshes" "$out/defaults/meshes"
python3 - "$out" <<'PY'
import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
m["objects"] = [{"name": o["name"], "mesh": o["mesh"]} for o in m["objects"]
                if not (o["name"].endswith("intestine") or o["name"].startswith("ureter"))]
json.dump(m, open(sys.argv[1] + "/defaults/manifest.json", "w"))
PY
"$1" scene-import --manifest "$out/defaults/manifest.json" --scene-out "$out/defaults/scene.json" --quiet
python3 - "$out" <<'PY'
import hashlib, json, sys
out = sys.argv[1]
report = json.load(open(out + "/report.json"))
scene = json.load(open(out + "/scene.json"))
defaults = {o["name"]: o["parts"] for o in json.load(open(out + "/defaults/scene.json"))["objects"]}
# SHA-256 of each solid organ's parts (json.dumps, sorted keys) as the cell
# decomposition gave them at commit bf60a3c, before tubes had a method of
# their own: a solid organ must be decomposed as before.
solid = {
    "liver": "55f142bc4fbdbf9759b80f5630c9a2cc4852611015c383fe1588b2088f0d6971",
    "gallbladder": "fd70e7261b688687a8d7a90a32b3fbbae3a897ad3454636c81c7140ed5158ebc",
    "spleen": "0315d32cd23c71a4519d0fea54eece0dd077665b2a93bc6dc3c232e03c3ad126",
    "pancreas": "364bf80b9744eaa89a667025a180b5732cfd6a1536edf4533eeb43619298ba34",
    "kidney_left": "f17152ecb99f0451f4fd964c2998f0c3c3b0071553cc75951aaee9be38fd5628",
    "kidney_right": "ca78a82b05f248d751564415c294af01590e4c19144f034e4d96c5f835044faa",
    "urinary_bladder": "1483b3a3bf8b17f211803ddc6373896492d53b10e048f4eadfb19bb88307942a",
}
# The tubes and their excess goals (issue 28).
tubes = {"small_intestine": 0.20, "large_intestine": 0.15, "ureter_left": 0.15,
         "ureter_right": 0.15}
failures = []
objects = {o["name"]: o for o in report["objects"]}
parts = {o["name"]: o["parts"] for o in scene["objects"]}
if set(objects) != set(solid) | set(tubes):
    failures.append("organs: %s" % sorted(objects))
for name, o in objects.items():
    if o["coverage"] < 0.999:
        failures.append("%s: coverage %.5f" % (name, o["coverage"]))
    if name in solid:
        digest = hashlib.sha256(json.dumps(defaults[name], sort_keys=True).encode()).hexdigest()
        if digest != solid[name]:
            failures.append("%s: its parts changed (sha256 %s)" % (name, digest))
        if o["method"] != "cells" or o["parts"] > 32 or o["excess"] > 0.10:
            failures.append("%s: %s, %d parts, excess %.3f" % (name, o["method"], o["parts"],
                                                              o["excess"]))
    else:
        if o["method"] != "centreline" or o["shape_from"] != "preset":
            failures.append("%s: method %s, shape from %s" % (name, o["method"], o["shape_from"]))
        if o["coverage_between_lines"] < 0.999:
            failures.append("%s: coverage between the lines %.5f" % (name, o["coverage_between_lines"]))
        if o["excess"] > tubes[name]:
            failures.append("%s: excess %.3f > %.2f" % (name, o["excess"], tubes[name]))
        if o["parts"] > 1024:
            failures.append("%s: %d parts" % (name, o["parts"]))
for request in ("cholecystectomy", "kidney-approach"):
    plan = json.load(open("%s/plan-%s-imported.json" % (out, request)))
    if not plan["feasible"]:
        failures.append("the %s plan on the imported scene is not feasible" % request)
    fidelity = json.load(open("%s/fidelity-%s.json" % (out, request)))
    if fidelity["poses"] != len(plan["trace"]) or fidelity["without_source"]:
        failures.append("%s: fidelity over %d poses, without source %s"
                        % (request, fidelity["poses"], fidelity["without_source"]))
    if fidelity["totals"]["phantom"] + fidelity["totals"]["missed"] > 0.01 * fidelity["totals"]["pairs"]:
        failures.append("%s: fidelity %s" % (request, fidelity["totals"]))
if failures:
    sys.exit("\n".join(failures))
PY
