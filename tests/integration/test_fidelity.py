"""POST /v1/scenes/{id}/fidelity and GET /v1/scenes/{id}/sources end to end:
a box and an octahedron imported over HTTP (convex solids, so the model is
their own hull and agrees with the truth), measured along straight paths
through and beside them and along a finished plan; the surfaces read back as
uploaded; and the errors (404, 409 for a scene uploaded as hulls or a plan
that has not succeeded, 422 at /plan_id or at the point outside the box).
Every answer is checked against api/openapi.yaml. Under CTest's
http_integration_postgres the same runs on PostgreSQL, so the scene's
sources column is stored and read back there too.
"""

import os
import sqlite3
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from anatomy_fixtures import binary_stl, box_triangles, multipart, octahedron_obj  # noqa: E402
from test_scene_import import strict_json_bytes  # noqa: E402
from mirsplan_http import Http  # noqa: E402
from test_server import CONTRACT, TEST_DATABASE, ServerTestCase, long_request  # noqa: E402

ROUTE = "/v1/scenes/{id}/fidelity"
SOURCES = "/v1/scenes/{id}/sources"
BOX_LO, BOX_HI = (0.0, 0.0, 0.0), (40.0, 30.0, 20.0)
OCTAHEDRON = ((100.0, 15.0, 10.0), 15.0)
UNKNOWN_PLAN = "pl_" + "0" * 32


def manifest(coordinate_system="LPS"):
    return {
        "name": "fidelity-solids",
        "coordinate_system": coordinate_system,
        "units": "mm",
        "objects": [
            {"name": "box", "mesh": "box.stl", "stiffness": 2.0},
            {"name": "octahedron", "mesh": "octahedron.obj", "stiffness": 0.5},
        ],
        "decomposition": {"max_parts": 8, "max_excess": 0.05, "surface_points": 500},
    }


def files():
    return {"box.stl": binary_stl(box_triangles(BOX_LO, BOX_HI)), "octahedron.obj": octahedron_obj(*OCTAHEDRON)}


def vertical_path(x, y, z_from, z_to, steps):
    """A straight line down from (x, y, z_from) to (x, y, z_to), the trocar above it."""
    return {"entry_point": [x, y, 60.0], "control_points": [[x, y, z_from], [x, y, z_to]], "steps": steps}


def import_scene(http, doc):
    parts = [("manifest", "manifest.json", strict_json_bytes(doc))]
    parts += [("file", path, data) for path, data in files().items()]
    body, content_type = multipart(parts)
    resp = http.request("POST", "/v1/scenes:import", body=body, content_type=content_type)
    if resp.status != 201:
        raise AssertionError("import: %r" % resp)
    return resp.json()["id"]


def box_scene_document():
    corners = [[a, b, c] for a in (0.0, 40.0) for b in (0.0, 30.0) for c in (0.0, 20.0)]
    return {"name": "hulls-only", "objects": [{"name": "box", "stiffness": 2.0, "points": corners}]}


class FidelityTest(ServerTestCase):
    """One imported scene for the class; runs against MIRSPLAN_BASE_URL too."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.scene_id = import_scene(cls.http, manifest())

    def fidelity(self, body, expect=200, scene_id=None):
        if expect == 200:
            self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("FidelityRequest"), body), [])
        resp, doc = self.call("POST", ROUTE, id=scene_id or self.scene_id, body=body, expect=expect)
        return resp, doc

    def test_a_straight_path_through_the_box_agrees_pose_by_pose(self):
        # Tips at z = 30.5, 29.5, ..., 5.5: 15 of 26 inside the box (z < 20),
        # every one of them contact by both, the model being the box itself.
        _, report = self.fidelity(vertical_path(20.0, 15.0, 30.5, 5.5, 26))
        self.assertEqual(report["scene_id"], self.scene_id)
        self.assertNotIn("plan_id", report)
        self.assertEqual(report["poses"], 26)
        self.assertEqual(len(report["trace"]), 26)
        self.assertEqual(report["without_source"], [])
        box, octahedron = report["by_object"]
        self.assertEqual((box["name"], box["source"], octahedron["name"], octahedron["source"]),
                         ("box", True, "octahedron", True))
        self.assertEqual((box["pairs"], box["phantom"], box["missed"], box["rate"]), (15, 0, 0, 0.0))
        self.assertEqual(octahedron["pairs"], 0)
        self.assertEqual(report["totals"]["pairs"], 15)
        # The model depth is how far the probe must back out (20 - z); the true
        # depth that of the body's deepest point, at most 10 mm in a box 20 mm high.
        self.assertAlmostEqual(box["max_true_depth"], 10.0, delta=report["tolerance_mm"])
        self.assertAlmostEqual(box["max_model_depth"], 14.5, delta=1e-6)
        for k, sample in enumerate(report["trace"]):
            z = 30.5 - k
            self.assertAlmostEqual(sample["u"], k / 25.0, delta=1e-12)
            self.assertAlmostEqual(sample["tip"][2], z, delta=1e-9)
            organs = {o["name"]: o for o in sample["organs"]}
            self.assertNotIn("octahedron", organs)
            if z < 20:
                self.assertEqual(organs["box"]["agreement"], "contact", sample)
                self.assertAlmostEqual(organs["box"]["true_distance"], -min(20.0 - z, 10.0),
                                       delta=report["tolerance_mm"])
                self.assertAlmostEqual(organs["box"]["model_depth"], 20.0 - z, delta=1e-6)
            elif z - 20 < report["cutoff_mm"]:
                self.assertEqual(organs["box"]["agreement"], "clear", sample)
            else:
                self.assertEqual(organs, {}, sample)

    def test_a_path_beside_the_organs_has_no_pairs(self):
        # x = 62: 22 mm from the box and 23 mm from the octahedron's nearest vertex.
        _, report = self.fidelity(dict(vertical_path(62.0, 15.0, 30.0, 2.0, 15),
                                       bounding_box={"min": [-10, -10, -10], "max": [130, 40, 40]}))
        self.assertEqual(report["poses"], 15)
        self.assertEqual(report["totals"]["pairs"], 0)
        self.assertEqual(report["totals"]["rate"], 0.0)
        self.assertEqual([o["pairs"] for o in report["by_object"]], [0, 0])
        self.assertEqual([s["organs"] for s in report["trace"]], [[]] * 15)

    def test_explicit_tips_through_the_octahedron(self):
        tips = [[100.0, 15.0, z] for z in (32.0, 20.0, 10.0)]  # the top vertex is at z = 25
        _, report = self.fidelity({"entry_point": [100.0, 15.0, 60.0], "tips": tips})
        self.assertEqual(report["poses"], 3)
        self.assertNotIn("u", report["trace"][0])
        self.assertEqual(report["by_object"][1]["pairs"], 2)
        self.assertEqual([[o["agreement"] for o in s["organs"]] for s in report["trace"]],
                         [[], ["contact"], ["contact"]])

    def test_a_finished_plan_by_its_id(self):
        request = {"entry_point": [20.0, 15.0, 60.0], "start": [20.0, 15.0, 30.5], "goal": [20.0, 15.0, 10.5],
                   "degree": 1, "steps": 21}
        _, plan = self.submit(self.scene_id, request, wait=30, expect=200)
        self.assertEqual(plan["status"], "succeeded", plan.get("error"))
        _, report = self.fidelity({"plan_id": plan["id"]})
        self.assertEqual((report["scene_id"], report["plan_id"]), (self.scene_id, plan["id"]))
        trace = plan["result"]["trace"]
        self.assertEqual(report["poses"], len(trace))
        for sample, pose in zip(report["trace"], trace):
            self.assertEqual(sample["tip"], pose["tip"])
            self.assertEqual(sample["u"], pose["u"])
        # Tips z = 30.5, 29.5, ..., 10.5: the 10 below the top face (z < 20) are contacts.
        self.assertEqual(report["by_object"][0]["pairs"], 10)
        self.assertEqual(report["totals"]["phantom"] + report["totals"]["missed"], 0)
        # The same path as a path document gives the same verdicts.
        _, again = self.fidelity(dict(vertical_path(20.0, 15.0, 30.5, 10.5, 21), probe=plan["request"]["probe"],
                                      engine=plan["request"]["engine"]))
        for mine, theirs in zip(again["by_object"], report["by_object"]):
            for count in ("pairs", "phantom", "missed"):
                self.assertEqual(mine[count], theirs[count])
            self.assertAlmostEqual(mine["max_true_depth"], theirs["max_true_depth"], delta=1e-9)
        self.assertEqual([[o["agreement"] for o in s["organs"]] for s in again["trace"]],
                         [[o["agreement"] for o in s["organs"]] for s in report["trace"]])

    def test_sources_are_the_uploaded_surfaces(self):
        resp, doc = self.call("GET", SOURCES, id=self.scene_id, expect=200)
        self.assertEqual(resp.media_type, "application/json")
        box, octahedron = doc["objects"]
        self.assertEqual((box["name"], octahedron["name"]), ("box", "octahedron"))
        # The OBJ as written: 6 vertices, 8 faces, the first vertex (cx + r, cy, cz).
        self.assertEqual(len(octahedron["vertices"]), 18)
        self.assertEqual(len(octahedron["triangles"]), 24)
        self.assertEqual(octahedron["vertices"][0:3], [115.0, 15.0, 10.0])
        self.assertEqual(len(box["triangles"]), 36)
        corners = {tuple(box["vertices"][i:i + 3]) for i in range(0, len(box["vertices"]), 3)}
        self.assertEqual(corners, {(x, y, z) for x in (0.0, 40.0) for y in (0.0, 30.0) for z in (0.0, 20.0)})
        self.assertTrue(all(0 <= i < len(box["vertices"]) // 3 for i in box["triangles"]))

    def test_sources_of_a_ras_import_are_in_lps(self):
        scene_id = import_scene(self.http, manifest("RAS"))
        self.addCleanup(self.http.request, "DELETE", "/v1/scenes/" + scene_id)
        _, doc = self.call("GET", SOURCES, id=scene_id, expect=200)
        self.assertEqual(doc["objects"][1]["vertices"][0:3], [-115.0, -15.0, 10.0])

    def test_a_scene_uploaded_as_hulls_has_no_sources(self):
        summary = self.upload(box_scene_document())
        for method, route, body in (("POST", ROUTE, vertical_path(20.0, 15.0, 30.0, 5.0, 5)),
                                    ("GET", SOURCES, None)):
            resp, doc = self.call(method, route, id=summary["id"], body=body, expect=409)
            self.assert_problem(resp, doc, 409, "conflict")
            self.assertIn("hulls", doc["detail"])
            self.assertIn("imported", doc["detail"])

    def test_unknown_scene(self):
        for method, route, body in (("POST", ROUTE, {"plan_id": UNKNOWN_PLAN}), ("GET", SOURCES, None)):
            resp, doc = self.call(method, route, id="sc_" + "0" * 32, body=body, expect=404)
            self.assert_problem(resp, doc, 404, "not-found")

    def test_unknown_plan(self):
        resp, doc = self.fidelity({"plan_id": UNKNOWN_PLAN}, expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/plan_id")
        resp, doc = self.fidelity({"plan_id": "ps_" + "0" * 32}, expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/plan_id")

    def test_a_plan_of_another_scene(self):
        other = self.upload(box_scene_document())
        request = {"entry_point": [20.0, 15.0, 60.0], "start": [20.0, 15.0, 30.0], "goal": [20.0, 15.0, 10.0],
                   "degree": 1, "steps": 5}
        _, plan = self.submit(other["id"], request, wait=30, expect=200)
        resp, doc = self.fidelity({"plan_id": plan["id"]}, expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/plan_id")
        self.assertIn(other["id"], doc["errors"][0]["message"])

    def test_a_plan_id_beside_path_fields(self):
        body = dict(vertical_path(20.0, 15.0, 30.0, 5.0, 5), plan_id=UNKNOWN_PLAN)
        resp, doc = self.fidelity(body, expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/plan_id")
        self.assertIn("entry_point", doc["errors"][0]["message"])

    def test_a_plan_that_has_not_succeeded(self):
        request = {"entry_point": [20.0, 15.0, 60.0], "start": [20.0, 15.0, 30.0], "goal": [20.0, 15.0, 10.0],
                   "degree": 15, "steps": 1000, "optimizer": long_request()["optimizer"]}
        _, plan = self.submit(self.scene_id, request, expect=(200, 202))
        self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=(202, 204))
        resp, doc = self.fidelity({"plan_id": plan["id"]}, expect=409)
        self.assert_problem(resp, doc, 409, "conflict")
        self.assertRegex(doc["detail"], "is (queued|running|cancelled)")

    def test_a_control_point_outside_the_box(self):
        body = {"entry_point": [20.0, 15.0, 60.0], "control_points": [[20, 15, 30], [50, 15, 15], [20, 15, 5]],
                "bounding_box": {"min": [-5, -5, -5], "max": [45, 35, 35]}}
        resp, doc = self.fidelity(body, expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/control_points/1")

    def test_a_malformed_path(self):
        resp, doc = self.fidelity({"control_points": [[0, 0, 0], [1, 1, 1]]}, expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/entry_point")


class StoredSourcesTest(ServerTestCase):
    """The sources as the store keeps them: across a restart (on SQLite, and
    on PostgreSQL under http_integration_postgres), and a stored text that
    does not decode is the server's 500, not the client's error."""

    OWN_SERVER = True
    START = False

    def test_sources_outlive_a_restart_and_a_corrupt_text_is_a_500(self):
        data_dir = tempfile.mkdtemp(prefix="data-", dir=self.tmp)
        server = self.start_server(data_dir=data_dir)
        self.http = Http(server.base_url)
        kept, broken = import_scene(self.http, manifest()), import_scene(self.http, manifest())
        _, before = self.call("GET", SOURCES, id=kept, expect=200)
        self.assertEqual(server.stop(), 0)
        if not TEST_DATABASE:
            with sqlite3.connect(os.path.join(data_dir, "mirsplan.db")) as db:
                db.execute("UPDATE scenes SET sources = 'mirsplan-source-surfaces 1\n!!' WHERE id = ?", (broken,))
        server = self.start_server(data_dir=data_dir)
        self.http = Http(server.base_url)
        _, after = self.call("GET", SOURCES, id=kept, expect=200)
        self.assertEqual(after, before)
        _, report = self.call("POST", ROUTE, id=kept, body=vertical_path(20.0, 15.0, 30.5, 5.5, 26), expect=200)
        self.assertEqual(report["by_object"][0]["pairs"], 15)
        if not TEST_DATABASE:
            # The contract's `default` answer, which Contract.check does not take.
            for method, route, body in (("GET", SOURCES, None), ("POST", ROUTE, vertical_path(20, 15, 30, 5, 5))):
                resp = self.http.request(method, route.replace("{id}", broken), body=body)
                self.assert_problem(resp, resp.json(), 500, "internal")
        self.assertEqual(server.stop(), 0)


if __name__ == "__main__":
    unittest.main()
