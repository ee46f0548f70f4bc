"""GET /v1/plans/{id}/export (issue 27, item 7) end to end: the 3D Slicer
markups validated against Slicer's published schema by an independent
validator (python3-jsonschema), its points equal to the trace's tips; the STL
closed, with the analytic volume of a straight path; the CSV read back equal
to the trace; and the errors (400 naming `format`, 404, 409 naming the state).
Every answer is checked against api/openapi.yaml.
"""

import csv
import io
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest

from jsonschema import Draft7Validator

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from anatomy_fixtures import binary_stl, box_triangles, multipart  # noqa: E402
from mirsplan_http import server_binary  # noqa: E402
from test_server import PROBLEM, ServerTestCase, abdomen_scene_path, long_request, small_request  # noqa: E402

ROUTE = "/v1/plans/{id}/export"
HERE = os.path.dirname(os.path.abspath(__file__))
SLICER_SCHEMA_PATH = os.path.join(HERE, "..", "support", "slicer", "markups-schema-v1.0.3.json")


def cli_binary():
    """`mirsplan` from $MIRSPLAN_CLI, else beside the server in its build tree (None if absent)."""
    path = os.environ.get("MIRSPLAN_CLI") or os.path.join(
        os.path.dirname(os.path.dirname(server_binary())), "clients", "cli", "mirsplan")
    return path if os.access(path, os.X_OK) else None


def slicer_validator():
    with open(SLICER_SCHEMA_PATH, "rb") as f:
        schema = json.load(f)
    Draft7Validator.check_schema(schema)
    return Draft7Validator(schema)


def prism_area(sides, radius):
    return 0.5 * sides * radius * radius * math.sin(2 * math.pi / sides)


def block_scene(coordinate_system=None):
    """One block beside the path and one across it, so the trace has depths."""
    def box(x0, y0, z0, dx, dy, dz):
        return [[x0 + a * dx, y0 + b * dy, z0 + c * dz] for a in (0, 1) for b in (0, 1) for c in (0, 1)]

    doc = {"name": "blocks", "objects": [
        {"name": "liver", "stiffness": 2.0, "parts": [{"points": box(0, 0, 0, 10, 10, 10)}]},
        {"name": "kidney", "stiffness": 4.0, "max_penetration": 0.0, "points": box(4, 4, 20, 3, 3, 3)},
    ]}
    if coordinate_system is not None:
        doc["coordinate_system"] = coordinate_system
    return doc


def straight_request():
    """Degree 1: the tip runs straight down, away from the entry point on its
    own line, so every pose lies inside the last one."""
    return {"entry_point": [5.3, 5.1, 40.2], "start": [5.3, 5.1, 30.2], "goal": [5.3, 5.1, 2.2],
            "degree": 1, "steps": 15}


def read_stl(data):
    """(triangles as corner triples, normals) of a binary STL."""
    count = struct.unpack_from("<I", data, 80)[0]
    if len(data) != 84 + 50 * count:
        raise AssertionError("STL of %d bytes announces %d triangles" % (len(data), count))
    triangles, normals = [], []
    for t in range(count):
        values = struct.unpack_from("<12f", data, 84 + 50 * t)
        normals.append(values[0:3])
        triangles.append((values[3:6], values[6:9], values[9:12]))
    return triangles, normals


def volume_of(triangles):
    """The divergence theorem, about the first corner."""
    o = triangles[0][0]
    six = 0.0
    for a, b, c in triangles:
        a = [a[k] - o[k] for k in range(3)]
        b = [b[k] - o[k] for k in range(3)]
        c = [c[k] - o[k] for k in range(3)]
        six += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
    return six / 6.0


class ExportTest(ServerTestCase):
    """Exports on one server; runs against MIRSPLAN_BASE_URL too."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.slicer = slicer_validator()
        with open(abdomen_scene_path(), "rb") as f:
            resp = cls.http.request("POST", "/v1/scenes", body=f.read())
        if resp.status != 201:
            raise AssertionError("uploading the real abdomen: %r" % resp)
        cls.abdomen = resp.json()

    def finished_plan(self, scene_doc, request):
        scene = self.upload(scene_doc)
        _, plan = self.submit(scene["id"], request, wait=30, expect=200)
        self.assertEqual(plan["status"], "succeeded", plan.get("error"))
        return scene, plan

    def export(self, plan_id, fmt, expect=200, **kw):
        resp, doc = self.call("GET", ROUTE, id=plan_id, query={"format": fmt}, expect=expect, **kw)
        return resp, doc

    def assert_attachment(self, resp, plan_id, suffix, media):
        self.assertEqual(resp.header("Content-Disposition"), 'attachment; filename="%s%s"' % (plan_id, suffix))
        self.assertEqual(resp.media_type, media)

    def test_slicer_markups_follow_slicers_schema_and_are_the_tips(self):
        for frame in (None, "LPS", "RAS"):
            scene, plan = self.finished_plan(block_scene(frame), small_request(straight_request(), steps=15))
            self.assertEqual(scene.get("coordinate_system"), frame)
            resp, doc = self.export(plan["id"], "slicer")
            self.assert_attachment(resp, plan["id"], ".mrk.json", "application/json")
            errors = [e.message for e in self.slicer.iter_errors(doc)]
            self.assertEqual(errors, [], "not valid against Slicer's markups schema")
            curve, entry = doc["markups"]
            self.assertEqual((curve["type"], entry["type"]), ("Curve", "Fiducial"))
            for markup in (curve, entry):
                self.assertEqual(markup["coordinateSystem"], frame or "LPS")
                self.assertEqual(markup["coordinateUnits"], "mm")
            tips = [s["tip"] for s in plan["result"]["trace"]]
            self.assertEqual([p["position"] for p in curve["controlPoints"]], tips)
            self.assertEqual(entry["controlPoints"][0]["position"], plan["request"]["entry_point"])
            self.assertEqual(doc["mirsplan"]["coordinate_system"], frame or "unknown")
            self.assertEqual("note" in doc["mirsplan"], frame is None)

    def test_slicer_markups_of_a_plan_on_the_real_abdomen(self):
        # The HuBMAP scene records no coordinate_system (its frame is the
        # HRA body frame): exported unchanged, labelled LPS, and said so.
        self.assertNotIn("coordinate_system", self.abdomen)
        _, plan = self.submit(self.abdomen["id"], small_request(), wait=30, expect=200)
        _, doc = self.export(plan["id"], "slicer")
        self.assertEqual([e.message for e in self.slicer.iter_errors(doc)], [])
        self.assertEqual([p["position"] for p in doc["markups"][0]["controlPoints"]],
                         [s["tip"] for s in plan["result"]["trace"]])
        self.assertIn("no coordinate_system", doc["mirsplan"]["note"])
        resp, _ = self.export(plan["id"], "stl")
        triangles, _ = read_stl(resp.body)
        self.assertGreater(volume_of(triangles), 0)

    def test_stl_is_closed_and_has_the_analytic_volume_of_a_straight_path(self):
        request = straight_request()
        _, plan = self.finished_plan(block_scene("RAS"), request)
        resp, _ = self.export(plan["id"], "stl")
        self.assert_attachment(resp, plan["id"], ".stl", "model/stl")
        self.assertTrue(resp.body.startswith(b"SPACE=RAS "), resp.body[:80])
        triangles, normals = read_stl(resp.body)
        # Closed and consistently oriented: every directed edge once, and its reverse once.
        edges = {}
        for a, b, c in triangles:
            for e in ((a, b), (b, c), (c, a)):
                edges[e] = edges.get(e, 0) + 1
        self.assertTrue(all(n == 1 for n in edges.values()))
        self.assertTrue(all((b, a) in edges for a, b in edges))
        # The union of the poses is the last one: a decagonal prism 38 mm long.
        probe = plan["request"]["probe"]
        length = request["entry_point"][2] - request["goal"][2]
        exact = prism_area(probe["sides"], probe["radius"]) * length
        # tests/core/test_swept_volume.cpp's tolerance for a cell of radius/5:
        # each crease (rims and side edges) may lose 1.5 h^2 sin(angle) a mm.
        h = probe["radius"] / 5
        rim = probe["sides"] * 2 * probe["radius"] * math.sin(math.pi / probe["sides"])
        tolerance = 1.5 * h * h * (2 * rim + probe["sides"] * length * math.sin(2 * math.pi / probe["sides"]))
        self.assertAlmostEqual(volume_of(triangles), exact, delta=tolerance)
        # The normals face out: along each triangle's winding.
        (a, b, c), n = triangles[len(triangles) // 2], normals[len(triangles) // 2]
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        winding = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        self.assertGreater(sum(n[k] * winding[k] for k in range(3)), 0)

    def test_csv_reads_back_as_the_trace(self):
        scene, plan = self.finished_plan(block_scene(), small_request(straight_request(), steps=25))
        resp, _ = self.export(plan["id"], "csv")
        self.assert_attachment(resp, plan["id"], ".csv", "text/csv")
        self.assertIn("charset=utf-8", resp.header("Content-Type"))
        text = resp.body.decode("utf-8")
        self.assertTrue(text.endswith("\r\n"))
        rows = list(csv.reader(io.StringIO(text, newline="")))
        names = [o["name"] for o in scene["objects"]]
        self.assertEqual(rows[0], ["u", "tip_x", "tip_y", "tip_z"] + ["pd_" + n for n in names])
        trace = plan["result"]["trace"]
        self.assertEqual(len(rows), 1 + len(trace))
        for row, sample in zip(rows[1:], trace):
            values = [float(x) for x in row]
            self.assertEqual(values[0], sample["u"])
            self.assertEqual(values[1:4], sample["tip"])
            self.assertEqual(values[4:], [sample["pd_by_object"].get(n, 0.0) for n in names])
        self.assertTrue(any(s["pd_by_object"] for s in trace), "the path should cross an organ")

    def test_a_second_fetch_is_304_on_its_etag(self):
        _, plan = self.finished_plan(block_scene(), small_request(straight_request(), steps=10))
        resp, _ = self.export(plan["id"], "csv")
        etag = resp.header("ETag")
        self.assertEqual(etag, '"%s-csv-v1"' % plan["id"])
        again, _ = self.export(plan["id"], "csv", expect=304, headers={"If-None-Match": etag})
        self.assertEqual(again.body, b"")

    def test_an_unknown_or_missing_format_is_400_naming_format(self):
        _, plan = self.finished_plan(block_scene(), small_request(straight_request(), steps=10))
        for query in ({"format": "obj"}, {"format": ""}, {}):
            resp, doc = self.call("GET", ROUTE, id=plan["id"], query=query, expect=400)
            self.assert_problem(resp, doc, 400, "bad-request")
            self.assertIn("format", doc["detail"])
            self.assertIn("slicer, stl, csv", doc["detail"])

    def test_an_unknown_plan_is_404(self):
        resp, doc = self.export("pl_" + "0" * 32, "slicer", expect=404)
        self.assert_problem(resp, doc, 404, "not-found")
        # Port searches are not plans: neither path is a route.
        for path in ("/v1/plans/ps_%s/export?format=csv" % ("0" * 32),
                     "/v1/port-searches/ps_%s/export?format=csv" % ("0" * 32)):
            resp = self.http.request("GET", path)
            self.assertEqual(resp.status, 404, resp)
            self.assertEqual(resp.json()["type"], PROBLEM + "not-found")

    def test_a_plan_without_a_result_is_409_naming_its_state(self):
        _, plan = self.submit(self.abdomen["id"], long_request(time_limit_ms=20000))
        self.wait_running(plan["id"])
        resp, doc = self.export(plan["id"], "stl", expect=409)
        self.assert_problem(resp, doc, 409, "conflict")
        self.assertIn("is running", doc["detail"])
        self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=202)
        ended = self.wait_plan(plan["id"], ("cancelled",), timeout=15)
        # Cancelled while running, it keeps its best-so-far result: that exports.
        self.assertIsNotNone(ended["result"])
        self.export(plan["id"], "csv")

    def test_a_plan_whose_scene_was_deleted_is_409(self):
        scene, plan = self.finished_plan(block_scene(), small_request(straight_request(), steps=10))
        self.call("DELETE", "/v1/scenes/{id}", id=scene["id"], expect=204)
        resp, doc = self.export(plan["id"], "slicer", expect=409)
        self.assert_problem(resp, doc, 409, "conflict")
        self.assertIn("was deleted", doc["detail"])

    def test_the_cli_writes_the_same_bytes_from_the_plan_the_server_gives(self):
        cli = cli_binary()
        if cli is None:
            self.skipTest("no mirsplan CLI built beside the server (set MIRSPLAN_CLI)")
        scene, plan = self.finished_plan(block_scene("RAS"), small_request(straight_request(), steps=12))
        _, full = self.call("GET", "/v1/scenes/{id}", id=scene["id"], query={"include": "points"}, expect=200)
        self.assertEqual(full["document"]["coordinate_system"], "RAS")
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "plan.json"), "w") as f:
                json.dump(plan, f)
            with open(os.path.join(tmp, "scene.json"), "w") as f:
                json.dump(full["document"], f)
            for fmt in ("slicer", "stl", "csv"):
                out = os.path.join(tmp, "out." + fmt)
                run = subprocess.run([cli, "export", "--result", "plan.json", "--scene", "scene.json",
                                      "--format", fmt, "--out", out], cwd=tmp, capture_output=True, text=True)
                self.assertEqual(run.returncode, 0, run.stderr)
                resp, _ = self.export(plan["id"], fmt)
                with open(out, "rb") as f:
                    self.assertEqual(f.read(), resp.body, fmt)

    def test_an_imported_scene_records_lps_and_an_upload_what_it_says(self):
        manifest = {"name": "box", "coordinate_system": "RAS", "objects": [
            {"name": "liver", "mesh": "box.stl", "stiffness": 2.0}]}
        body, content_type = multipart([
            ("manifest", "manifest.json", json.dumps(manifest).encode()),
            ("file", "box.stl", binary_stl(box_triangles((0, 0, 0), (20, 20, 20))))])
        _, answer = self.call("POST", "/v1/scenes:import", body=body, content_type=content_type, expect=201)
        self.assertEqual(answer["coordinate_system"], "LPS", "an import converts every file to LPS")
        _, full = self.call("GET", "/v1/scenes/{id}", id=answer["id"], query={"include": "points"}, expect=200)
        self.assertEqual(full["coordinate_system"], "LPS")
        self.assertEqual(full["document"]["coordinate_system"], "LPS")
        self.assertEqual(self.upload(block_scene("RAS"))["coordinate_system"], "RAS")
        bad = block_scene()
        bad["coordinate_system"] = "LSA"
        resp, doc = self.call("POST", "/v1/scenes", body=bad, expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/coordinate_system")


if __name__ == "__main__":
    unittest.main()
