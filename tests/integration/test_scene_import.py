"""POST /v1/scenes:import end to end: multipart uploads of meshes and a NIfTI
labelmap made here with known geometry, the errors (each a 422 at the
manifest's pointer, or 413/415/400), and that a failed import stores nothing.
Every answer is checked against api/openapi.yaml.
"""

import json
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from anatomy_fixtures import (  # noqa: E402
    binary_stl,
    box_triangles,
    labelmap_lps_bounds,
    multipart,
    nifti1,
    octahedron_bounds,
    octahedron_obj,
    voxel_count,
)
from test_server import CONTRACT, PROBLEM, ServerTestCase, bounds_of  # noqa: E402

ROUTE = "/v1/scenes:import"
BOX_LO, BOX_HI = (0.0, 0.0, 0.0), (40.0, 30.0, 20.0)
OCTAHEDRON = ((100.0, 15.0, 10.0), 15.0)

# The labelmap: 32 x 24 x 20 voxels of 2 mm, x flipped by the sform (RAS x =
# 100 - 2i), a ball of label 5 (TotalSegmentator's liver) and a block of
# label 7 (pancreas).
DIMS = (32, 24, 20)
SROW = [[-2.0, 0.0, 0.0, 100.0], [0.0, 2.0, 0.0, -30.0], [0.0, 0.0, 2.0, 5.0]]


def seg_label(i, j, k):
    if (i - 10) ** 2 + (j - 12) ** 2 + (k - 10) ** 2 <= 36:
        return 5
    if 20 <= i < 28 and 4 <= j < 20 and 6 <= k < 14:
        return 7
    return 0


def mesh_files():
    return {
        "meshes/box.stl": binary_stl(box_triangles(BOX_LO, BOX_HI)),
        "meshes/octahedron.obj": octahedron_obj(*OCTAHEDRON),
    }


def mesh_manifest():
    return {
        "name": "two-solids",
        "coordinate_system": "LPS",
        "units": "mm",
        "objects": [
            {"name": "box", "mesh": "meshes/box.stl", "stiffness": 2.0, "max_penetration": 4.0},
            {"name": "octahedron", "mesh": "meshes/octahedron.obj", "stiffness": 0.5},
        ],
        "decomposition": {"max_parts": 8, "max_excess": 0.05, "surface_points": 500},
    }


def labelmap_manifest(liver_label="liver", pancreas_label=7):
    return {
        "name": "ct-labels",
        "objects": [
            {"name": "liver", "labelmap": "seg.nii", "label": liver_label},
            {"name": "pancreas", "labelmap": "seg.nii", "label": pancreas_label},
        ],
        "decomposition": {"max_parts": 16, "surface_points": 500},
    }


def labelmap_files():
    return {"seg.nii": nifti1(DIMS, seg_label, SROW)}


def upload_parts(manifest, files):
    parts = [("manifest", "manifest.json", strict_json_bytes(manifest))]
    parts += [("file", path, data) for path, data in files.items()]
    return parts


def strict_json_bytes(doc):
    return json.dumps(doc, allow_nan=False).encode("utf-8")


class SceneImportTest(ServerTestCase):
    """Imports on one server; runs against MIRSPLAN_BASE_URL too."""

    def post_import(self, parts, expect, content_type=None):
        body, multipart_type = multipart(parts)
        resp, doc = self.call("POST", ROUTE, body=body, content_type=content_type or multipart_type, expect=expect)
        return resp, doc

    def import_scene(self, manifest, files, expect=201):
        self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("ImportManifest"), manifest), [])
        return self.post_import(upload_parts(manifest, files), expect)

    def scene_ids(self):
        _, page = self.call("GET", "/v1/scenes", query={"limit": 200}, expect=200)
        return [s["id"] for s in page["items"]]

    def assert_refused(self, parts, status, kind, pointer=None, message=None, content_type=None):
        """The upload is refused with this problem and no scene is stored."""
        before = self.scene_ids()
        resp, doc = self.post_import(parts, status, content_type=content_type)
        self.assert_problem(resp, doc, status, kind, pointer)
        if message is not None:
            messages = [e["message"] for e in doc.get("errors", [])]
            self.assertTrue(any(message in m for m in messages), "%r not in %r" % (message, messages))
        self.assertEqual(self.scene_ids(), before, "a refused import stored a scene")
        return doc

    def test_meshes_import_then_plan(self):
        resp, answer = self.import_scene(mesh_manifest(), mesh_files())
        self.assertEqual(resp.header("Location"), "/v1/scenes/" + answer["id"])
        report = answer["import"]
        self.assertEqual([o["name"] for o in report["objects"]], ["box", "octahedron"])
        for o, fmt in zip(report["objects"], ("stl", "obj")):
            self.assertEqual(o["format"], fmt)
            self.assertEqual(o["coordinate_system"], "LPS")
            self.assertEqual(o["coordinate_system_from"], "manifest")
            self.assertEqual(o["stiffness_from"], "manifest")
            self.assertGreaterEqual(o["parts"], 1)
            self.assertGreaterEqual(o["coverage"], 0.999)
            self.assertLessEqual(o["excess"], 0.05, "a convex solid is wrapped by its own hull")
            self.assertTrue(o["excess_goal_met"])
            self.assertEqual(o["max_parts"], 8)
        self.assertAlmostEqual(report["objects"][0]["volume_mm3"], 40 * 30 * 20, delta=1e-6 * 24000)
        self.assertAlmostEqual(report["objects"][1]["volume_mm3"], 4 / 3 * 15 ** 3, delta=1e-4 * 4500)
        self.assertEqual(report["objects"][0]["max_penetration"], 4.0)
        self.assertEqual(report["objects"][0]["max_penetration_from"], "manifest")
        self.assertNotIn("max_penetration", report["objects"][1])
        self.assertEqual(report["parts"], sum(o["parts"] for o in report["objects"]))
        self.assertEqual(report["points"], answer["points"])
        # The answer is POST /v1/scenes's; GET has the same summary without the report.
        _, summary = self.call("GET", "/v1/scenes/{id}", id=answer["id"], expect=200)
        self.assertEqual(summary, {k: v for k, v in answer.items() if k != "import"})
        self.assertEqual(summary["name"], "two-solids")
        self.assertEqual([(o["name"], o["stiffness"], o["max_penetration"]) for o in summary["objects"]],
                         [("box", 2.0, 4.0), ("octahedron", 0.5, None)])
        _, full = self.call("GET", "/v1/scenes/{id}", id=answer["id"], query={"include": "points"}, expect=200)
        box_points = [p for part in full["document"]["objects"][0]["parts"] for p in part["points"]]
        self.assertEqual(bounds_of(box_points), {"min": list(BOX_LO), "max": list(BOX_HI)})
        octahedron_points = [p for part in full["document"]["objects"][1]["parts"] for p in part["points"]]
        expected = octahedron_bounds(*OCTAHEDRON)
        got = bounds_of(octahedron_points)
        for side in ("min", "max"):
            for a in range(3):
                self.assertAlmostEqual(got[side][a], expected[side][a], delta=1e-4)
        # A plan runs on it.
        request = {"entry_point": [70.0, 15.0, 60.0], "start": [70.0, 15.0, 30.0], "goal": [70.0, 15.0, 10.0],
                   "degree": 3, "steps": 20, "optimizer": {"max_evaluations": 100}}
        _, plan = self.submit(answer["id"], request, wait=30, expect=200)
        self.assertEqual(plan["status"], "succeeded", plan.get("error"))
        self.assertEqual(plan["result"]["control_points"][-1], request["goal"])

    def test_labelmap_import_lands_where_the_sform_says(self):
        resp, answer = self.import_scene(labelmap_manifest(), labelmap_files())
        report = answer["import"]
        liver, pancreas = report["objects"]
        for o, label in ((liver, 5), (pancreas, 7)):
            self.assertEqual(o["format"], "nifti1")
            self.assertEqual(o["transform"], "sform")
            self.assertEqual(o["coordinate_system"], "RAS")
            self.assertEqual(o["label"], label)
            self.assertEqual(o["voxels"], voxel_count(DIMS, seg_label, label))
            self.assertEqual(o["stiffness_from"], "preset")
            self.assertGreaterEqual(o["coverage"], 0.999)
            self.assertAlmostEqual(o["volume_mm3"], o["voxels"] * 8.0, delta=1e-6 * o["voxels"] * 8)
        self.assertEqual(liver["label_name"], "liver")
        self.assertNotIn("label_name", pancreas)
        self.assertEqual((liver["stiffness"], pancreas["stiffness"]), (2.0, 4.0))
        self.assertAlmostEqual(pancreas["excess"], 0.0, delta=1e-9, msg="a block of voxels is convex")
        _, full = self.call("GET", "/v1/scenes/{id}", id=answer["id"], query={"include": "points"}, expect=200)
        for index, label in ((0, 5), (1, 7)):
            points = [p for part in full["document"]["objects"][index]["parts"] for p in part["points"]]
            expected = labelmap_lps_bounds(DIMS, seg_label, SROW, label)
            got = bounds_of(points)
            for side in ("min", "max"):
                for a in range(3):
                    self.assertAlmostEqual(got[side][a], expected[side][a], delta=1e-6,
                                           msg="label %d %s[%d]" % (label, side, a))
        # The block, by hand: voxels i 20..27 -> RAS x 100 - 2i in [45, 61] -> LPS x in [-61, -45].
        self.assertEqual(labelmap_lps_bounds(DIMS, seg_label, SROW, 7)["min"][0], -61.0)

    def test_a_file_the_manifest_names_but_the_upload_lacks(self):
        files = mesh_files()
        del files["meshes/octahedron.obj"]
        self.assert_refused(upload_parts(mesh_manifest(), files), 422, "validation", "/objects/1/mesh",
                            "meshes/octahedron.obj: ")

    def test_a_file_the_manifest_does_not_name(self):
        files = dict(mesh_files(), **{"meshes/extra.stl": binary_stl(box_triangles((0, 0, 0), (1, 1, 1)))})
        self.assert_refused(upload_parts(mesh_manifest(), files), 422, "validation", "", "meshes/extra.stl: ")

    def test_two_parts_with_one_filename(self):
        parts = upload_parts(mesh_manifest(), mesh_files()) + [("file", "meshes/box.stl", b"solid x\nendsolid x\n")]
        self.assert_refused(parts, 422, "validation", "/objects/0/mesh", "meshes/box.stl: ")

    def test_a_label_not_in_the_labelmap(self):
        doc = self.assert_refused(upload_parts(labelmap_manifest(pancreas_label=9), labelmap_files()), 422,
                                  "validation", "/objects/1/label", "seg.nii: ")
        self.assertIn("5, 7", " ".join(e["message"] for e in doc["errors"]), "the message lists the labels present")

    def test_an_unknown_label_name(self):
        self.assert_refused(upload_parts(labelmap_manifest(liver_label="liverish"), labelmap_files()), 422,
                            "validation", "/objects/0/label", "liverish")

    def test_a_truncated_stl(self):
        files = mesh_files()
        files["meshes/box.stl"] = files["meshes/box.stl"][:300]
        self.assert_refused(upload_parts(mesh_manifest(), files), 422, "validation", "/objects/0/mesh",
                            "meshes/box.stl: ")

    def test_an_empty_file(self):
        files = dict(mesh_files(), **{"meshes/octahedron.obj": b""})
        self.assert_refused(upload_parts(mesh_manifest(), files), 422, "validation", "/objects/1/mesh",
                            "meshes/octahedron.obj: ")

    def test_an_unknown_format(self):
        manifest = mesh_manifest()
        manifest["objects"][1]["mesh"] = "meshes/octahedron.xyz"
        files = mesh_files()
        files["meshes/octahedron.xyz"] = files.pop("meshes/octahedron.obj")
        self.assert_refused(upload_parts(manifest, files), 422, "validation", "/objects/1/mesh",
                            "meshes/octahedron.xyz: ")

    def test_manifest_errors_point_into_the_manifest(self):
        manifest = mesh_manifest()
        manifest["units"] = "inch"
        manifest["objects"][0]["decomposition"] = {"max_parts": 0}
        self.assertNotEqual(CONTRACT.schema_errors(CONTRACT.component_schema("ImportManifest"), manifest), [])
        doc = self.assert_refused(upload_parts(manifest, mesh_files()), 422, "validation", "/units")
        self.assertIn("/objects/0/decomposition/max_parts", [e["pointer"] for e in doc["errors"]])
        self.assert_refused([("manifest", None, b'{"objects": [')] + upload_parts(mesh_manifest(), mesh_files())[1:],
                            422, "validation", "", "the manifest part is not JSON")

    def test_no_manifest_part(self):
        parts = upload_parts(mesh_manifest(), mesh_files())[1:]
        self.assert_refused(parts, 422, "validation", "", '"manifest"')

    def test_a_part_without_a_filename(self):
        parts = upload_parts(mesh_manifest(), mesh_files()) + [("note", None, b"hello")]
        self.assert_refused(parts, 422, "validation", "", '"note"')

    def test_not_multipart_is_415(self):
        before = self.scene_ids()
        for content_type in ("application/json", "text/plain", None):
            with self.subTest(content_type=content_type):
                resp, doc = self.call("POST", ROUTE, body=strict_json_bytes(mesh_manifest()),
                                      content_type=content_type, expect=415)
                self.assert_problem(resp, doc, 415, "unsupported-media-type")
        self.assertEqual(self.scene_ids(), before)

    def test_unreadable_multipart_is_400(self):
        body, content_type = multipart(upload_parts(mesh_manifest(), mesh_files()))
        cut = body[: body.rindex(b"\r\n--")]  # the closing boundary is missing
        before = self.scene_ids()
        for sent, header in ((cut, content_type), (body, "multipart/form-data")):  # no boundary parameter
            with self.subTest(header=header):
                resp, doc = self.call("POST", ROUTE, body=sent, content_type=header, expect=400)
                self.assert_problem(resp, doc, 400, "bad-request")
        self.assertEqual(self.scene_ids(), before)

    def test_the_route_and_its_neighbours(self):
        resp = self.http.request("GET", ROUTE)
        self.assertEqual(resp.status, 405, repr(resp))
        CONTRACT.check_component_response(resp, "MethodNotAllowed", "GET " + ROUTE)
        self.assertEqual(resp.header("Allow"), "POST")
        # /v1/scenes/{id} does not take it, nor it a scene path.
        body, content_type = multipart(upload_parts(mesh_manifest(), mesh_files()))
        for path in ("/v1/scenes/sc_%s:import" % ("0" * 32), "/v1/scenes:importx", "/v1/scenes:"):
            with self.subTest(path=path):
                resp = self.http.request("POST", path, body=body, content_type=content_type)
                self.assertEqual(resp.status, 404, repr(resp))
                doc = CONTRACT.check_component_response(resp, "UnexpectedProblem", "POST " + path)
                self.assertEqual(doc["type"], PROBLEM + "not-found")


class SceneImportLimitsTest(ServerTestCase):
    """--max-body-bytes applies to uploads as to every other body."""

    OWN_SERVER = True
    SERVER_ARGS = ("--max-body-bytes", "200000")

    def test_an_upload_over_max_body_bytes_is_413(self):
        files = mesh_files()
        files["meshes/box.stl"] = binary_stl(box_triangles(BOX_LO, BOX_HI) * 400)  # 240 kB
        body, content_type = multipart(upload_parts(mesh_manifest(), files))
        self.assertGreater(len(body), 200000)
        for chunked in (False, True):
            with self.subTest(chunked=chunked):
                if chunked:
                    resp = self.http.request_chunked("POST", ROUTE, body, content_type=content_type)
                    doc = CONTRACT.check(resp, ROUTE, "POST")
                else:
                    resp, doc = self.call("POST", ROUTE, body=body, content_type=content_type, expect=413)
                self.assertEqual(resp.status, 413, repr(resp))
                self.assertEqual(doc["type"], PROBLEM + "payload-too-large")
                self.assert_healthy()
        _, page = self.call("GET", "/v1/scenes", expect=200)
        self.assertEqual(page["items"], [])
        # Under the limit the same server imports.
        body, content_type = multipart(upload_parts(mesh_manifest(), mesh_files()))
        _, answer = self.call("POST", ROUTE, body=body, content_type=content_type, expect=201)
        self.assertEqual(len(answer["import"]["objects"]), 2)


if __name__ == "__main__":
    unittest.main()
