"""The routes the web UI needs, end to end against the real server:
GET /v1/scenes/{id}/geometry (the planner's hulls as meshes, checked against
exact known hulls and the uploaded points), the UI's files at / (content types,
cache policy, ETags, --web-root, --no-web) and CORS with OPTIONS.
"""

import gzip
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from mirsplan_http import Http, server_binary  # noqa: E402
from test_server import CONTRACT, PROBLEM, ServerTestCase, cube, load_json, abdomen_scene_path  # noqa: E402

GEOMETRY = "/v1/scenes/{id}/geometry"


def octahedron(c, r):
    x, y, z = c
    return [[x + r, y, z], [x - r, y, z], [x, y + r, z], [x, y - r, z], [x, y, z + r], [x, y, z - r]]


def triples(flat):
    return [tuple(flat[i : i + 3]) for i in range(0, len(flat), 3)]


def sub(a, b):
    return [a[k] - b[k] for k in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[k] * b[k] for k in range(3))


def mesh_volume(vertices, triangles):
    """Divergence theorem: positive only when every triangle faces outward."""
    v = triples(vertices)
    return sum(dot(v[a], cross(v[b], v[c])) for a, b, c in triples(triangles)) / 6.0


class GeometryTest(ServerTestCase):
    """GET /v1/scenes/{id}/geometry."""

    def scene_with_known_hulls(self):
        # A 10 mm cube with its centre as an extra point (not a hull vertex),
        # and an octahedron of radius 6 (volume 4/3 r^3 = 288).
        block = cube(0, 0, 0) + [[5.0, 5.0, 5.0]]
        doc = {"name": "known-hulls", "objects": [
            {"name": "block", "stiffness": 2.0, "max_penetration": 1.5, "parts": [{"points": block}]},
            {"name": "gem", "stiffness": 0.5, "parts": [{"points": octahedron((30.0, 0.0, 0.0), 6.0)},
                                                       {"points": cube(50, 0, 0, size=4.0)}]}]}
        return doc, self.upload(doc)["id"]

    def test_known_hulls_exact_vertices_outward_triangles(self):
        doc, scene_id = self.scene_with_known_hulls()
        resp, geometry = self.call("GET", GEOMETRY, id=scene_id, expect=200)
        self.assertEqual(geometry["scene_id"], scene_id)
        self.assertEqual(geometry["bounds"], {"min": [0.0, -6.0, -6.0], "max": [54.0, 10.0, 10.0]})
        self.assertEqual([o["name"] for o in geometry["objects"]], ["block", "gem"])
        block, gem = geometry["objects"]
        self.assertEqual((block["stiffness"], block["max_penetration"]), (2.0, 1.5))
        self.assertEqual((gem["stiffness"], gem["max_penetration"]), (0.5, None))
        self.assertEqual([len(o["parts"]) for o in geometry["objects"]], [1, 2])
        expected = [(cube(0, 0, 0), 1000.0), (octahedron((30.0, 0.0, 0.0), 6.0), 288.0),
                    (cube(50, 0, 0, size=4.0), 64.0)]
        parts = block["parts"] + gem["parts"]
        for part, (corners, volume) in zip(parts, expected):
            with self.subTest(volume=volume):
                self.assertNotIn("points", part)
                # The hull's vertices are exactly the corners: the cube's centre is not one.
                self.assertEqual(sorted(triples(part["vertices"])), sorted(tuple(p) for p in corners))
                self.assertEqual(len(part["triangles"]) % 3, 0)
                n = len(part["vertices"]) // 3
                self.assertTrue(all(0 <= i < n for i in part["triangles"]))
                # A closed triangulated polytope: 2V - 4 triangles (Euler), all outward.
                self.assertEqual(len(part["triangles"]) // 3, 2 * n - 4)
                self.assertAlmostEqual(mesh_volume(part["vertices"], part["triangles"]), volume, places=9)
        self.assertEqual(resp.header("Cache-Control"), "private, no-cache")

    def test_points_are_the_uploaded_points(self):
        doc, scene_id = self.scene_with_known_hulls()
        _, geometry = self.call("GET", GEOMETRY, id=scene_id, query={"points": "true"}, expect=200)
        given = [p["points"] for o in doc["objects"] for p in o["parts"]]
        got = [triples(p["points"]) for o in geometry["objects"] for p in o["parts"]]
        self.assertEqual(got, [[tuple(x) for x in part] for part in given])
        _, plain = self.call("GET", GEOMETRY, id=scene_id, query={"points": "false"}, expect=200)
        self.assertNotIn("points", plain["objects"][0]["parts"][0])

    def test_etag_revalidation_is_304_per_variant(self):
        _, scene_id = self.scene_with_known_hulls()
        resp, _ = self.call("GET", GEOMETRY, id=scene_id, expect=200)
        etag = resp.header("ETag")
        self.assertRegex(etag, r'^"sc_[0-9a-f]{32}-v1"$')
        resp, _ = self.call("GET", GEOMETRY, id=scene_id, headers={"If-None-Match": etag}, expect=304)
        self.assertEqual(resp.body, b"")
        self.assertEqual(resp.header("ETag"), etag)
        self.call("GET", GEOMETRY, id=scene_id, headers={"If-None-Match": '"other", W/' + etag}, expect=304)
        # The variant with points has its own tag: the plain one does not revalidate it.
        resp, _ = self.call("GET", GEOMETRY, id=scene_id, query={"points": "true"},
                            headers={"If-None-Match": etag}, expect=200)
        self.assertNotEqual(resp.header("ETag"), etag)

    def test_real_abdomen_hulls_enclose_their_points(self):
        doc = load_json(abdomen_scene_path())
        scene_id = self.upload(doc)["id"]
        _, geometry = self.call("GET", GEOMETRY, id=scene_id, query={"points": "true"}, expect=200)
        self.assertEqual([o["name"] for o in geometry["objects"]], [o["name"] for o in doc["objects"]])
        for obj in geometry["objects"]:
            for j, part in enumerate(obj["parts"]):
                vertices, points = triples(part["vertices"]), triples(part["points"])
                self.assertTrue(set(vertices) <= set(points), obj["name"])
                self.assertGreater(mesh_volume(part["vertices"], part["triangles"]), 0.0, obj["name"])
                # Every point is inside every triangle's plane (outward normals), to rounding.
                for a, b, c in triples(part["triangles"])[::7]:
                    normal = cross(sub(vertices[b], vertices[a]), sub(vertices[c], vertices[a]))
                    worst = max(dot(normal, sub(p, vertices[a])) for p in points[::5])
                    self.assertLessEqual(worst, 1e-6 * dot(normal, normal) ** 0.5 * 100, (obj["name"], j))

    def test_gzip_of_json_answers(self):
        _, scene_id = self.scene_with_known_hulls()
        path = "/v1/scenes/%s/geometry?points=true" % scene_id
        plain = self.http.request("GET", path)
        packed = self.http.request("GET", path, headers={"Accept-Encoding": "gzip, br"})
        self.assertEqual(packed.header("Content-Encoding"), "gzip")
        self.assertEqual(gzip.decompress(packed.body), plain.body)
        self.assertEqual(packed.header("ETag"), "W/" + plain.header("ETag"))
        self.assertEqual(packed.header("Vary"), "Accept-Encoding")
        revalidated = self.http.request("GET", path, headers={"Accept-Encoding": "gzip",
                                                              "If-None-Match": packed.header("ETag")})
        self.assertEqual(revalidated.status, 304)
        for accept in ("br", "deflate"):
            self.assertIsNone(self.http.request("GET", path, headers={"Accept-Encoding": accept})
                              .header("Content-Encoding"))
        # The openapi document too; a small answer is not compressed.
        doc = self.http.request("GET", "/openapi.yaml", headers={"Accept-Encoding": "gzip"})
        self.assertEqual(doc.header("Content-Encoding"), "gzip")
        self.assertIn(b"/v1/scenes/{id}/geometry", gzip.decompress(doc.body))
        health = self.http.request("GET", "/healthz", headers={"Accept-Encoding": "gzip"})
        self.assertIsNone(health.header("Content-Encoding"))
        self.assertEqual(health.json(), {"status": "ok"})

    def test_bad_points_value_and_unknown_scene(self):
        _, scene_id = self.scene_with_known_hulls()
        resp, doc = self.call("GET", GEOMETRY, id=scene_id, query={"points": "yes"}, expect=400)
        self.assert_problem(resp, doc, 400, "bad-request")
        self.assertIn("points", doc["detail"])
        resp, doc = self.call("GET", GEOMETRY, id="sc_" + "0" * 32, expect=404)
        self.assert_problem(resp, doc, 404, "not-found")
        self.call("DELETE", "/v1/scenes/{id}", id=scene_id, expect=204)
        self.call("GET", GEOMETRY, id=scene_id, expect=404)


class WebRootTest(ServerTestCase):
    """The UI's files at /, from a --web-root made here."""

    OWN_SERVER = True
    START = False

    FILES = {
        "index.html": b"<!doctype html><title>mirsplan</title><script type=module src=./assets/app-1a2b.js></script>",
        "assets/app-1a2b.js": b"console.log('mirsplan');\n",
        "assets/style-9f8e.css": b"body{margin:0}\n",
        "favicon.svg": b"<svg xmlns='http://www.w3.org/2000/svg'/>",
        "docs/index.html": b"<!doctype html><title>docs</title>",
        "assets/big-77aa.js": b"".join(b"export const v%d = %d;\n" % (i, i * i) for i in range(400)),
    }

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.root = tempfile.mkdtemp(prefix="web-", dir=cls.tmp)
        for name, body in cls.FILES.items():
            path = os.path.join(cls.root, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(body)
        with open(os.path.join(cls.tmp, "outside.txt"), "wb") as f:
            f.write(b"not part of the UI")
        cls.server = cls.start_server("--web-root", cls.root)
        cls.http = Http(cls.server.base_url)

    def get(self, path, **headers):
        return self.http.request("GET", path, headers=headers or None)

    def test_files_with_their_types_and_cache_policy(self):
        cases = (("/", "index.html", "text/html; charset=utf-8", "no-cache"),
                 ("/index.html", "index.html", "text/html; charset=utf-8", "no-cache"),
                 ("/assets/app-1a2b.js", "assets/app-1a2b.js", "text/javascript; charset=utf-8",
                  "public, max-age=31536000, immutable"),
                 ("/assets/style-9f8e.css", "assets/style-9f8e.css", "text/css; charset=utf-8",
                  "public, max-age=31536000, immutable"),
                 ("/favicon.svg", "favicon.svg", "image/svg+xml", "no-cache"),
                 ("/docs/", "docs/index.html", "text/html; charset=utf-8", "no-cache"))
        for path, name, content_type, cache in cases:
            with self.subTest(path=path):
                resp = self.get(path)
                self.assertEqual(resp.status, 200, repr(resp))
                self.assertEqual(resp.body, self.FILES[name])
                self.assertEqual(resp.header("Content-Type"), content_type)
                self.assertEqual(resp.header("Cache-Control"), cache)
                self.assertEqual(resp.header("X-Content-Type-Options"), "nosniff")
                self.assertRegex(resp.header("ETag"), r'^"[0-9a-f]{16}"$')
        page = self.get("/")
        self.assertIn("default-src 'self'", page.header("Content-Security-Policy"))
        self.assertIsNone(self.get("/assets/app-1a2b.js").header("Content-Security-Policy"))

    def test_etag_304_and_head(self):
        first = self.get("/assets/app-1a2b.js")
        again = self.get("/assets/app-1a2b.js", **{"If-None-Match": first.header("ETag")})
        self.assertEqual((again.status, again.body), (304, b""))
        self.assertEqual(self.get("/", **{"If-None-Match": first.header("ETag")}).status, 200)
        self.assertNotEqual(self.get("/").header("ETag"), first.header("ETag"))
        head = self.http.request("HEAD", "/assets/app-1a2b.js")
        self.assertEqual((head.status, head.body), (200, b""))
        self.assertEqual(head.header("Content-Length"), str(len(self.FILES["assets/app-1a2b.js"])))

    def test_gzip_when_accepted_with_a_weak_tag(self):
        name = "assets/big-77aa.js"
        plain = self.get("/" + name)
        self.assertIsNone(plain.header("Content-Encoding"))
        self.assertEqual(plain.header("Vary"), "Accept-Encoding")
        for accept in ("gzip", "gzip, deflate, br", "br;q=1, gzip;q=0.5", "*"):
            with self.subTest(accept=accept):
                packed = self.get("/" + name, **{"Accept-Encoding": accept})
                self.assertEqual(packed.header("Content-Encoding"), "gzip")
                self.assertEqual(gzip.decompress(packed.body), self.FILES[name])
                self.assertLess(len(packed.body), len(self.FILES[name]) / 3)
                self.assertEqual(packed.header("ETag"), "W/" + plain.header("ETag"))
                self.assertEqual(packed.header("Content-Type"), "text/javascript; charset=utf-8")
                again = self.get("/" + name, **{"Accept-Encoding": accept, "If-None-Match": packed.header("ETag")})
                self.assertEqual(again.status, 304)
        # Never brotli (httplib's own, far too slow), and q=0 refuses gzip.
        for accept in ("br", "gzip;q=0, br", "identity", "*;q=0"):
            with self.subTest(accept=accept):
                resp = self.get("/" + name, **{"Accept-Encoding": accept})
                self.assertIsNone(resp.header("Content-Encoding"))
                self.assertEqual(resp.body, self.FILES[name])
        # A small file is sent as it is.
        small = self.get("/assets/app-1a2b.js", **{"Accept-Encoding": "gzip"})
        self.assertIsNone(small.header("Content-Encoding"))

    def test_unknown_files_and_paths_outside_are_404_problems(self):
        for path in ("/nothing.js", "/assets/", "/../outside.txt", "/%2e%2e/outside.txt", "/assets/../../outside.txt",
                     "/v1/nothing", "/v1"):
            with self.subTest(path=path):
                resp = self.get(path)
                self.assertEqual(resp.status, 404, repr(resp))
                self.assertEqual(resp.media_type, "application/problem+json")
                self.assertEqual(resp.json()["type"], PROBLEM + "not-found")
                self.assertNotIn(b"not part of the UI", resp.body)

    def test_the_api_is_unchanged_beside_the_ui(self):
        resp = self.http.request("GET", "/v1/scenes")
        self.assertEqual(resp.status, 200)
        self.assertEqual(resp.json()["items"], [])
        self.assertEqual(self.http.request("GET", "/healthz").json(), {"status": "ok"})
        resp = self.http.request("POST", "/", body=b"{}")
        self.assertEqual(resp.status, 404, repr(resp))

    def test_no_web_and_a_bad_web_root(self):
        server = self.start_server("--no-web")
        resp = Http(server.base_url).request("GET", "/")
        self.assertEqual(resp.status, 404, repr(resp))
        self.assertEqual(resp.json()["type"], PROBLEM + "not-found")
        self.assertEqual(server.stop(), 0)
        data_dir = tempfile.mkdtemp(prefix="untouched-", dir=self.tmp)
        for root in (os.path.join(self.tmp, "missing"), self.tmp):  # no folder; a folder with no index.html
            with self.subTest(root=root):
                proc = subprocess.run([server_binary(), "--port", "0", "--data-dir", data_dir, "--web-root", root],
                                      capture_output=True, timeout=20)
                self.assertEqual(proc.returncode, 2, proc.stderr)
                self.assertIn(b"--web-root", proc.stderr)
                self.assertIn(b"index.html", proc.stderr)
                self.assertNotIn(b"listening", proc.stdout)
                self.assertEqual(os.listdir(data_dir), [])

    def test_default_root_is_the_built_ui(self):
        # Without --web-root a server in the build tree serves the UI built
        # beside it (clients/web/dist), and none when it was not built.
        dist = os.environ.get("MIRSPLAN_WEB_DIST") or os.path.join(
            os.path.dirname(os.path.dirname(server_binary())), "clients", "web", "dist")
        index = os.path.join(dist, "index.html")
        server = self.start_server()
        resp = Http(server.base_url).request("GET", "/")
        if os.path.exists(index):
            self.assertEqual(resp.status, 200, repr(resp))
            with open(index, "rb") as f:
                self.assertEqual(resp.body, f.read())
        else:
            self.assertEqual(resp.status, 404, repr(resp))
        self.assertEqual(server.stop(), 0)


class CorsTest(ServerTestCase):
    """--cors-origin: preflights and the headers on answers."""

    OWN_SERVER = True
    SERVER_ARGS = ("--cors-origin", "http://ui.example:5173", "--cors-origin", "https://planning.example")
    ORIGIN = "http://ui.example:5173"

    def test_preflight_from_an_allowed_origin(self):
        resp = self.http.request("OPTIONS", "/v1/plans", headers={
            "Origin": self.ORIGIN, "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "authorization, content-type"})
        self.assertEqual(resp.status, 204, repr(resp))
        self.assertEqual(resp.header("Access-Control-Allow-Origin"), self.ORIGIN)
        self.assertEqual(resp.header("Access-Control-Allow-Methods"), "POST, GET, OPTIONS")
        allowed = [h.strip().lower() for h in resp.header("Access-Control-Allow-Headers").split(",")]
        self.assertIn("authorization", allowed)
        self.assertIn("content-type", allowed)
        self.assertEqual(resp.header("Access-Control-Max-Age"), "600")
        self.assertEqual(resp.header("Vary"), "Origin")
        resp = self.http.request("OPTIONS", "/v1/scenes/sc_%s/geometry" % ("0" * 32), headers={
            "Origin": "https://planning.example", "Access-Control-Request-Method": "GET"})
        self.assertEqual(resp.header("Access-Control-Allow-Methods"), "GET, OPTIONS")

    def test_answers_carry_the_origin_errors_included(self):
        for path, status in (("/v1/scenes", 200), ("/v1/scenes/sc_" + "0" * 32, 404), ("/healthz", 200)):
            with self.subTest(path=path):
                resp = self.http.request("GET", path, headers={"Origin": self.ORIGIN})
                self.assertEqual(resp.status, status)
                self.assertEqual(resp.header("Access-Control-Allow-Origin"), self.ORIGIN)
                self.assertIn("Location", resp.header("Access-Control-Expose-Headers"))
                self.assertIn("ETag", resp.header("Access-Control-Expose-Headers"))
        summary = self.upload({"objects": [{"name": "block", "stiffness": 1.0, "points": cube(0, 0, 0)}]},
                              headers={"Origin": self.ORIGIN})
        self.assertRegex(summary["id"], "^sc_")

    def test_other_origins_and_no_origin_get_no_cors_headers(self):
        for headers in ({"Origin": "http://evil.example"}, {"Origin": "http://ui.example:5174"}, {}):
            with self.subTest(headers=headers):
                resp = self.http.request("GET", "/v1/scenes", headers=headers)
                self.assertEqual(resp.status, 200)
                self.assertIsNone(resp.header("Access-Control-Allow-Origin"))
                self.assertEqual(resp.header("Vary"), "Origin")
                pre = self.http.request("OPTIONS", "/v1/scenes",
                                        headers=dict(headers, **{"Access-Control-Request-Method": "POST"}))
                self.assertEqual(pre.status, 204)
                self.assertEqual(pre.header("Allow"), "POST, GET, OPTIONS")
                self.assertIsNone(pre.header("Access-Control-Allow-Methods"))

    def test_options_on_an_unknown_path_is_404(self):
        resp = self.http.request("OPTIONS", "/v1/nothing", headers={"Origin": self.ORIGIN})
        self.assertEqual(resp.status, 404)
        self.assertEqual(resp.json()["type"], PROBLEM + "not-found")

    def test_any_origin_and_a_preflight_needs_no_token(self):
        token_file = os.path.join(self.tmp, "tokens")
        with open(token_file, "w") as f:
            f.write("s3cret-token\n")
        server = self.start_server("--cors-origin", "*", "--auth-token-file", token_file)
        http = Http(server.base_url)
        pre = http.request("OPTIONS", "/v1/scenes", headers={"Origin": "http://anywhere.example",
                                                             "Access-Control-Request-Method": "GET"})
        self.assertEqual(pre.status, 204, repr(pre))
        self.assertEqual(pre.header("Access-Control-Allow-Origin"), "*")
        self.assertIsNone(pre.header("Vary"))
        denied = http.request("GET", "/v1/scenes", headers={"Origin": "http://anywhere.example"})
        self.assertEqual(denied.status, 401)
        self.assertEqual(denied.header("Access-Control-Allow-Origin"), "*")
        self.assertIn("WWW-Authenticate", denied.header("Access-Control-Expose-Headers"))
        self.assertEqual(server.stop(), 0)

    def test_bad_origins_are_refused_and_the_variable_takes_a_list(self):
        for value in ("ui.example", "http://ui.example/path", "ftp://ui.example", ""):
            with self.subTest(value=value):
                proc = subprocess.run([server_binary(), "--port", "0", "--data-dir", ":memory:", "--cors-origin", value],
                                      capture_output=True, timeout=20)
                self.assertEqual(proc.returncode, 2, proc.stderr)
                self.assertIn(b"--cors-origin", proc.stderr)
        server = self.start_server(env={"MIRSPLAN_CORS_ORIGINS": "http://a.example,http://b.example:8000",
                                        "MIRSPLAN_DATA_DIR": ":memory:"})
        http = Http(server.base_url)
        for origin in ("http://a.example", "http://b.example:8000"):
            self.assertEqual(http.request("GET", "/healthz", headers={"Origin": origin})
                             .header("Access-Control-Allow-Origin"), origin)
        self.assertEqual(server.stop(), 0)
        # A flag replaces the variable's list.
        server = self.start_server("--cors-origin", "http://c.example",
                                   env={"MIRSPLAN_CORS_ORIGINS": "http://a.example", "MIRSPLAN_DATA_DIR": ":memory:"})
        http = Http(server.base_url)
        self.assertIsNone(http.request("GET", "/healthz", headers={"Origin": "http://a.example"})
                          .header("Access-Control-Allow-Origin"))
        self.assertEqual(http.request("GET", "/healthz", headers={"Origin": "http://c.example"})
                         .header("Access-Control-Allow-Origin"), "http://c.example")
        self.assertEqual(server.stop(), 0)


if __name__ == "__main__":
    unittest.main()
