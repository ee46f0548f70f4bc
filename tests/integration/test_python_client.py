"""The Python client (clients/python/mirsplan_client) against the real server.

Each class starts mirsplan-server (`--port 0`, a temporary data dir, 2
workers) and talks to it only through the client, except where a test
compares the client's answer with a raw fetch of the same resource.

With MIRSPLAN_CLIENT_INSTALLED set to a venv (python_client_installed.sh),
the suite runs against the package pip installed there instead of the
source tree.
"""

import copy
import importlib.metadata
import math
import os
import re
import shutil
import socket
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
REPO_ROOT = os.path.dirname(os.path.dirname(HERE))
INSTALLED = os.environ.get("MIRSPLAN_CLIENT_INSTALLED")
if not INSTALLED:
    sys.path.insert(0, os.path.join(REPO_ROOT, "clients", "python"))

from anatomy_fixtures import binary_stl, box_triangles, octahedron_obj  # noqa: E402
from mirsplan_http import EXAMPLE_REQUEST, EXAMPLE_SCENE, Http, ServerProcess, server_binary, strict_json  # noqa: E402
from pg_cluster import database_for  # noqa: E402

import mirsplan_client  # noqa: E402
from mirsplan_client import (  # noqa: E402
    ApiError,
    BadRequestError,
    Client,
    ConflictError,
    ConnectionFailedError,
    Event,
    MirsplanError,
    NotFoundError,
    RequestTimeoutError,
    TransportError,
    UnauthorizedError,
    ValidationError,
)
from mirsplan_client.events import parse_events  # noqa: E402

PLAN_ID = re.compile(r"^pl_[0-9a-f]{32}$")
SCENE_ID = re.compile(r"^sc_[0-9a-f]{32}$")


def load_json(path):
    with open(path, "rb") as f:
        return strict_json(f.read())


def example_request():
    """The shipped plan request for the shipped scene (about 0.4 s)."""
    return load_json(EXAMPLE_REQUEST)


def timed_request(time_limit_ms):
    """A plan that runs until its time limit: Nelder-Mead in 21 dimensions to
    a tolerance of 1e-12 mm does not converge first."""
    request = example_request()
    request["degree"] = 8
    request["steps"] = 300
    request["optimizer"] = {"method": "nelder-mead", "max_evaluations": 10000000, "restarts": 1000,
                            "tolerance": 1e-12, "time_limit_ms": time_limit_ms}
    return request


def points_in(scene):
    return sum(len(part["points"]) for o in scene["objects"] for part in o.get("parts", [{"points": o.get("points", [])}]))


class ServerCase(unittest.TestCase):
    SERVER_ARGS = ()

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mirsplan-py-")
        flags = ["--port", "0", "--data-dir", os.path.join(cls.tmp, "data"), "--workers", "2",
                 "--shutdown-grace-seconds", "2"]
        os.mkdir(os.path.join(cls.tmp, "data"))
        if os.environ.get("MIRSPLAN_TEST_DATABASE"):  # the suite on PostgreSQL (pg_cluster.py)
            flags += ["--database", database_for(os.environ["MIRSPLAN_TEST_DATABASE"], cls.tmp)]
        cls.server = ServerProcess(server_binary(), flags + list(cls.SERVER_ARGS), os.path.join(cls.tmp, "server.log"))
        cls.server.start()

    @classmethod
    def tearDownClass(cls):
        rc = cls.server.stop()
        shutil.rmtree(cls.tmp, ignore_errors=True)
        if rc != 0:
            raise AssertionError("mirsplan-server exited with %r on SIGTERM; log tail:\n%s" % (rc, cls.server.log_tail()))


class ClientTest(ServerCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.client = Client(cls.server.base_url)
        with open(EXAMPLE_SCENE, "rb") as f:
            cls.scene_bytes = f.read()
        cls.scene_doc = strict_json(cls.scene_bytes)
        cls.scene = cls.client.upload_scene(cls.scene_bytes)

    # ------------------------------------------------------------ scenes

    def test_upload_returns_the_summary_the_server_keeps(self):
        summary = self.scene
        self.assertRegex(summary["id"], SCENE_ID)
        self.assertEqual(summary["name"], self.scene_doc["name"])
        self.assertEqual([o["name"] for o in summary["objects"]], [o["name"] for o in self.scene_doc["objects"]])
        self.assertEqual(summary["points"], points_in(self.scene_doc))
        self.assertEqual(self.client.get_scene(summary["id"]), summary)
        full = self.client.get_scene(summary["id"], include_points=True)
        self.assertEqual(points_in(full["document"]), summary["points"])
        # A dict goes up as well as the file's bytes, with the same summary but its own id.
        again = self.client.upload_scene(self.scene_doc)
        self.assertNotEqual(again["id"], summary["id"])
        self.assertEqual({k: v for k, v in again.items() if k not in ("id", "created_at")},
                         {k: v for k, v in summary.items() if k not in ("id", "created_at")})
        self.assertIsNone(self.client.delete_scene(again["id"]))
        with self.assertRaises(NotFoundError):
            self.client.get_scene(again["id"])

    def test_import_scene_uploads_the_manifest_and_its_files(self):
        manifest = {"name": "imported", "units": "cm",
                    "objects": [{"name": "block", "mesh": "parts/block.stl", "stiffness": 1.5},
                                {"name": "gem", "mesh": "gem.obj", "stiffness": 0.5, "max_penetration": 2.0}]}
        files = {"parts/block.stl": binary_stl(box_triangles((0, 0, 0), (4, 3, 2))),
                 "gem.obj": octahedron_obj((10, 1.5, 1), 1.5)}
        summary = self.client.import_scene(manifest, files)
        self.assertRegex(summary["id"], SCENE_ID)
        self.assertEqual(summary["name"], "imported")
        report = summary.pop("import")
        self.assertEqual([(o["name"], o["file"], o["format"]) for o in report["objects"]],
                         [("block", "parts/block.stl", "stl"), ("gem", "gem.obj", "obj")])
        self.assertAlmostEqual(report["objects"][0]["volume_mm3"], 40 * 30 * 20, delta=0.05, msg="cm became mm")
        self.assertEqual(self.client.get_scene(summary["id"]), summary)
        for got, want in zip(summary["bounds"]["min"] + summary["bounds"]["max"], [0, 0, -5, 115, 30, 25]):
            self.assertAlmostEqual(got, want, delta=1e-4)
        # A file the manifest names but the call lacks: the server's pointer.
        with self.assertRaises(ValidationError) as caught:
            self.client.import_scene(manifest, {"gem.obj": files["gem.obj"]})
        self.assertEqual(caught.exception.pointers, ["/objects/0/mesh"])
        self.assertIn("parts/block.stl: ", caught.exception.errors[0]["message"])
        self.assertTrue(self.client.delete_scene(summary["id"]) is None)

    # ------------------------------------------------------------- plans

    def test_plan_with_wait_has_the_cost_a_raw_fetch_gives(self):
        request = example_request()
        plan = self.client.plan(self.scene["id"], request)
        self.assertRegex(plan["id"], PLAN_ID)
        self.assertEqual(plan["status"], "succeeded")
        cost = plan["result"]["cost"]
        self.assertIsInstance(cost, float)
        self.assertTrue(math.isfinite(cost) and cost > 0, cost)
        raw = Http(self.server.base_url).request("GET", "/v1/plans/" + plan["id"])
        self.assertEqual(raw.status, 200, repr(raw))
        self.assertEqual(raw.json()["result"]["cost"], cost)
        self.assertEqual(raw.json(), plan)
        self.assertEqual(plan["progress"]["best_cost"], cost)
        self.assertEqual(plan["result"]["control_points"][0], request["start"])
        self.assertEqual(plan["result"]["control_points"][-1], request["goal"])
        self.assertEqual(len(plan["result"]["control_points"]), request["degree"] + 1)

    def test_plan_followed_by_events_to_its_end(self):
        seen = []
        plan = self.client.plan(self.scene["id"], timed_request(1500), on_event=seen.append)
        self.assertEqual(plan["status"], "succeeded")
        self.assertTrue(plan["result"]["timed_out"])
        self.assertTrue(all(isinstance(e, Event) for e in seen))
        self.assertEqual([e.name for e in seen], ["progress"] * (len(seen) - 1) + ["end"])
        self.assertGreaterEqual(len(seen), 2, "the server sends at least one progress event to an unfinished plan")
        self.assertEqual(seen[-1].data, {"id": plan["id"], "status": "succeeded"})
        progress = [e.data for e in seen[:-1]]
        for before, after in zip(progress, progress[1:]):
            self.assertLessEqual(before["evaluations"], after["evaluations"])
            self.assertLessEqual(before["elapsed_ms"], after["elapsed_ms"])
            if before["best_cost"] is not None:
                self.assertLessEqual(after["best_cost"], before["best_cost"])
        for p in progress:
            self.assertIn(p["status"], ("queued", "running"))
            self.assertEqual(set(p), {"evaluations", "best_cost", "restarts", "elapsed_ms", "status"})
        self.assertLessEqual(progress[-1]["evaluations"], plan["result"]["evaluations"])
        if progress[-1]["best_cost"] is not None:
            self.assertLessEqual(plan["result"]["cost"], progress[-1]["best_cost"])
        # A finished plan's stream is its end event alone.
        self.assertEqual(list(self.client.events(plan["id"])), [seen[-1]])

    def test_cancel_of_a_long_plan_keeps_its_best_so_far(self):
        submitted = self.client.submit_plan(self.scene["id"], timed_request(60000))
        self.assertIn(submitted["status"], ("queued", "running"))
        for event in self.client.events(submitted["id"], timeout=60):
            if event.data.get("status") == "running" and event.data.get("best_cost") is not None:
                break
        else:
            self.fail("the plan ended before it was seen running")
        plan = self.client.cancel_plan(submitted["id"], timeout=60)
        self.assertEqual(plan["id"], submitted["id"])
        self.assertEqual(plan["status"], "cancelled")
        self.assertEqual(plan["result"]["status"], "cancelled")
        self.assertFalse(plan["result"]["timed_out"])
        self.assertTrue(math.isfinite(plan["result"]["cost"]))
        self.assertLessEqual(plan["result"]["cost"], plan["result"]["initial_cost"])
        self.assertEqual(self.client.get_plan(plan["id"]), plan)
        # Once it has ended, the server's DELETE removes it.
        self.assertIsNone(self.client.delete_plan(plan["id"]))
        with self.assertRaises(NotFoundError):
            self.client.get_plan(plan["id"])

    def test_a_plan_that_outlives_its_timeout(self):
        for on_event in (None, lambda e: None):  # through ?wait= and through the event stream
            with self.subTest(events=on_event is not None):
                with self.assertRaises(RequestTimeoutError) as caught:
                    self.client.plan(self.scene["id"], timed_request(60000), on_event=on_event, timeout=1.0)
                e = caught.exception
                self.assertIsInstance(e, TransportError)
                self.assertRegex(e.plan_id, PLAN_ID)
                self.assertEqual(e.seconds, 1.0)
                self.assertIn(e.plan_id, str(e))
                self.assertIn("within 1 s", str(e))
                self.assertIn(self.client.get_plan(e.plan_id)["status"], ("queued", "running"))
                self.assertEqual(self.client.cancel_plan(e.plan_id, timeout=60)["status"], "cancelled")

    def test_export_plan_gives_the_servers_file_and_writes_it(self):
        plan = self.client.plan(self.scene["id"], example_request())
        raw = Http(self.server.base_url)
        folder = tempfile.mkdtemp(dir=self.tmp)
        for fmt, suffix in (("slicer", ".mrk.json"), ("stl", ".stl"), ("csv", ".csv")):
            data = self.client.export_plan(plan["id"], fmt)
            fetched = raw.request("GET", "/v1/plans/%s/export?format=%s" % (plan["id"], fmt))
            self.assertEqual(fetched.status, 200, repr(fetched))
            self.assertEqual(data, fetched.body)
            # Into a folder: under the server's name; to a path: there.
            self.assertEqual(self.client.export_plan(plan["id"], fmt, path=folder), data)
            with open(os.path.join(folder, plan["id"] + suffix), "rb") as f:
                self.assertEqual(f.read(), data)
            target = os.path.join(folder, "chosen" + suffix)
            self.client.export_plan(plan["id"], fmt, path=target)
            with open(target, "rb") as f:
                self.assertEqual(f.read(), data)
        self.assertEqual(sorted(os.listdir(folder)), sorted(
            [plan["id"] + s for s in (".mrk.json", ".stl", ".csv")] + ["chosen" + s for s in (".mrk.json", ".stl", ".csv")]))
        markups = strict_json(self.client.export_plan(plan["id"], "slicer"))
        self.assertEqual([p["position"] for p in markups["markups"][0]["controlPoints"]],
                         [s["tip"] for s in plan["result"]["trace"]])
        lines = self.client.export_plan(plan["id"], "csv").decode("utf-8").split("\r\n")
        self.assertEqual(lines[0], ",".join(["u", "tip_x", "tip_y", "tip_z"] +
                                            ["pd_" + o["name"] for o in self.scene["objects"]]))

    def test_export_plan_errors_are_typed(self):
        with self.assertRaises(NotFoundError):
            self.client.export_plan("pl_" + "0" * 32, "csv")
        plan = self.client.plan(self.scene["id"], example_request())
        with self.assertRaises(BadRequestError) as caught:
            self.client.export_plan(plan["id"], "obj")
        self.assertEqual(caught.exception.detail, "format must be one of slicer, stl, csv, got 'obj'")
        submitted = self.client.submit_plan(self.scene["id"], timed_request(60000))
        try:
            with self.assertRaises(ConflictError) as caught:
                self.client.export_plan(submitted["id"], "slicer", path=self.tmp)
            e = caught.exception
            self.assertEqual((e.status, e.kind), (409, "conflict"))
            self.assertRegex(e.detail, r"is (queued|running) and has no result")
            self.assertFalse([n for n in os.listdir(self.tmp) if n.startswith(submitted["id"])])
        finally:
            self.client.cancel_plan(submitted["id"], timeout=60)

    # ----------------------------------------------------- port searches

    def test_port_search_ranks_ports_whose_plans_the_client_reproduces(self):
        request = example_request()
        ex, ey, ez = request["entry_point"]
        search_request = {k: v for k, v in request.items() if k not in ("entry_point", "start")}
        search_request["candidates"] = {"points": [[ex + dx, ey + dy, ez] for dx in (-10, 0, 10) for dy in (-10, 10)]}
        search_request["top"] = 2
        seen = []
        search = self.client.port_search(self.scene["id"], search_request, on_event=seen.append)
        self.assertRegex(search["id"], r"^ps_[0-9a-f]{32}$")
        self.assertEqual(search["status"], "succeeded")
        self.assertEqual(seen[-1].data, {"id": search["id"], "status": "succeeded"})
        for e in seen[:-1]:
            self.assertEqual(set(e.data), {"candidates_done", "candidates_total", "best_cost", "best_feasible",
                                           "elapsed_ms", "status"})
        result = search["result"]
        self.assertEqual(result["counts"]["candidates"], 6)
        self.assertEqual(len(result["ports"]), 2)
        best = result["ports"][0]
        plan = self.client.plan(self.scene["id"], best["plan_request"])
        self.assertEqual(plan["result"]["cost"], best["cost"])
        self.assertEqual(plan["result"]["control_points"], best["control_points"])
        self.assertEqual(self.client.get_port_search(search["id"]), search)
        listed = [s["id"] for s in self.client.list_port_searches(scene_id=self.scene["id"])["items"]]
        self.assertIn(search["id"], listed)
        self.assertNotIn(search["id"], [p["id"] for p in self.client.iter_plans(scene_id=self.scene["id"])])
        self.assertEqual([e.name for e in self.client.port_search_events(search["id"])], ["end"])
        self.assertIsNone(self.client.delete_port_search(search["id"]))
        with self.assertRaises(NotFoundError):
            self.client.get_port_search(search["id"])
        with self.assertRaises(ValidationError) as caught:
            self.client.submit_port_search(self.scene["id"], dict(search_request, top=0))
        self.assertEqual(caught.exception.pointers, ["/top"])

    # ---------------------------------------------------------- evaluate

    def test_evaluate_gives_the_cost_of_a_planned_path(self):
        request = example_request()
        request["optimizer"] = dict(request["optimizer"], seed=7)
        plan = self.client.plan(self.scene["id"], request)
        body = {"entry_point": request["entry_point"], "probe": request["probe"], "engine": request["engine"],
                "control_points": plan["result"]["control_points"], "steps": request["steps"]}
        answer = self.client.evaluate(self.scene["id"], body)
        self.assertAlmostEqual(answer["cost"], plan["result"]["cost"], delta=1e-9 * plan["result"]["cost"])
        self.assertEqual(len(answer["trace"]), request["steps"])
        self.assertAlmostEqual(sum(s["pd"] for s in answer["trace"]), answer["cost"], delta=1e-9 * answer["cost"])
        self.assertEqual(answer["max_penetration_by_object"], plan["result"]["max_penetration_by_object"])

        class Array:
            """Stands for a numpy array, as 3D Slicer hands out points."""

            def __init__(self, values):
                self.values = values

            def tolist(self):
                return list(self.values)

        totals = self.client.evaluate(self.scene["id"], dict(body, entry_point=Array(body["entry_point"]), trace=False))
        self.assertNotIn("trace", totals)
        self.assertEqual(totals["cost"], answer["cost"])
        with self.assertRaises(ValueError):
            self.client.evaluate(self.scene["id"], dict(body, entry_point=[float("nan"), 0.0, 0.0]))

    # -------------------------------------------------------------- list

    def test_list_scenes_and_plans_page_by_page(self):
        scene = self.client.upload_scene(self.scene_bytes)
        request = example_request()
        request["optimizer"] = dict(request["optimizer"], max_evaluations=300)
        ids = [self.client.plan(scene["id"], dict(request, steps=steps))["id"] for steps in (20, 30, 40)]
        page = self.client.list_plans(scene_id=scene["id"])
        self.assertEqual([p["id"] for p in page["items"]], ids[::-1])  # newest first
        self.assertIsNone(page["next_page_token"])
        self.assertTrue(all("result" not in p and p["scene_id"] == scene["id"] for p in page["items"]))
        first = self.client.list_plans(scene_id=scene["id"], limit=2)
        self.assertEqual([p["id"] for p in first["items"]], ids[:0:-1])
        self.assertIsInstance(first["next_page_token"], str)
        self.assertEqual([p["id"] for p in self.client.iter_plans(scene_id=scene["id"], limit=1)], ids[::-1])
        self.assertEqual([p["id"] for p in self.client.iter_plans(scene_id=scene["id"], status="succeeded")], ids[::-1])
        self.assertEqual(list(self.client.iter_plans(scene_id=scene["id"], status="failed")), [])
        scenes = [s["id"] for s in self.client.iter_scenes(limit=1)]
        self.assertEqual(scenes[0], scene["id"])
        self.assertIn(self.scene["id"], scenes)
        self.assertEqual(self.client.list_scenes(limit=1)["items"], [scene])

    # ------------------------------------------------------------ errors

    def test_a_bad_field_is_a_validation_error_with_its_pointer(self):
        request = dict(example_request(), degree=0)
        with self.assertRaises(ValidationError) as caught:
            self.client.submit_plan(self.scene["id"], request)
        e = caught.exception
        self.assertIsInstance(e, ApiError)
        self.assertIsInstance(e, MirsplanError)
        self.assertEqual((e.status, e.kind, e.type), (422, "validation", "urn:mirsplan:problem:validation"))
        self.assertEqual(e.pointers, ["/degree"])
        self.assertEqual(e.errors, [{"pointer": "/degree", "message": "must be an integer from 1 to 15 (got 0)"}])
        self.assertEqual(e.title, e.problem["title"])
        self.assertEqual(e.detail, "1 error(s); see errors")
        self.assertRegex(e.request_id, r"^[A-Za-z0-9._-]{1,128}$")
        self.assertIn("/degree: must be an integer from 1 to 15 (got 0)", str(e))
        self.assertIn("422", str(e))
        # The problem is the server's document, as a raw request gets it.
        raw = Http(self.server.base_url).request("POST", "/v1/plans", body=dict(request, scene_id=self.scene["id"]))
        self.assertEqual(raw.status, 422)
        self.assertEqual(dict(raw.json(), request_id=e.request_id), e.problem)

    def test_every_bad_field_is_reported_in_the_servers_order(self):
        with self.assertRaises(ValidationError) as caught:
            self.client.plan(self.scene["id"], dict(example_request(), degree=16, steps=1, engine="fast"))
        self.assertEqual(caught.exception.pointers, ["/degree", "/steps", "/engine"])
        with self.assertRaises(ValidationError) as caught:
            self.client.submit_plan("sc_" + "0" * 32, example_request())
        self.assertEqual(caught.exception.pointers, ["/scene_id"])
        bad_scene = copy.deepcopy(self.scene_doc)
        bad_scene["objects"][1]["stiffness"] = -1
        with self.assertRaises(ValidationError) as caught:
            self.client.upload_scene(bad_scene)
        self.assertEqual(caught.exception.pointers, ["/objects/1/stiffness"])

    def test_unknown_ids_are_not_found(self):
        missing = "pl_" + "0" * 32
        for call in (lambda: self.client.get_plan(missing), lambda: self.client.cancel_plan(missing),
                     lambda: self.client.follow(missing)):
            with self.assertRaises(NotFoundError) as caught:
                call()
            e = caught.exception
            self.assertEqual((e.status, e.kind), (404, "not-found"))
            self.assertEqual(e.detail, "no plan with id '%s'" % missing)
            self.assertEqual(e.errors, [])
        with self.assertRaises(NotFoundError) as caught:
            self.client.evaluate("sc_" + "0" * 32, {"entry_point": [0, 0, 0], "tips": [[0, 0, 0]]})
        self.assertEqual(caught.exception.detail, "no scene with id 'sc_%s'" % ("0" * 32))

    def test_a_bad_query_parameter_is_a_bad_request(self):
        with self.assertRaises(BadRequestError) as caught:
            self.client.list_plans(status="done")
        e = caught.exception
        self.assertEqual((e.status, e.kind), (400, "bad-request"))
        self.assertEqual(e.detail, "status must be one of queued, running, succeeded, failed, cancelled")
        with self.assertRaises(BadRequestError) as caught:
            self.client.list_scenes(limit=0)
        self.assertEqual(caught.exception.detail, "limit must be an integer from 1 to 200")


class AuthTest(ServerCase):
    TOKEN = "python-client-token-0123456789"

    @classmethod
    def setUpClass(cls):
        cls.tokens = tempfile.mkdtemp(prefix="mirsplan-py-tokens-")
        path = os.path.join(cls.tokens, "tokens")
        with open(path, "w") as f:
            f.write(cls.TOKEN + "\n")
        cls.SERVER_ARGS = ("--auth-token-file", path)
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tokens, ignore_errors=True)
        super().tearDownClass()

    def test_a_wrong_or_missing_token_is_unauthorized(self):
        for token in ("wrong-token", self.TOKEN + "x", None):
            with self.subTest(token=token):
                with self.assertRaises(UnauthorizedError) as caught:
                    Client(self.server.base_url, token=token).list_scenes()
                e = caught.exception
                self.assertEqual((e.status, e.kind), (401, "unauthorized"))
                self.assertIn("401", str(e))

    def test_the_right_token_plans_and_follows(self):
        client = Client(self.server.base_url, token=self.TOKEN)
        with open(EXAMPLE_SCENE, "rb") as f:
            scene = client.upload_scene(f.read())
        request = example_request()
        request["optimizer"] = dict(request["optimizer"], max_evaluations=300)
        seen = []
        plan = client.plan(scene["id"], request, on_event=seen.append)
        self.assertEqual(plan["status"], "succeeded")
        self.assertEqual(seen[-1], Event("end", {"id": plan["id"], "status": "succeeded"}))
        self.assertEqual([p["id"] for p in client.iter_plans()], [plan["id"]])


class TransportFailureTest(unittest.TestCase):
    """Failures below HTTP, on local sockets: one that never answers, one that refuses."""

    def test_a_silent_server_is_a_timeout(self):
        with socket.socket() as listener:
            listener.bind(("127.0.0.1", 0))
            listener.listen(4)
            url = "http://127.0.0.1:%d" % listener.getsockname()[1]
            for client, call, seconds in ((Client(url, timeout=0.3), lambda c: c.list_scenes(), 0.3),
                                          (Client(url), lambda c: c.get_plan("pl_x", timeout=0.2), 0.2)):
                with self.assertRaises(RequestTimeoutError) as caught:
                    call(client)
                e = caught.exception
                self.assertEqual(e.seconds, seconds)
                self.assertIsNone(e.plan_id)
                self.assertIn(url + "/v1/", str(e))
                self.assertIn("no answer within %g s" % seconds, str(e))

    def test_a_refused_connection_is_a_connection_failure(self):
        with socket.socket() as bound:  # bound, not listening: connections are refused
            bound.bind(("127.0.0.1", 0))
            url = "http://127.0.0.1:%d" % bound.getsockname()[1]
            with self.assertRaises(ConnectionFailedError) as caught:
                Client(url, timeout=5).list_plans()
            self.assertIn("GET %s/v1/plans" % url, str(caught.exception))
            self.assertIsInstance(caught.exception, TransportError)

    def test_a_base_url_must_be_http(self):
        for url in ("127.0.0.1:8080", "ftp://host/", "http://"):
            with self.subTest(url=url):
                with self.assertRaises(ValueError):
                    Client(url)


class EventParserTest(unittest.TestCase):
    """The stream parser on text a proxy may reshape (the server's own is above)."""

    def test_comments_crlf_and_split_data(self):
        lines = [b": keep-alive\r\n", b"\r\n", b"event: progress\r\n", b'data: {"evaluations": 1,\r\n',
                 b'data: "status": "running"}\r\n', b"\r\n", b"event:end\n", b'data:{"id": "pl_1", "status": "failed"}\n',
                 b"\n", b"event: progress\n", b'data: {"cut": "off"}\n']
        self.assertEqual(list(parse_events(lines)),
                         [Event("progress", {"evaluations": 1, "status": "running"}),
                          Event("end", {"id": "pl_1", "status": "failed"})])

    def test_data_that_is_not_an_object_is_a_response_error(self):
        with self.assertRaises(mirsplan_client.ResponseError):
            list(parse_events([b"event: progress\n", b"data: [1]\n", b"\n"]))


class PackageTest(unittest.TestCase):
    """The package under test, and its version: the project's."""

    def test_the_package_is_the_installed_one_or_the_source_tree(self):
        where = os.path.realpath(mirsplan_client.__file__)
        if INSTALLED:
            self.assertTrue(where.startswith(os.path.realpath(INSTALLED) + os.sep), where)
            self.assertIn("site-packages", where)
        else:
            self.assertEqual(where, os.path.realpath(os.path.join(REPO_ROOT, "clients", "python",
                                                                  "mirsplan_client", "__init__.py")))

    def test_its_version_is_the_projects(self):
        with open(os.path.join(REPO_ROOT, "CMakeLists.txt")) as f:
            project = re.search(r"project\(mirsplan VERSION ([0-9.]+)", f.read()).group(1)
        self.assertEqual(mirsplan_client.__version__, project)
        self.assertIn("mirsplan-client-python/" + project + " ", mirsplan_client.transport.USER_AGENT)
        if INSTALLED:
            self.assertEqual(importlib.metadata.version("mirsplan-client"), project)


if __name__ == "__main__":
    unittest.main()
