"""HTTP integration tests of mirsplan-server, against api/openapi.yaml.

Run with Debian's interpreter (standard library + python3-yaml + python3-jsonschema):

    MIRSPLAN_SERVER=build/server/mirsplan-server /usr/bin/python3 -m unittest discover -s tests/integration -v

Every test class starts the real server (`--port 0`, a temporary data dir,
2 workers) and stops it with SIGTERM, expecting exit code 0. With
MIRSPLAN_BASE_URL set (and MIRSPLAN_TOKEN if that server needs one) the
tests that need no server of their own run against that URL instead, and
only the ones that restart, kill or reconfigure a server are skipped.

Every JSON response is validated against the schema openapi.yaml gives for
its route, method and status; a status the document does not declare fails.
"""

import concurrent.futures
import copy
import hashlib
import json
import math
import os
import re
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import scene_cache  # noqa: E402
from mirsplan_http import (  # noqa: E402
    CURL_DIR,
    EXAMPLE_REQUEST,
    EXAMPLE_SCENE,
    Contract,
    Http,
    ServerProcess,
    abdomen_dir,
    dumps,
    metric_sum,
    parse_metrics,
    read_sse,
    server_binary,
    strict_json,
)
from pg_cluster import database_for  # noqa: E402

BASE_URL = os.environ.get("MIRSPLAN_BASE_URL", "").rstrip("/")
BASE_TOKEN = os.environ.get("MIRSPLAN_TOKEN") or None
# Set by pg_cluster.py: the suite's servers then store in PostgreSQL.
TEST_DATABASE = os.environ.get("MIRSPLAN_TEST_DATABASE")
CONTRACT = Contract()
FINISHED = ("succeeded", "failed", "cancelled")
PROBLEM = "urn:mirsplan:problem:"


def load_json(path):
    with open(path, "rb") as f:
        return strict_json(f.read())


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def abdomen_scene_path():
    return os.path.join(abdomen_dir(), "scene.json")


def cholecystectomy():
    return load_json(os.path.join(abdomen_dir(), "requests", "cholecystectomy.json"))


def small_request(base=None, steps=30, max_evaluations=200, **fields):
    """A plan request with a small budget (a few ms on the real abdomen)."""
    request = copy.deepcopy(base) if base is not None else cholecystectomy()
    request["steps"] = steps
    request.setdefault("optimizer", {})
    request["optimizer"] = dict(request["optimizer"], max_evaluations=max_evaluations)
    request.update(fields)
    return request


def long_request(base=None, time_limit_ms=60000):
    """A plan that runs until its time limit: degree 15 over 1000 poses costs
    about 12 ms an evaluation and Nelder-Mead in 42 dimensions does not
    converge to 1e-12 mm for a long time."""
    request = copy.deepcopy(base) if base is not None else cholecystectomy()
    request["degree"] = 15
    request["steps"] = 1000
    request["optimizer"] = {
        "method": "nelder-mead",
        "max_evaluations": 1000000,
        "time_limit_ms": time_limit_ms,
        "restarts": 1000,
        "tolerance": 1e-12,
    }
    return request


def cube(x0, y0, z0, size=10.0):
    return [[x0 + dx * size, y0 + dy * size, z0 + dz * size] for dx in (0, 1) for dy in (0, 1) for dz in (0, 1)]


def tiny_scene(name=None):
    """Two cubes: uploads and plans in no time."""
    doc = {
        "objects": [
            {"name": "block", "stiffness": 2.0, "max_penetration": 1.0, "parts": [{"points": cube(0, 0, 0)}]},
            {"name": "wall", "stiffness": 0.5, "points": cube(20, 0, 0)},
        ]
    }
    if name is not None:
        doc["name"] = name
    return doc


def tiny_request():
    return {
        "entry_point": [5.0, 5.0, 40.0],
        "start": [5.0, 5.0, 15.0],
        "goal": [25.0, 5.0, 5.0],
        "degree": 3,
        "steps": 20,
        "optimizer": {"max_evaluations": 100},
    }


def scene_objects_as_parts(doc):
    """The objects of a scene document in the form the server writes back."""
    out = []
    for o in doc["objects"]:
        n = {"name": o["name"], "stiffness": o["stiffness"]}
        if "max_penetration" in o:
            n["max_penetration"] = o["max_penetration"]
        n["parts"] = o["parts"] if "parts" in o else [{"points": o["points"]}]
        out.append(n)
    return out


def bounds_of(points):
    return {"min": [min(p[k] for p in points) for k in range(3)], "max": [max(p[k] for p in points) for k in range(3)]}


class ServerTestCase(unittest.TestCase):
    """Starts the real server for the class (or uses MIRSPLAN_BASE_URL)."""

    SERVER_ARGS = ()
    OWN_SERVER = False  # restarts, kills or reconfigures: skipped with MIRSPLAN_BASE_URL
    START = True  # start the class's server in setUpClass
    maxDiff = 4000

    @classmethod
    def setUpClass(cls):
        if BASE_URL and cls.OWN_SERVER:
            raise unittest.SkipTest("starts its own server; MIRSPLAN_BASE_URL is set")
        cls.tmp = tempfile.mkdtemp(prefix="mirsplan-it-")
        cls.servers = []
        cls.server = None
        if BASE_URL:
            cls.http = Http(BASE_URL, token=BASE_TOKEN)
        elif cls.START:
            cls.server = cls.start_server(*cls.SERVER_ARGS)
            cls.http = Http(cls.server.base_url)
        if cls.server is not None or BASE_URL:
            cls.base_url = cls.http.base_url

    @classmethod
    def tearDownClass(cls):
        failures = []
        for server in cls.servers:
            if server.proc is not None and server.proc.poll() is None:
                rc = server.stop()
                if rc != 0:
                    failures.append("mirsplan-server %s exited with %r on SIGTERM; log tail:\n%s"
                                    % (" ".join(server.args), rc, server.log_tail()))
        if os.environ.get("MIRSPLAN_TEST_KEEP") is None:
            shutil.rmtree(cls.tmp, ignore_errors=True)
        if failures:
            raise AssertionError("\n".join(failures))

    @classmethod
    def start_server(cls, *args, data_dir=None, cwd=None, workers="2", env=None):
        """The server on --port 0 with a fresh data dir; `workers=None` leaves --workers out."""
        if data_dir is None:
            data_dir = tempfile.mkdtemp(prefix="data-", dir=cls.tmp)
        flags = ["--port", "0", "--data-dir", data_dir, "--shutdown-grace-seconds", "2"]
        if TEST_DATABASE and "--database" not in args:
            # The same suite on PostgreSQL: a database per data dir, so a restart
            # with the same dir finds its records; :memory: gets a new one each time.
            key = data_dir if data_dir != ":memory:" else object()
            flags += ["--database", database_for(TEST_DATABASE, key)]
        if "--workers" not in args and workers is not None:
            flags += ["--workers", workers]
        log = os.path.join(cls.tmp, "server-%d.log" % len(cls.servers))
        server_env = None
        if env is not None:
            server_env = {k: v for k, v in os.environ.items() if not k.startswith("MIRSPLAN_")}
            server_env.update(env)
        server = ServerProcess(server_binary(), flags + list(args), log, cwd=cwd, env=server_env)
        cls.servers.append(server)
        server.start()
        return server

    # ----------------------------------------------------------- requests

    def call(self, method, route, id=None, query=None, body=None, expect=None, http=None, **kw):
        """Sends a request to `route` (a path of openapi.yaml, {id} filled from `id`),
        validates the response against the contract, returns (response, parsed body)."""
        path = route.replace("{id}", urllib.parse.quote(id, safe="")) if id is not None else route
        if query:
            path += "?" + urllib.parse.urlencode(query)
        resp = (http or self.http).request(method, path, body=body, **kw)
        if expect is not None:
            expected = expect if isinstance(expect, (tuple, list, set)) else (expect,)
            self.assertIn(resp.status, expected, "%s %s: %r" % (method, path, resp))
        doc = CONTRACT.check(resp, route, method)
        return resp, doc

    def assert_problem(self, resp, doc, status, kind, pointer=None):
        self.assertEqual(resp.status, status, repr(resp))
        self.assertEqual(resp.media_type, "application/problem+json", repr(resp))
        self.assertEqual(doc["type"], PROBLEM + kind, repr(resp))
        if pointer is not None:
            pointers = [e["pointer"] for e in doc.get("errors", [])]
            self.assertIn(pointer, pointers, repr(resp))

    def assert_healthy(self, after=""):
        resp, doc = self.call("GET", "/healthz", expect=200)
        self.assertEqual(doc, {"status": "ok"}, after)

    def upload(self, doc, expect=201, **kw):
        if expect == 201 and isinstance(doc, dict):
            self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("SceneDocument"), doc), [])
        resp, summary = self.call("POST", "/v1/scenes", body=doc, expect=expect, **kw)
        if resp.status == 201:
            self.assertEqual(resp.header("Location"), "/v1/scenes/" + summary["id"])
        return summary

    def submit(self, scene_id, request, wait=None, expect=(200, 202), cleanup=True):
        body = dict(request, scene_id=scene_id)
        if expect in (200, 202, (200, 202)):
            self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("PlanCreateRequest"), body), [])
        query = {"wait": wait} if wait is not None else None
        resp, plan = self.call("POST", "/v1/plans", query=query, body=body, expect=expect)
        if resp.status == 202:
            self.assertEqual(resp.header("Location"), "/v1/plans/" + plan["id"])
        if resp.status in (200, 202):
            self.assertEqual(plan["scene_id"], scene_id)
            self.assertNotIn("scene_id", plan["request"])
            if cleanup:
                self.addCleanup(self.cancel_quietly, plan["id"])
        return resp, plan

    def cancel_quietly(self, plan_id):
        """Cleanup: a plan a test left running must not hold a worker for the next tests."""
        try:
            resp = self.http.request("GET", "/v1/plans/" + plan_id)
            if resp.status == 200 and resp.json()["status"] in ("queued", "running"):
                self.http.request("DELETE", "/v1/plans/" + plan_id)
                deadline = time.monotonic() + 15
                while time.monotonic() < deadline:
                    resp = self.http.request("GET", "/v1/plans/" + plan_id)
                    if resp.status != 200 or resp.json()["status"] in FINISHED:
                        break
                    time.sleep(0.05)
        except Exception:  # the server may be gone (kill tests); nothing to clean then
            pass

    def get_plan(self, plan_id, expect=200):
        return self.call("GET", "/v1/plans/{id}", id=plan_id, expect=expect)[1]

    def listed(self, scene_id, status):
        """{id: status} of the scene's plans that GET /v1/plans lists under `status`."""
        _, page = self.call("GET", "/v1/plans", query={"scene_id": scene_id, "status": status, "limit": 200},
                            expect=200)
        return {p["id"]: p["status"] for p in page["items"]}

    def wait_plan(self, plan_id, until=FINISHED, timeout=60.0, pred=None):
        """Polls until the plan's status is in `until` (and pred(plan) holds); fails at the deadline."""
        deadline = time.monotonic() + timeout
        plan = None
        while time.monotonic() < deadline:
            plan = self.get_plan(plan_id)
            if plan["status"] in until and (pred is None or pred(plan)):
                return plan
            if plan["status"] in FINISHED and plan["status"] not in until:
                self.fail("plan %s ended %s, waiting for %s: %s" % (plan_id, plan["status"], until, plan.get("error")))
            time.sleep(0.05)
        self.fail("plan %s not %s within %.0f s; last: %s" % (plan_id, until, timeout,
                                                              plan and {k: plan[k] for k in ("status", "progress")}))

    def wait_running(self, plan_id, timeout=30.0):
        return self.wait_plan(plan_id, ("running",), timeout, pred=lambda p: p["progress"]["evaluations"] > 0)

    def metrics(self, http=None):
        resp, _ = self.call("GET", "/metrics", expect=200, http=http)
        self.assertEqual(resp.media_type, "text/plain")
        self.assertIn("version=0.0.4", resp.header("Content-Type").replace(" ", ""))
        return parse_metrics(resp.body.decode("utf-8"))

    def workers(self):
        _, samples = self.metrics()
        n = int(metric_sum(samples, "mirsplan_workers"))
        self.assertGreaterEqual(n, 1)
        return n

    def assert_result_document(self, result, request, status="succeeded"):
        self.assertEqual(result["status"], status)
        self.assertEqual(len(result["control_points"]), request["degree"] + 1)
        self.assertEqual(result["control_points"][0], request["start"])
        self.assertEqual(result["control_points"][-1], request["goal"])
        self.assertEqual(len(result["trace"]), request["steps"])
        self.assertLessEqual(result["cost"], result["initial_cost"])
        self.assertAlmostEqual(result["cost_per_step"], result["cost"] / request["steps"], delta=1e-9 * (1 + result["cost"]))
        self.assertAlmostEqual(sum(s["pd"] for s in result["trace"]), result["cost"], delta=1e-6 * (1 + result["cost"]))
        self.assertEqual(result["trace"][0]["u"], 0.0)
        self.assertEqual(result["trace"][-1]["u"], 1.0)
        self.assertLessEqual(result["evaluations"], request["optimizer"]["max_evaluations"])
        self.assertGreater(result["evaluations"], 0)
        self.assertLessEqual(len(result["convergence"]), 256)
        costs = [c["cost"] for c in result["convergence"]]
        self.assertEqual(costs, sorted(costs, reverse=True), "convergence lists improvements")
        if costs:
            self.assertAlmostEqual(costs[-1], result["cost"], delta=1e-9 * (1 + result["cost"]))


# ======================================================================= main


class ServiceTest(ServerTestCase):
    """Every route on one server (2 workers, auth off); runs against MIRSPLAN_BASE_URL too."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        with open(abdomen_scene_path(), "rb") as f:
            cls.abdomen_bytes = f.read()
        cls.abdomen_doc = strict_json(cls.abdomen_bytes)
        resp = cls.http.request("POST", "/v1/scenes", body=cls.abdomen_bytes)
        if resp.status != 201:
            raise AssertionError("uploading the real abdomen: %r" % resp)
        cls.abdomen_resp = resp
        cls.abdomen = resp.json()
        cls.abdomen_id = cls.abdomen["id"]

    # ----------------------------------------------------------- operations

    def test_healthz_and_readyz(self):
        resp, doc = self.call("GET", "/healthz", expect=200)
        self.assertEqual(doc, {"status": "ok"})
        resp, doc = self.call("GET", "/readyz", expect=200)
        self.assertEqual(doc, {"status": "ready"})

    def test_openapi_yaml_is_served_as_the_file(self):
        resp, _ = self.call("GET", "/openapi.yaml", expect=200)
        self.assertEqual(resp.media_type, "application/yaml")
        self.assertTrue(resp.body == CONTRACT.raw,
                        "GET /openapi.yaml (%d bytes) differs from api/openapi.yaml (%d bytes); "
                        "was the server built from this file?" % (len(resp.body), len(CONTRACT.raw)))

    def test_openapi_describes_every_route_of_the_contract(self):
        expected = {
            "/v1/scenes": {"get", "post"},
            "/v1/scenes:import": {"post"},
            "/v1/scenes/{id}": {"get", "delete"},
            "/v1/scenes/{id}/geometry": {"get"},
            "/v1/scenes/{id}/evaluate": {"post"},
            "/v1/scenes/{id}/fidelity": {"post"},
            "/v1/scenes/{id}/sources": {"get"},
            "/v1/plans": {"get", "post"},
            "/v1/plans/{id}": {"get", "delete"},
            "/v1/plans/{id}/events": {"get"},
            "/v1/plans/{id}/export": {"get"},
            "/v1/port-searches": {"get", "post"},
            "/v1/port-searches/{id}": {"get", "delete"},
            "/v1/port-searches/{id}/events": {"get"},
            "/healthz": {"get"},
            "/readyz": {"get"},
            "/metrics": {"get"},
            "/openapi.yaml": {"get"},
        }
        paths = CONTRACT.doc["paths"]
        self.assertEqual(set(paths), set(expected))
        for route, methods in expected.items():
            self.assertEqual({m for m in paths[route] if m != "parameters"}, methods, route)
        self.assertEqual(CONTRACT.doc["openapi"], "3.1.0")
        for name in ("SceneDocument", "SceneSummary", "PlanRequest", "PlanCreateRequest", "Plan", "PlanList",
                     "SceneList", "EvaluateRequest", "EvaluateAnswer", "Result", "Problem", "Progress",
                     "ImportManifest", "SceneImportAnswer", "SceneGeometry", "FidelityRequest", "FidelityReport",
                     "SourceSurfaces"):
            self.assertIn(name, CONTRACT.doc["components"]["schemas"])

    def test_request_id_is_echoed_or_generated(self):
        resp, _ = self.call("GET", "/healthz", headers={"X-Request-Id": "client-id_1.2"}, expect=200)
        self.assertEqual(resp.header("X-Request-Id"), "client-id_1.2")
        long_id = "a" * 128
        resp, _ = self.call("GET", "/v1/scenes", headers={"X-Request-Id": long_id}, expect=200)
        self.assertEqual(resp.header("X-Request-Id"), long_id)
        first, _ = self.call("GET", "/healthz", expect=200)
        second, _ = self.call("GET", "/healthz", expect=200)
        self.assertNotEqual(first.header("X-Request-Id"), second.header("X-Request-Id"))
        for bad in ("has space", "b" * 129, "semi;colon"):
            resp, _ = self.call("GET", "/healthz", headers={"X-Request-Id": bad}, expect=200)
            self.assertNotEqual(resp.header("X-Request-Id"), bad)
        # Problems carry it too, in the body as well (checked by the contract).
        resp, doc = self.call("GET", "/v1/scenes/{id}", id="sc_" + "0" * 32,
                              headers={"X-Request-Id": "lookup-42"}, expect=404)
        self.assertEqual(resp.header("X-Request-Id"), "lookup-42")
        self.assertEqual(doc["request_id"], "lookup-42")

    def test_auth_off_needs_no_token(self):
        if BASE_TOKEN:
            self.skipTest("the server at MIRSPLAN_BASE_URL has authentication on")
        self.call("GET", "/v1/scenes", expect=200, auth=False)
        self.call("GET", "/v1/scenes/{id}", id=self.abdomen_id, expect=200, auth=False)
        # A token that no file lists is simply ignored when authentication is off.
        self.call("GET", "/v1/plans", headers={"Authorization": "Bearer whatever"}, expect=200, auth=False)

    def test_unparsable_requests_and_unknown_methods_leave_metrics_well_formed(self):
        # A method is a label value: made-up ones are "other", and a request
        # httplib could not parse neither breaks the exposition format nor
        # counts the time since the server started (found by tests/soak).
        for raw in (b'GE"T /v1/plans HTTP/1.1\r\nHost: x\r\n\r\n',
                    b"SOAK123 /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n\r\n"):
            with socket.create_connection((self.http.host, self.http.port), timeout=30) as sock:
                sock.sendall(raw)
                answer = sock.recv(65536)
            self.assertRegex(answer, rb"^HTTP/1\.1 4[0-9][0-9] ", raw)
        _, samples = self.metrics()  # raises on a line that is not a sample
        methods = {l["method"] for n, l, _ in samples if n == "mirsplan_http_requests_total"}
        self.assertLessEqual(methods, {"GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS", "other"})
        self.assertIn("other", methods)
        # Not a timing: the bug counted hours for each such request.
        self.assertLess(metric_sum(samples, "mirsplan_http_request_duration_seconds_sum", route="unmatched"), 600)

    def test_metrics_families_and_counters_move(self):
        types, samples = self.metrics()
        expected = {
            "mirsplan_http_requests_total": "counter",
            "mirsplan_http_request_duration_seconds": "histogram",
            "mirsplan_plans": "gauge",
            "mirsplan_queue_depth": "gauge",
            "mirsplan_workers": "gauge",
            "mirsplan_workers_busy": "gauge",
            "mirsplan_cost_evaluations_total": "counter",
            "mirsplan_http_threads": "gauge",
            "mirsplan_http_connections": "gauge",
            "mirsplan_http_idle_connections_closed_total": "counter",
        }
        for family, kind in expected.items():
            self.assertEqual(types.get(family), kind, "# TYPE %s %s" % (family, kind))
        names = {n for n, _, _ in samples}
        for n in ("mirsplan_queue_depth", "mirsplan_workers", "mirsplan_workers_busy", "mirsplan_cost_evaluations_total"):
            self.assertIn(n, names)
        for suffix in ("_bucket", "_sum", "_count"):
            self.assertIn("mirsplan_http_request_duration_seconds" + suffix, names)
        for n, labels, v in samples:
            if n == "mirsplan_http_requests_total":
                self.assertEqual(set(labels), {"route", "method", "status"}, labels)
                self.assertRegex(labels["status"], r"^[1-5][0-9][0-9]$")
            elif n == "mirsplan_http_request_duration_seconds_bucket":
                self.assertEqual(set(labels), {"route", "le"}, labels)
            elif n.startswith("mirsplan_http_request_duration_seconds_"):
                self.assertEqual(set(labels), {"route"}, labels)
            elif n == "mirsplan_plans":
                self.assertEqual(set(labels), {"kind", "status"})
                self.assertIn(labels["kind"], ("plan", "port_search"))
                self.assertIn(labels["status"], ("queued", "running", "succeeded", "failed", "cancelled"))
        # Histograms: cumulative buckets, +Inf equals _count.
        routes = {l["route"] for n, l, _ in samples if n == "mirsplan_http_request_duration_seconds_count"}
        self.assertIn("/v1/scenes", routes)
        for route in routes:
            buckets = sorted(((float(l["le"]), v) for n, l, v in samples
                              if n == "mirsplan_http_request_duration_seconds_bucket" and l["route"] == route))
            self.assertEqual(buckets[-1][0], math.inf, route)
            self.assertEqual([v for _, v in buckets], sorted(v for _, v in buckets), route)
            self.assertEqual(buckets[-1][1], metric_sum(samples, "mirsplan_http_request_duration_seconds_count", route=route))
        if self.server is not None:
            self.assertEqual(metric_sum(samples, "mirsplan_workers"), 2)

        before_total = metric_sum(samples, "mirsplan_http_requests_total")
        before_health = metric_sum(samples, "mirsplan_http_requests_total", route="/healthz", method="GET", status="200")
        before_evals = metric_sum(samples, "mirsplan_cost_evaluations_total")
        for _ in range(3):
            self.call("GET", "/healthz", expect=200)
        self.call("GET", "/v1/plans/{id}", id="pl_" + "f" * 32, expect=404)
        _, plan = self.submit(self.abdomen_id, small_request(), wait=30, expect=200)
        self.assertEqual(plan["status"], "succeeded")
        _, samples = self.metrics()
        self.assertGreaterEqual(metric_sum(samples, "mirsplan_http_requests_total"), before_total + 5)
        self.assertGreaterEqual(
            metric_sum(samples, "mirsplan_http_requests_total", route="/healthz", method="GET", status="200"),
            before_health + 3)
        self.assertGreaterEqual(
            metric_sum(samples, "mirsplan_http_requests_total", route="/v1/plans/{id}", method="GET", status="404"), 1)
        evals = metric_sum(samples, "mirsplan_cost_evaluations_total")
        self.assertGreater(evals, 0)
        self.assertGreaterEqual(evals, before_evals + plan["result"]["evaluations"])
        self.assertGreaterEqual(metric_sum(samples, "mirsplan_plans", kind="plan", status="succeeded"), 1)
        # Every kind and status is a sample, counted or not: ten in all.
        kinds = {(l["kind"], l["status"]) for n, l, _ in samples if n == "mirsplan_plans"}
        self.assertEqual(len(kinds), 10)

    # ---------------------------------------------------------------- scenes

    def test_scene_upload_summary_of_the_real_abdomen(self):
        resp = self.abdomen_resp
        summary = CONTRACT.check(resp, "/v1/scenes", "POST")
        self.assertEqual(resp.status, 201)
        self.assertEqual(resp.header("Location"), "/v1/scenes/" + summary["id"])
        self.assertRegex(summary["id"], r"^sc_[0-9a-f]{32}$")
        self.assertEqual(len(summary["objects"]), 11)
        self.assertEqual(summary["parts"], 59)
        self.assertEqual(summary["points"], 32401)
        self.assertEqual(summary["name"], self.abdomen_doc.get("name", ""))
        all_points = []
        for o, s in zip(self.abdomen_doc["objects"], summary["objects"]):
            parts = o["parts"] if "parts" in o else [{"points": o["points"]}]
            pts = [p for part in parts for p in part["points"]]
            all_points += pts
            self.assertEqual(s["name"], o["name"])
            self.assertEqual(s["stiffness"], o["stiffness"])
            self.assertEqual(s["max_penetration"], o.get("max_penetration"))
            self.assertEqual(s["parts"], len(parts))
            self.assertEqual(s["points"], len(pts))
            self.assertGreaterEqual(s["hull_vertices"], 4 * len(parts))
            self.assertLessEqual(s["hull_vertices"], len(pts))
            self.assertEqual(s["bounds"], bounds_of(pts))
        self.assertEqual(sum(s["parts"] for s in summary["objects"]), 59)
        self.assertEqual(summary["bounds"], bounds_of(all_points))
        # GET gives the same summary.
        _, again = self.call("GET", "/v1/scenes/{id}", id=self.abdomen_id, expect=200)
        self.assertEqual(again, summary)
        self.assertNotIn("document", again)

    def test_scene_include_points_round_trip(self):
        _, full = self.call("GET", "/v1/scenes/{id}", id=self.abdomen_id, query={"include": "points"}, expect=200)
        self.assertIn("document", full)
        self.assertEqual(full["document"]["objects"], scene_objects_as_parts(self.abdomen_doc))
        self.assertEqual(full["document"].get("name"), self.abdomen_doc.get("name"))
        self.assertEqual({k: v for k, v in full.items() if k != "document"}, self.abdomen)

    def test_scene_shorthand_no_name_and_charset(self):
        doc = tiny_scene()
        summary = self.upload(dumps(doc), content_type="application/json; charset=utf-8")
        self.assertEqual(summary["name"], "")
        self.assertEqual([o["parts"] for o in summary["objects"]], [1, 1])
        self.assertEqual(summary["points"], 16)
        self.assertEqual(summary["objects"][1]["max_penetration"], None)
        self.assertEqual(summary["objects"][0]["hull_vertices"], 8)
        _, full = self.call("GET", "/v1/scenes/{id}", id=summary["id"], query={"include": "points"}, expect=200)
        self.assertEqual(full["document"], {"objects": scene_objects_as_parts(doc)})
        # The created time is fresh and in the contract's format (checked by the schema).
        self.assertTrue(summary["created_at"].endswith("Z"))

    def test_scene_list_pagination(self):
        created = [self.upload(tiny_scene("page-%d" % i))["id"] for i in range(5)]
        _, first = self.call("GET", "/v1/scenes", query={"limit": 2}, expect=200)
        self.assertEqual(len(first["items"]), 2)
        self.assertIsNotNone(first["next_page_token"])
        seen, pages, token = [], 0, None
        while True:
            query = {"limit": 2}
            if token is not None:
                query["page_token"] = token
            _, page = self.call("GET", "/v1/scenes", query=query, expect=200)
            pages += 1
            self.assertLessEqual(len(page["items"]), 2)
            seen += [s["id"] for s in page["items"]]
            token = page["next_page_token"]
            if token is None:
                break
            self.assertEqual(len(page["items"]), 2, "only the last page may be short")
            self.assertLess(pages, 200, "pagination does not end")
        self.assertEqual(len(seen), len(set(seen)), "a scene listed twice")
        self.assertIn(self.abdomen_id, seen)
        newest_first = list(reversed(created))
        self.assertEqual([i for i in seen if i in created], newest_first)
        # The default page holds up to 50, the same order.
        _, default = self.call("GET", "/v1/scenes", expect=200)
        ids = [s["id"] for s in default["items"]]
        self.assertLessEqual(len(ids), 50)
        self.assertEqual(ids, seen[: len(ids)])

    def test_scene_list_bad_query_is_400(self):
        for query in ({"limit": 0}, {"limit": 201}, {"limit": "ten"}, {"limit": -1}, {"limit": 2.5},
                      {"page_token": "not-a-token"}):
            with self.subTest(query=query):
                resp, doc = self.call("GET", "/v1/scenes", query=query, expect=400)
                self.assert_problem(resp, doc, 400, "bad-request")
        self.call("GET", "/v1/scenes", query={"limit": 200}, expect=200)
        self.call("GET", "/v1/scenes", query={"limit": 1}, expect=200)

    def test_scene_unknown_id_is_404(self):
        for sid in ("sc_" + "0" * 32, "nope", "pl_" + "0" * 32):
            with self.subTest(id=sid):
                resp, doc = self.call("GET", "/v1/scenes/{id}", id=sid, expect=404)
                self.assert_problem(resp, doc, 404, "not-found")
                resp, doc = self.call("DELETE", "/v1/scenes/{id}", id=sid, expect=404)
                self.assert_problem(resp, doc, 404, "not-found")
                resp, doc = self.call("POST", "/v1/scenes/{id}/evaluate", id=sid,
                                      body={"entry_point": [0, 0, 0], "tips": [[1, 1, 1]]}, expect=404)
                self.assert_problem(resp, doc, 404, "not-found")

    def test_scene_delete_is_204_then_404(self):
        sid = self.upload(tiny_scene("short-lived"))["id"]
        resp, _ = self.call("DELETE", "/v1/scenes/{id}", id=sid, expect=204)
        self.assertEqual(resp.body, b"")
        self.call("GET", "/v1/scenes/{id}", id=sid, expect=404)
        self.call("DELETE", "/v1/scenes/{id}", id=sid, expect=404)
        _, listing = self.call("GET", "/v1/scenes", query={"limit": 200}, expect=200)
        self.assertNotIn(sid, [s["id"] for s in listing["items"]])

    # -------------------------------------------------------------- evaluate

    def test_evaluate_straight_line_on_the_real_abdomen(self):
        req = cholecystectomy()
        body = {"entry_point": req["entry_point"], "control_points": [req["start"], req["goal"]],
                "steps": req["steps"], "probe": req["probe"]}
        self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("EvaluateRequest"), body), [])
        _, answer = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id, body=body, expect=200)
        self.assertGreater(answer["cost"], 0)
        self.assertEqual(len(answer["trace"]), 100)
        self.assertAlmostEqual(answer["cost_per_step"], answer["cost"] / 100, delta=1e-9 * answer["cost"])
        self.assertAlmostEqual(sum(s["pd"] for s in answer["trace"]), answer["cost"], delta=1e-6 * answer["cost"])
        names = {o["name"] for o in self.abdomen_doc["objects"]}
        self.assertEqual(set(answer["max_penetration_by_object"]), names)
        self.assertEqual(answer["trace"][0]["u"], 0.0)
        self.assertEqual(answer["trace"][-1]["u"], 1.0)
        for a, b in zip(answer["trace"][0]["tip"], req["start"]):
            self.assertAlmostEqual(a, b, places=9)
        for a, b in zip(answer["trace"][-1]["tip"], req["goal"]):
            self.assertAlmostEqual(a, b, places=9)
        # A sample lists only the objects it penetrates; an absent one is at 0, so
        # the listed ones alone add up to the pose's weighted pd.
        stiffness = {o["name"]: o["stiffness"] for o in self.abdomen_doc["objects"]}
        for s in answer["trace"]:
            self.assertLessEqual(set(s["pd_by_object"]), names)
            self.assertTrue(all(depth > 0 for depth in s["pd_by_object"].values()), s)
            self.assertAlmostEqual(sum(stiffness[n] * d for n, d in s["pd_by_object"].items()), s["pd"],
                                   delta=1e-9 * max(1.0, s["pd"]))
        self.assertTrue(any(s["pd_by_object"] for s in answer["trace"]))
        self.assertTrue(any(len(s["pd_by_object"]) < len(names) for s in answer["trace"]))
        for name, depth in answer["max_penetration_by_object"].items():
            self.assertEqual(depth, max(s["pd_by_object"].get(name, 0.0) for s in answer["trace"]))
        # The same curve evaluated twice gives the same numbers.
        _, again = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id, body=body, expect=200)
        self.assertEqual(again, answer)

    def test_evaluate_without_trace_has_the_totals_only(self):
        req = cholecystectomy()
        body = {"entry_point": req["entry_point"], "control_points": [req["start"], req["goal"]],
                "steps": req["steps"], "probe": req["probe"]}
        _, full = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id, body=body, expect=200)
        body["trace"] = False
        self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("EvaluateRequest"), body), [])
        resp, totals = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id, body=body, expect=200)
        self.assertEqual(set(totals), {"cost", "cost_per_step", "feasible", "max_penetration_by_object"})
        self.assertNotIn(b'"trace"', resp.body)
        for key, value in totals.items():
            self.assertEqual(value, full[key], key)  # the same evaluation, bit for bit
        body["trace"] = True
        _, again = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id, body=body, expect=200)
        self.assertEqual(again, full)

    def test_evaluate_tips(self):
        req = cholecystectomy()
        tips = [req["start"], [(a + b) / 2 for a, b in zip(req["start"], req["goal"])], req["goal"]]
        _, answer = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id,
                              body={"entry_point": req["entry_point"], "tips": tips, "engine": "ccd-mpr"}, expect=200)
        self.assertEqual(len(answer["trace"]), 3)
        for sample, tip in zip(answer["trace"], tips):
            self.assertNotIn("u", sample)
            self.assertEqual(sample["tip"], tip)

    def test_evaluate_invalid_requests(self):
        req = cholecystectomy()
        cases = [
            ({"entry_point": req["entry_point"]}, ""),
            ({"entry_point": req["entry_point"], "tips": [req["start"]], "control_points": [req["start"], req["goal"]]}, "/tips"),
            ({"entry_point": req["entry_point"], "control_points": [req["start"]]}, "/control_points"),
            ({"entry_point": req["entry_point"], "tips": [req["start"]], "steps": 4}, "/steps"),
            ({"entry_point": [1, 2], "tips": [req["start"]]}, "/entry_point"),
            ({"entry_point": req["entry_point"], "tips": [req["start"]], "probe": {"shape": "cylinder", "sides": 6}}, "/probe/sides"),
            ({"entry_point": req["entry_point"], "tips": [req["start"]], "engine": "reference", "probe": {"shape": "capsule"}}, "/engine"),
            ({"entry_point": req["entry_point"], "tips": [req["start"]], "extra": True}, "/extra"),
            ({"entry_point": req["entry_point"], "tips": [req["start"]], "trace": "false"}, "/trace"),
            ({"entry_point": req["entry_point"], "tips": [req["start"]], "trace": 0}, "/trace"),
        ]
        for body, pointer in cases:
            with self.subTest(body=body):
                self.assertNotEqual(CONTRACT.schema_errors(CONTRACT.component_schema("EvaluateRequest"), body), [],
                                    "openapi.yaml should reject this body too")
                resp, doc = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id, body=body, expect=422)
                self.assert_problem(resp, doc, 422, "validation", pointer)

    # ----------------------------------------------------------------- plans

    def test_plan_wait_returns_the_finished_plan(self):
        request = small_request(steps=40, max_evaluations=300)
        resp, plan = self.submit(self.abdomen_id, request, wait=30, expect=200)
        self.assertEqual(plan["status"], "succeeded")
        self.assertRegex(plan["id"], r"^pl_[0-9a-f]{32}$")
        self.assertIsNone(plan["error"])
        self.assertIsNotNone(plan["started_at"])
        self.assertIsNotNone(plan["finished_at"])
        self.assertLessEqual(plan["created_at"], plan["started_at"])
        self.assertLessEqual(plan["started_at"], plan["finished_at"])
        self.assertEqual(plan["request"]["steps"], 40)
        self.assertEqual(plan["request"]["optimizer"]["max_evaluations"], 300)
        self.assert_result_document(plan["result"], plan["request"])
        self.assertEqual(plan["progress"]["evaluations"], plan["result"]["evaluations"])
        self.assertEqual(plan["progress"]["best_cost"], plan["result"]["cost"])
        # GET returns the same finished plan.
        self.assertEqual(self.get_plan(plan["id"]), plan)

    def test_plan_request_as_run_has_every_default(self):
        req = cholecystectomy()
        minimal = {k: req[k] for k in ("entry_point", "start", "goal")}
        _, plan = self.submit(self.abdomen_id, minimal, wait=60, expect=200)
        self.assertEqual(plan["status"], "succeeded")
        run = plan["request"]
        self.assertEqual(run["degree"], 5)
        self.assertEqual(run["steps"], 100)
        self.assertEqual(run["probe"], {"shape": "prism", "sides": 10, "radius": 2.5})
        self.assertEqual(run["optimizer"], {"method": "multistart", "initial": "random", "seed": 1,
                                            "max_evaluations": 5000, "restarts": 5, "tolerance": 0.01})
        self.assertEqual(run["engine"], "exact")
        b = self.abdomen["bounds"]
        for k in range(3):
            self.assertAlmostEqual(run["bounding_box"]["min"][k], b["min"][k] - 10.0, places=9)
            self.assertAlmostEqual(run["bounding_box"]["max"][k], b["max"][k] + 10.0, places=9)
        self.assert_result_document(plan["result"], run)

    def test_plan_with_optional_terms_reports_g_and_the_objective(self):
        request = small_request(steps=25, max_evaluations=300, safety_margin=3.0, length_weight=0.1)
        _, plan = self.submit(self.abdomen_id, request, wait=60, expect=200)
        self.assertEqual(plan["status"], "succeeded")
        self.assertEqual(plan["request"]["safety_margin"], 3.0)
        self.assertEqual(plan["request"]["length_weight"], 0.1)
        result = plan["result"]
        objective = result["objective"]
        self.assertEqual(objective["safety_margin"], 3.0)
        self.assertEqual(objective["length_weight"], 0.1)
        self.assertLessEqual(objective["value"], objective["initial_value"])
        # cost stays G: the sum of the trace; J adds the margin term and 0.1 x the length.
        self.assertAlmostEqual(sum(s["pd"] for s in result["trace"]), result["cost"], delta=1e-6 * (1 + result["cost"]))
        self.assertGreaterEqual(objective["value"], result["cost"] + 0.1 * objective["path_length"] - 1e-9)
        tips = [s["tip"] for s in result["trace"]]
        length = sum(math.dist(a, b) for a, b in zip(tips, tips[1:]))
        self.assertAlmostEqual(objective["path_length"], length, delta=1e-9 * length)
        # Without the terms there is no objective block.
        _, plain = self.submit(self.abdomen_id, small_request(steps=25, max_evaluations=100), wait=60, expect=200)
        self.assertNotIn("objective", plain["result"])
        self.assertNotIn("safety_margin", plain["request"])

    def test_plan_same_seed_same_result(self):
        request = small_request(steps=25, max_evaluations=150)
        request["optimizer"]["seed"] = 7
        _, a = self.submit(self.abdomen_id, request, wait=30, expect=200)
        _, b = self.submit(self.abdomen_id, request, wait=30, expect=200)
        self.assertNotEqual(a["id"], b["id"])
        for key in ("control_points", "cost", "initial_cost", "evaluations", "trace"):
            self.assertEqual(a["result"][key], b["result"][key], key)

    def test_plan_accepted_202_then_polled(self):
        resp, plan = self.submit(self.abdomen_id, small_request(steps=30, max_evaluations=400))
        self.assertEqual(resp.status, 202)
        self.assertIn(plan["status"], ("queued", "running", "succeeded"))
        done = self.wait_plan(plan["id"], ("succeeded",), timeout=60)
        self.assert_result_document(done["result"], done["request"])
        self.assertEqual(done["created_at"], plan["created_at"])

    def test_plan_wait_zero_and_bad_wait(self):
        resp, plan = self.submit(self.abdomen_id, small_request(), wait=0)
        self.assertIn(resp.status, (200, 202))
        self.wait_plan(plan["id"], ("succeeded",))
        resp, plan = self.submit(self.abdomen_id, small_request(), wait=2.5)
        self.assertIn(resp.status, (200, 202))
        for wait in ("-1", "soon", "nan"):
            with self.subTest(wait=wait):
                resp, doc = self.call("POST", "/v1/plans", query={"wait": wait},
                                      body=dict(small_request(), scene_id=self.abdomen_id), expect=400)
                self.assert_problem(resp, doc, 400, "bad-request")

    def test_plan_invalid_requests_are_422_with_pointers(self):
        good = small_request()
        cases = [
            (dict(good, scene_id="sc_" + "0" * 32), "/scene_id", False),
            (good, "/scene_id", True),
            (dict(good, scene_id=42), "/scene_id", True),
            (dict(good, scene_id=self.abdomen_id, degre=5), "/degre", True),
            (dict(good, scene_id=self.abdomen_id, steps=1), "/steps", True),
            (dict(good, scene_id=self.abdomen_id, degree=16), "/degree", True),
            (dict(good, scene_id=self.abdomen_id, steps="100"), "/steps", True),
            (dict(good, scene_id=self.abdomen_id, start=[1000.0, 0.0, 0.0]), "/start", False),
            (dict(good, scene_id=self.abdomen_id, engine="fast"), "/engine", True),
            (dict(good, scene_id=self.abdomen_id, probe={"shape": "capsule", "sides": 4}), "/probe/sides", True),
            (dict(good, scene_id=self.abdomen_id, optimizer={"seed": -1}), "/optimizer/seed", True),
            (dict(good, scene_id=self.abdomen_id, optimizer={"method": "simulated-annealing"}), "/optimizer/method", True),
            (dict(good, scene_id=self.abdomen_id, optimizer={"max_evaluations": 0}), "/optimizer/max_evaluations", True),
            (dict(good, scene_id=self.abdomen_id, bounding_box={"min": [0, 0, 0]}), "/bounding_box/max", True),
            (dict(good, scene_id=self.abdomen_id, safety_margin=-1), "/safety_margin", True),
            (dict(good, scene_id=self.abdomen_id, length_weight="0.5"), "/length_weight", True),
            ({"scene_id": self.abdomen_id}, "/entry_point", True),
        ]
        for body, pointer, schema_rejects in cases:
            with self.subTest(pointer=pointer, body={k: v for k, v in body.items() if k not in good or v != good[k]}):
                if schema_rejects:
                    self.assertNotEqual(CONTRACT.schema_errors(CONTRACT.component_schema("PlanCreateRequest"), body), [],
                                        "openapi.yaml should reject this body too")
                resp, doc = self.call("POST", "/v1/plans", body=body, expect=422)
                self.assert_problem(resp, doc, 422, "validation", pointer)
        # Every error is reported, not just the first.
        body = dict(good, scene_id=self.abdomen_id, degre=5, steps=1)
        resp, doc = self.call("POST", "/v1/plans", body=body, expect=422)
        self.assertEqual({"/degre", "/steps"}, {e["pointer"] for e in doc["errors"]} & {"/degre", "/steps"})

    def test_plan_warm_replan_from_the_last_result(self):
        request = small_request(steps=30, max_evaluations=300)
        _, first = self.submit(self.abdomen_id, request, wait=60, expect=200)
        self.assertEqual(first["status"], "succeeded")
        # The goal moves 5 mm; the client re-plans from its last curve, ending at the new goal.
        goal = [first["request"]["goal"][0] + 3.0, first["request"]["goal"][1] - 4.0, first["request"]["goal"][2]]
        points = first["result"]["control_points"][:-1] + [goal]
        warm = dict(request, goal=goal)
        warm["optimizer"] = dict(request["optimizer"], initial={"control_points": points})
        _, second = self.submit(self.abdomen_id, warm, wait=60, expect=200)
        self.assertEqual(second["status"], "succeeded")
        self.assertEqual(second["request"]["optimizer"]["initial"], {"control_points": points})
        self.assert_result_document(second["result"], second["request"])
        # It starts at the given curve: its initial cost is what evaluate says of it.
        body = {"entry_point": request["entry_point"], "control_points": points, "steps": 30,
                "probe": request["probe"]}
        _, given = self.call("POST", "/v1/scenes/{id}/evaluate", id=self.abdomen_id, body=body, expect=200)
        self.assertAlmostEqual(second["result"]["initial_cost"], given["cost"], delta=1e-9 * (1 + given["cost"]))
        self.assertLessEqual(second["result"]["cost"], given["cost"])

    def test_plan_warm_start_errors_are_422_with_pointers(self):
        good = small_request()
        points = [good["start"], [-40, 300, 120], [-50, 310, 110], [-60, 320, 100], [-70, 330, 90], good["goal"]]
        pointer = "/optimizer/initial/control_points"

        def warm(initial, **fields):
            return dict(good, scene_id=self.abdomen_id, optimizer={"initial": initial}, **fields)

        cases = [
            (warm({"control_points": points[:5]}), pointer, False),
            (warm({"control_points": points}, degree=4), pointer, False),
            (warm({"control_points": [[0, 0, 0]] + points[1:]}), pointer + "/0", False),
            (warm({"control_points": points[:5] + [[0, 0, 0]]}), pointer + "/5", False),
            (warm({"control_points": points[:2] + [[1000, 300, 100]] + points[3:]}), pointer + "/2", False),
            (warm({"control_points": points[:3] + [[1, 2]] + points[4:]}), pointer + "/3", True),
            (warm({"control_points": "previous"}), pointer, True),
            (warm({"points": points}), "/optimizer/initial/points", True),
            (warm(7), "/optimizer/initial", True),
        ]
        # The good body is accepted by the contract, so each case differs only in its fault.
        self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("PlanCreateRequest"),
                                                warm({"control_points": points})), [])
        for body, where, schema_rejects in cases:
            with self.subTest(pointer=where, optimizer=body["optimizer"]):
                if schema_rejects:
                    self.assertNotEqual(CONTRACT.schema_errors(CONTRACT.component_schema("PlanCreateRequest"), body), [],
                                        "openapi.yaml should reject this body too")
                resp, doc = self.call("POST", "/v1/plans", body=body, expect=422)
                self.assert_problem(resp, doc, 422, "validation", where)

    def test_plan_list_filters_and_pagination(self):
        sid = self.upload(tiny_scene("listed"))["id"]
        ids = [self.submit(sid, tiny_request(), wait=30, expect=200)[1]["id"] for _ in range(3)]
        seen, token, pages = [], None, 0
        while True:
            query = {"scene_id": sid, "limit": 2}
            if token:
                query["page_token"] = token
            _, page = self.call("GET", "/v1/plans", query=query, expect=200)
            pages += 1
            self.assertLessEqual(len(page["items"]), 2)
            for item in page["items"]:
                self.assertNotIn("result", item)
                self.assertEqual(item["scene_id"], sid)
            seen += [p["id"] for p in page["items"]]
            token = page["next_page_token"]
            if token is None:
                break
            self.assertLess(pages, 50)
        self.assertEqual(sorted(seen), sorted(ids))
        self.assertEqual(len(seen), len(set(seen)))
        self.assertEqual(seen, list(reversed(ids)), "newest first")
        _, page = self.call("GET", "/v1/plans", query={"scene_id": sid, "status": "succeeded"}, expect=200)
        self.assertEqual(sorted(p["id"] for p in page["items"]), sorted(ids))
        _, page = self.call("GET", "/v1/plans", query={"scene_id": sid, "status": "running"}, expect=200)
        self.assertEqual(page["items"], [])
        _, page = self.call("GET", "/v1/plans", query={"status": "succeeded", "limit": 200}, expect=200)
        self.assertTrue(all(p["status"] == "succeeded" for p in page["items"]))
        _, page = self.call("GET", "/v1/plans", expect=200)
        self.assertLessEqual(len(page["items"]), 50)
        for query in ({"status": "done"}, {"limit": 0}, {"limit": 201}, {"limit": "x"}, {"page_token": "garbage"}):
            with self.subTest(query=query):
                resp, doc = self.call("GET", "/v1/plans", query=query, expect=400)
                self.assert_problem(resp, doc, 400, "bad-request")

    def test_twenty_plans_at_once_all_succeed(self):
        request = small_request(steps=30, max_evaluations=200)
        body = dumps(dict(request, scene_id=self.abdomen_id))

        def post(_):
            return self.http.request("POST", "/v1/plans", body=body)

        with concurrent.futures.ThreadPoolExecutor(20) as pool:
            responses = list(pool.map(post, range(20)))
        ids = []
        for resp in responses:
            self.assertEqual(resp.status, 202, repr(resp))
            plan = CONTRACT.check(resp, "/v1/plans", "POST")
            ids.append(plan["id"])
            self.addCleanup(self.cancel_quietly, plan["id"])
        self.assertEqual(len(set(ids)), 20)
        busy_max = 0
        deadline = time.monotonic() + 90
        pending = set(ids)
        while pending and time.monotonic() < deadline:
            _, samples = self.metrics()
            busy_max = max(busy_max, metric_sum(samples, "mirsplan_workers_busy"))
            for pid in list(pending):
                if self.get_plan(pid)["status"] in FINISHED:
                    pending.discard(pid)
            time.sleep(0.05)
        self.assertEqual(pending, set(), "plans not finished within 90 s")
        for pid in ids:
            plan = self.get_plan(pid)
            self.assertEqual(plan["status"], "succeeded", plan.get("error"))
            self.assert_result_document(plan["result"], plan["request"])
        if self.server is not None:
            self.assertLessEqual(busy_max, 2)

    def test_cancel_queued_and_running_plans(self):
        n = self.workers()
        running = [self.submit(self.abdomen_id, long_request())[1]["id"] for _ in range(n)]
        for pid in running:
            self.wait_running(pid)
        resp, queued = self.submit(self.abdomen_id, long_request())
        self.assertEqual(queued["status"], "queued")
        self.assertIsNone(queued["started_at"])
        _, samples = self.metrics()
        self.assertGreaterEqual(metric_sum(samples, "mirsplan_queue_depth"), 1)
        self.assertEqual(metric_sum(samples, "mirsplan_workers_busy"), n)
        # The list's status filter reads the live status (issue 13), not the
        # one the plan was stored with.
        listed_running = self.listed(self.abdomen_id, "running")
        self.assertLessEqual(set(running), set(listed_running))
        self.assertEqual(set(listed_running.values()), {"running"})
        listed_queued = self.listed(self.abdomen_id, "queued")
        self.assertIn(queued["id"], listed_queued)
        self.assertFalse(set(running) & set(listed_queued))
        # Its event stream starts with a progress event saying "queued".
        conn, stream = self.http.open_stream("/v1/plans/%s/events" % queued["id"])
        try:
            self.assertEqual(stream.status, 200)
            first, _ = read_sse_one(stream, time.monotonic() + 10)
            self.assertIsNotNone(first, "no event for a queued plan")
            self.assertEqual(first["event"], "progress")
            self.assertEqual(CONTRACT.check_event("progress", first["data"])["status"], "queued")
            # A queued plan is cancelled at once and has no result.
            resp, doc = self.call("DELETE", "/v1/plans/{id}", id=queued["id"], expect=202)
            events, closed = read_sse(stream, time.monotonic() + 10)
        finally:
            conn.close()
        self.assertTrue(closed)
        self.assertEqual(events[-1]["event"], "end")
        self.assertEqual(CONTRACT.check_event("end", events[-1]["data"]), {"id": queued["id"], "status": "cancelled"})
        self.assertEqual(doc["status"], "cancelled")
        self.assertIsNone(doc["result"])
        self.assertIsNone(doc["started_at"])
        self.assertEqual(self.get_plan(queued["id"])["status"], "cancelled")
        # A running one ends cancelled with its best result so far.
        for pid in running:
            resp, doc = self.call("DELETE", "/v1/plans/{id}", id=pid, expect=202)
            self.assertIn(doc["status"], ("running", "cancelled"))
        for pid in running:
            plan = self.wait_plan(pid, ("cancelled",), timeout=10)
            result = plan["result"]
            self.assertIsNotNone(result, "a cancelled running plan keeps its best-so-far result")
            self.assertGreater(result["evaluations"], 0)
            self.assert_result_document(result, plan["request"], status="cancelled")
            self.assertIsNotNone(plan["finished_at"])
        self.assertLessEqual(set(running + [queued["id"]]), set(self.listed(self.abdomen_id, "cancelled")))
        self.assertFalse(set(running) & set(self.listed(self.abdomen_id, "running")))
        # Finished now: DELETE removes it.
        for pid in running + [queued["id"]]:
            self.call("DELETE", "/v1/plans/{id}", id=pid, expect=204)
            self.call("GET", "/v1/plans/{id}", id=pid, expect=404)

    def test_delete_finished_plan_is_204_then_404(self):
        _, plan = self.submit(self.abdomen_id, small_request(), wait=30, expect=200)
        resp, _ = self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=204)
        self.assertEqual(resp.body, b"")
        resp, doc = self.call("GET", "/v1/plans/{id}", id=plan["id"], expect=404)
        self.assert_problem(resp, doc, 404, "not-found")
        self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=404)
        self.call("GET", "/v1/plans/{id}/events", id=plan["id"], expect=404)
        for pid in ("pl_" + "0" * 32, "junk"):
            self.call("GET", "/v1/plans/{id}", id=pid, expect=404)
            self.call("DELETE", "/v1/plans/{id}", id=pid, expect=404)

    def test_events_stream_progress_then_one_end(self):
        _, plan = self.submit(self.abdomen_id, long_request(time_limit_ms=1500))
        conn, resp = self.http.open_stream("/v1/plans/%s/events" % plan["id"])
        try:
            self.assertEqual(resp.status, 200)
            self.assertEqual(resp.getheader("Content-Type", "").split(";")[0].strip(), "text/event-stream")
            self.assertRegex(resp.getheader("X-Request-Id", ""), r"^[A-Za-z0-9._-]{1,128}$")
            started = time.monotonic()
            events, closed = read_sse(resp, time.monotonic() + 30)
        finally:
            conn.close()
        self.assertTrue(closed, "the stream did not close after the end event; got %r" % events[-3:])
        names = [e["event"] for e in events]
        self.assertGreaterEqual(names.count("progress"), 1, names)
        self.assertEqual(names.count("end"), 1, names)
        self.assertEqual(names[-1], "end", names)
        self.assertEqual(set(names), {"progress", "end"}, names)
        last_evals = -1
        for e in events[:-1]:
            data = CONTRACT.check_event("progress", e["data"])
            self.assertGreaterEqual(data["evaluations"], last_evals)
            last_evals = data["evaluations"]
        end = CONTRACT.check_event("end", events[-1]["data"])
        self.assertEqual(end, {"id": plan["id"], "status": "succeeded"})
        # Throttled to about one event per 100 ms.
        duration = events[-1]["at"] - started
        self.assertLessEqual(names.count("progress"), duration / 0.08 + 3, "progress events too frequent")
        self.assertGreaterEqual(last_evals, 2, "progress should report evaluations while running")
        done = self.get_plan(plan["id"])
        self.assertEqual(done["status"], "succeeded")
        self.assertTrue(done["result"]["timed_out"])
        # After the end: only the end event, at once.
        t0 = time.monotonic()
        conn, resp = self.http.open_stream("/v1/plans/%s/events" % plan["id"])
        try:
            self.assertEqual(resp.status, 200)
            events, closed = read_sse(resp, time.monotonic() + 10)
        finally:
            conn.close()
        self.assertTrue(closed)
        self.assertLess(time.monotonic() - t0, 3.0)
        self.assertEqual([e["event"] for e in events], ["end"])
        self.assertEqual(CONTRACT.check_event("end", events[0]["data"]), {"id": plan["id"], "status": "succeeded"})

    def test_events_of_a_cancelled_plan_end_cancelled(self):
        _, plan = self.submit(self.abdomen_id, long_request())
        self.wait_running(plan["id"])
        conn, resp = self.http.open_stream("/v1/plans/%s/events" % plan["id"])
        try:
            self.assertEqual(resp.status, 200)
            events = []
            deadline = time.monotonic() + 20
            # Read the first progress event, then cancel.
            first, _ = read_sse_one(resp, deadline)
            self.assertEqual(first and first["event"], "progress")
            self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=202)
            events, closed = read_sse(resp, deadline)
        finally:
            conn.close()
        self.assertTrue(closed)
        self.assertEqual(events[-1]["event"], "end")
        self.assertEqual(CONTRACT.check_event("end", events[-1]["data"])["status"], "cancelled")
        self.assertEqual([e["event"] for e in events].count("end"), 1)

    def test_a_stream_whose_plan_ends_and_is_deleted_at_once_still_ends(self):
        # Cancel, then DELETE again until the ended plan is gone: that lands
        # inside the stream's 100 ms throttle, so the stream's next read finds
        # no plan. It must still end with one `end` saying how the plan ended.
        for _ in range(3):
            _, plan = self.submit(self.abdomen_id, long_request())
            self.wait_running(plan["id"])
            conn, resp = self.http.open_stream("/v1/plans/%s/events" % plan["id"])
            try:
                self.assertEqual(resp.status, 200)
                deadline = time.monotonic() + 20
                first, _ = read_sse_one(resp, deadline)
                self.assertEqual(first and first["event"], "progress")
                status = None
                while status != 204 and time.monotonic() < deadline:
                    status = self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=(202, 204))[0].status
                self.assertEqual(status, 204)
                events, closed = read_sse(resp, deadline)
            finally:
                conn.close()
            self.assertTrue(closed)
            names = [e["event"] for e in events]
            self.assertEqual(names.count("end"), 1, names)
            self.assertEqual(names[-1], "end", names)
            self.assertEqual(CONTRACT.check_event("end", events[-1]["data"]), {"id": plan["id"], "status": "cancelled"})
            self.call("GET", "/v1/plans/{id}", id=plan["id"], expect=404)

    def test_delete_scene_cancels_its_running_plans_keeps_finished(self):
        scene = self.upload(load_json(EXAMPLE_SCENE))
        sid = scene["id"]
        self.assertEqual(len(scene["objects"]), 10)
        example = load_json(EXAMPLE_REQUEST)
        _, finished = self.submit(sid, small_request(example, steps=30, max_evaluations=200), wait=30, expect=200)
        self.assertEqual(finished["status"], "succeeded")
        _, running = self.submit(sid, long_request(example))
        self.wait_running(running["id"])
        resp, _ = self.call("DELETE", "/v1/scenes/{id}", id=sid, expect=204)
        self.assertEqual(resp.body, b"")
        plan = self.wait_plan(running["id"], ("cancelled",), timeout=10)
        self.assertIsNotNone(plan["result"])
        self.assertGreater(plan["result"]["evaluations"], 0)
        self.assertEqual(plan["result"]["status"], "cancelled")
        self.assertEqual(self.get_plan(finished["id"]), finished)
        self.call("GET", "/v1/scenes/{id}", id=sid, expect=404)
        self.call("POST", "/v1/scenes/{id}/evaluate", id=sid,
                  body={"entry_point": example["entry_point"], "tips": [example["start"]]}, expect=404)
        resp, doc = self.call("POST", "/v1/plans", body=dict(tiny_request(), scene_id=sid), expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/scene_id")

    # ------------------------------------------------------------ bad input

    def test_malformed_bodies_get_4xx_and_the_server_keeps_serving(self):
        pts = json.dumps(cube(0, 0, 0))
        good_obj = '{"name": "a", "stiffness": 1, "points": %s}' % pts
        sid = self.abdomen_id
        plan = small_request()
        plan_text = json.dumps(dict(plan, scene_id=sid))
        garbage = os.urandom(10 * 1024 * 1024)
        cases = [
            # (name, route, body, statuses, kind, pointer)
            ("truncated", "/v1/scenes", b'{"objects": [{"name": "a", "stiffness": 1, "points": [[0,0,0],', (400,), "malformed-json", ""),
            ("empty", "/v1/scenes", b"", (400,), "malformed-json", ""),
            ("not json", "/v1/scenes", b"objects: []", (400,), "malformed-json", ""),
            ("trailing garbage", "/v1/scenes", ('{"objects": [%s]} x' % good_obj).encode(), (400,), "malformed-json", ""),
            ("deep arrays", "/v1/scenes", b"[" * 100000 + b"]" * 100000, (400,), "malformed-json", ""),
            ("deep objects", "/v1/scenes", b'{"a":' * 50000 + b"1" + b"}" * 50000, (400,), "malformed-json", ""),
            ("unclosed deep", "/v1/scenes", b"[" * 1000000, (400,), "malformed-json", ""),
            ("1e400", "/v1/scenes", ('{"objects": [{"name": "a", "stiffness": 1e400, "points": %s}]}' % pts).encode(),
             (422,), "validation", "/objects/0/stiffness"),
            ("-1e400 in a point", "/v1/scenes",
             ('{"objects": [{"name": "a", "stiffness": 1, "points": [[0,0,-1e400], %s}]}' % pts[1:]).encode(),
             (422,), "validation", "/objects/0/points/0/2"),
            ("NaN", "/v1/scenes", ('{"objects": [{"name": "a", "stiffness": NaN, "points": %s}]}' % pts).encode(),
             (400,), "malformed-json", ""),
            ("Infinity", "/v1/scenes", ('{"objects": [{"name": "a", "stiffness": Infinity, "points": %s}]}' % pts).encode(),
             (400,), "malformed-json", ""),
            ("invalid utf-8", "/v1/scenes", b'{"name": "\xff\xfe\xfd", "objects": []}', (400,), "malformed-json", ""),
            ("objects a string", "/v1/scenes", b'{"objects": "liver"}', (422,), "validation", "/objects"),
            ("name a number", "/v1/scenes", ('{"name": 7, "objects": [%s]}' % good_obj).encode(), (422,), "validation", "/name"),
            ("top-level array", "/v1/scenes", b"[1, 2, 3]", (422,), "validation", ""),
            ("stiffness a string", "/v1/scenes", ('{"objects": [{"name": "a", "stiffness": "2", "points": %s}]}' % pts).encode(),
             (422,), "validation", "/objects/0/stiffness"),
            ("unknown field", "/v1/scenes", ('{"objects": [%s], "colour": "red"}' % good_obj).encode(), (422,), "validation", "/colour"),
            ("unknown nested field", "/v1/scenes",
             ('{"objects": [{"name": "a", "stiffness": 1, "colour": "red", "points": %s}]}' % pts).encode(),
             (422,), "validation", "/objects/0/colour"),
            ("three points", "/v1/scenes", b'{"objects": [{"name": "a", "stiffness": 1, "points": [[0,0,0],[1,0,0],[0,1,0]]}]}',
             (422,), "validation", "/objects/0/points"),
            ("coplanar", "/v1/scenes", b'{"objects": [{"name": "a", "stiffness": 1, "points": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]}]}',
             (422,), "validation", "/objects/0/points"),
            ("duplicate names", "/v1/scenes", ('{"objects": [%s, %s]}' % (good_obj, good_obj)).encode(), (422,), "validation", "/objects/1/name"),
            ("duplicate keys", "/v1/scenes", ('{"objects": [%s], "objects": []}' % good_obj).encode(), (400, 422), None, None),
            ("huge name", "/v1/scenes", ('{"name": "%s", "objects": [%s]}' % ("n" * 2000000, good_obj)).encode(), (422,), "validation", "/name"),
            ("10 MB of garbage", "/v1/scenes", garbage, (400, 413), None, None),
            ("plan truncated", "/v1/plans", plan_text[:-7].encode(), (400,), "malformed-json", ""),
            ("plan 1e400", "/v1/plans", plan_text.replace('"steps": 30', '"steps": 1e400').encode(), (422,), "validation", "/steps"),
            ("plan NaN", "/v1/plans", plan_text.replace('"steps": 30', '"steps": NaN').encode(), (400,), "malformed-json", ""),
            ("plan wrong types", "/v1/plans", plan_text.replace('"steps": 30', '"steps": [30]').encode(), (422,), "validation", "/steps"),
            ("plan not an object", "/v1/plans", b'"plan please"', (422,), "validation", ""),
            ("evaluate truncated", "/v1/scenes/{id}/evaluate", b'{"entry_point": [0, 0', (400,), "malformed-json", ""),
            ("evaluate 1e400", "/v1/scenes/{id}/evaluate", b'{"entry_point": [0, 0, 1e400], "tips": [[0, 0, 0]]}',
             (422,), "validation", "/entry_point/2"),
        ]
        self.assertIn('"steps": 30', plan_text)
        for name, route, body, statuses, kind, pointer in cases:
            with self.subTest(case=name):
                resp, doc = self.call("POST", route, id=sid if "{id}" in route else None, body=body, expect=statuses)
                self.assertEqual(resp.media_type, "application/problem+json")
                if kind is not None:
                    self.assert_problem(resp, doc, resp.status, kind, pointer)
                self.assertLess(len(resp.body), 20000, "an error answer should not echo the body")
                if resp.status == 400 and doc["type"] == PROBLEM + "malformed-json":
                    self.assertEqual([e["pointer"] for e in doc["errors"]], [""])
                self.assert_healthy("after " + name)
        self.call("GET", "/v1/scenes/{id}", id=sid, expect=200)

    def test_chunked_request_bodies(self):
        resp = self.http.request_chunked("POST", "/v1/scenes", dumps(tiny_scene("chunked")), chunk_size=100)
        self.assertEqual(resp.status, 201, repr(resp))
        summary = CONTRACT.check(resp, "/v1/scenes", "POST")
        self.assertEqual(summary["name"], "chunked")
        resp = self.http.request_chunked("POST", "/v1/scenes", b'{"objects": [', chunk_size=5)
        self.assertEqual(resp.status, 400, repr(resp))
        self.assertEqual(CONTRACT.check(resp, "/v1/scenes", "POST")["type"], PROBLEM + "malformed-json")
        self.assert_healthy()

    def test_keep_alive_connection_serves_many_requests(self):
        send, close = self.http.keep_alive()
        try:
            plan = dumps(dict(tiny_request(), scene_id=self.abdomen_id, steps=1))
            for method, route, path, body, status in (
                ("GET", "/healthz", "/healthz", None, 200),
                ("GET", "/v1/scenes/{id}", "/v1/scenes/sc_" + "0" * 32, None, 404),
                ("POST", "/v1/plans", "/v1/plans", plan, 422),
                ("POST", "/v1/plans", "/v1/plans", b"{nope", 400),
                ("GET", "/v1/scenes/{id}", "/v1/scenes/" + self.abdomen_id, None, 200),
                ("GET", "/v1/plans", "/v1/plans?limit=1", None, 200),
            ):
                resp = send(method, path, body)
                self.assertEqual(resp.status, status, "%s %s on a kept-alive connection: %r" % (method, path, resp))
                CONTRACT.check(resp, route, method)
        finally:
            close()

    def test_wrong_content_type_is_415(self):
        body = dumps(tiny_scene())
        # multipart: only the import route reads one; elsewhere it is not JSON (found by tests/soak).
        for content_type in ("text/plain", "application/x-www-form-urlencoded", "application/jsonx", None,
                             "multipart/form-data; boundary=x"):
            with self.subTest(content_type=content_type):
                resp, doc = self.call("POST", "/v1/scenes", body=body, content_type=content_type, expect=415)
                self.assert_problem(resp, doc, 415, "unsupported-media-type")
                resp, doc = self.call("POST", "/v1/plans", body=dumps(dict(tiny_request(), scene_id=self.abdomen_id)),
                                      content_type=content_type, expect=415)
                self.assert_problem(resp, doc, 415, "unsupported-media-type")
        self.upload(body, content_type="Application/JSON; charset=UTF-8")

    def test_wrong_method_is_405_with_allow(self):
        cases = [
            ("PUT", "/v1/scenes", {"GET", "POST"}),
            ("DELETE", "/v1/scenes", {"GET", "POST"}),
            ("POST", "/v1/scenes/" + self.abdomen_id, {"GET", "DELETE"}),
            ("PATCH", "/v1/scenes/" + self.abdomen_id, {"GET", "DELETE"}),
            ("GET", "/v1/scenes/%s/evaluate" % self.abdomen_id, {"POST"}),
            ("PUT", "/v1/plans", {"GET", "POST"}),
            ("POST", "/v1/plans/pl_" + "0" * 32, {"GET", "DELETE"}),
            ("DELETE", "/v1/plans/pl_%s/events" % ("0" * 32), {"GET"}),
            ("POST", "/healthz", {"GET"}),
            ("DELETE", "/metrics", {"GET"}),
            ("POST", "/openapi.yaml", {"GET"}),
        ]
        for method, path, allowed in cases:
            with self.subTest(method=method, path=path):
                body = b"{}" if method in ("POST", "PUT", "PATCH") else None
                resp = self.http.request(method, path, body=body)
                self.assertEqual(resp.status, 405, repr(resp))
                doc = CONTRACT.check_component_response(resp, "MethodNotAllowed", "%s %s" % (method, path))
                self.assertEqual(doc["type"], PROBLEM + "method-not-allowed")
                allow = {m.strip().upper() for m in resp.header("Allow", "").split(",") if m.strip()}
                self.assertTrue(allowed <= allow, "Allow %r lacks %s" % (resp.header("Allow"), allowed))
                self.assertFalse(method in allow)
        self.assert_healthy()

    def test_unknown_path_is_404_problem(self):
        for method, path in (("GET", "/v1/nothing"), ("GET", "/v2/scenes"), ("POST", "/v1/scene"), ("GET", "/no-such-page.html"),
                             ("GET", "/v1/scenes/%s/points" % self.abdomen_id), ("GET", "/v1/plans/x/y/z")):
            with self.subTest(path=path):
                resp = self.http.request(method, path, body=b"{}" if method == "POST" else None)
                self.assertEqual(resp.status, 404, repr(resp))
                doc = CONTRACT.check_component_response(resp, "UnexpectedProblem", "%s %s" % (method, path))
                self.assertEqual(doc["type"], PROBLEM + "not-found")

    # ----------------------------------------------------------- curl scripts

    def run_script(self, name, *args, expect_rc=0, timeout=120):
        env = dict(os.environ, MIRSPLAN_URL=self.base_url)
        env.pop("MIRSPLAN_TOKEN", None)
        if BASE_TOKEN:
            env["MIRSPLAN_TOKEN"] = BASE_TOKEN
        proc = subprocess.run(["bash", os.path.join(CURL_DIR, name)] + list(args), env=env, capture_output=True,
                              timeout=timeout)
        out, err = proc.stdout.decode(), proc.stderr.decode()
        self.assertEqual(proc.returncode, expect_rc, "%s %s: rc %d\nstdout:\n%s\nstderr:\n%s"
                         % (name, " ".join(args), proc.returncode, out, err))
        return out, err

    def test_curl_scripts(self):
        self.assertTrue(shutil.which("curl"), "curl is needed by clients/curl/")
        out, _ = self.run_script("upload-scene.sh", EXAMPLE_SCENE)
        scene_id = out.strip()
        self.assertRegex(scene_id, r"^sc_[0-9a-f]{32}$")
        _, summary = self.call("GET", "/v1/scenes/{id}", id=scene_id, expect=200)
        self.assertEqual(len(summary["objects"]), 10)

        request_path = os.path.join(self.tmp, "curl-request.json")
        with open(request_path, "w") as f:
            json.dump(small_request(load_json(EXAMPLE_REQUEST), steps=40, max_evaluations=300), f)
        out, _ = self.run_script("plan.sh", scene_id, request_path, "30")
        m = re.match(r"plan (pl_[0-9a-f]{32}): (\w+)\n", out)
        self.assertTrue(m, out)
        plan_id, status = m.groups()
        self.assertEqual(status, "succeeded", out)
        plan = self.get_plan(plan_id)
        self.assertEqual(plan["scene_id"], scene_id)
        self.assertIn("cost G = %.3f (initial %.3f" % (plan["result"]["cost"], plan["result"]["initial_cost"]), out)
        self.assertIn("evaluations %d" % plan["result"]["evaluations"], out)

        out, _ = self.run_script("trace.sh", plan_id)
        lines = [l for l in out.splitlines() if l and not l.startswith("#")]
        self.assertEqual(len(lines), 40)
        for line, sample in zip(lines, plan["result"]["trace"]):
            u, pd = (float(x) for x in line.split())
            self.assertEqual((u, pd), (sample["u"], sample["pd"]))

        # cancel.sh on a running plan, then on the finished (cancelled) one.
        with open(request_path, "w") as f:
            json.dump(long_request(load_json(EXAMPLE_REQUEST)), f)
        out, _ = self.run_script("plan.sh", scene_id, request_path, "0.2")
        m = re.match(r"plan (pl_[0-9a-f]{32}): (queued|running)\n", out)
        self.assertTrue(m, out)
        long_id = m.group(1)
        self.addCleanup(self.cancel_quietly, long_id)
        self.wait_running(long_id)
        out, _ = self.run_script("cancel.sh", long_id)
        self.assertRegex(out, r"^plan %s: cancelling \(status (running|cancelled)\)\n$" % long_id)
        self.wait_plan(long_id, ("cancelled",), timeout=10)
        out, _ = self.run_script("cancel.sh", long_id)
        self.assertEqual(out, "plan %s: removed\n" % long_id)
        _, err = self.run_script("cancel.sh", long_id, expect_rc=1)
        self.assertIn("404", err)
        _, err = self.run_script("trace.sh", "pl_" + "0" * 32, expect_rc=1)
        self.assertIn("404", err)
        self.call("DELETE", "/v1/scenes/{id}", id=scene_id, expect=204)


def read_sse_one(resp, deadline):
    """The next single event of an SSE stream (or None)."""
    event, data = None, []
    while time.monotonic() < deadline:
        raw = resp.readline()
        if not raw:
            return None, True
        line = raw.decode("utf-8").rstrip("\r\n")
        if line == "":
            if event or data:
                return {"event": event or "message", "data": "\n".join(data)}, False
            continue
        field, _, value = line.partition(":")
        value = value[1:] if value.startswith(" ") else value
        if field == "event":
            event = value
        elif field == "data":
            data.append(value)
    return None, False


# ==================================================================== limits


class LimitsTest(ServerTestCase):
    """A small server: 1 worker, a queue of 2, 1 MB bodies, waits capped at 1 s, plans at 3 s."""

    OWN_SERVER = True
    SERVER_ARGS = ("--workers", "1", "--queue-limit", "2", "--max-body-bytes", "1000000", "--max-wait-seconds", "1",
                   "--max-plan-seconds", "3")

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        with open(abdomen_scene_path(), "rb") as f:
            resp = cls.http.request("POST", "/v1/scenes", body=f.read())
        if resp.status != 201:
            raise AssertionError("uploading the real abdomen (692 kB, under the 1 MB limit): %r" % resp)
        cls.scene_id = resp.json()["id"]

    def test_queue_full_is_429_with_retry_after(self):
        accepted, refused = [], None
        for _ in range(6):
            resp, doc = self.call("POST", "/v1/plans", body=dict(long_request(), scene_id=self.scene_id),
                                  expect=(202, 429))
            if resp.status == 429:
                refused = (resp, doc)
                break
            accepted.append(doc["id"])
            self.addCleanup(self.cancel_quietly, doc["id"])
            if len(accepted) == 1:
                self.wait_running(doc["id"])
        self.assertIsNotNone(refused, "6 long plans on 1 worker with --queue-limit 2 were all accepted")
        resp, doc = refused
        self.assert_problem(resp, doc, 429, "queue-full")
        self.assertRegex(resp.header("Retry-After", ""), r"^[0-9]+$")
        self.assertIn(len(accepted), (2, 3), "queue limit 2 (+1 running)")
        _, samples = self.metrics()
        self.assertEqual(metric_sum(samples, "mirsplan_queue_depth"), len(accepted) - 1)
        self.assertEqual(metric_sum(samples, "mirsplan_workers_busy"), 1)
        self.assertEqual(metric_sum(samples, "mirsplan_workers"), 1)
        self.assert_healthy()
        # Room again once they are cancelled.
        for pid in accepted:
            self.call("DELETE", "/v1/plans/{id}", id=pid, expect=(202, 204))
        for pid in accepted:
            self.wait_plan(pid, ("cancelled",), timeout=10)
        _, plan = self.submit(self.scene_id, small_request(), wait=1, expect=(200, 202))
        self.wait_plan(plan["id"], ("succeeded",))

    def test_wait_is_capped_by_max_wait_seconds(self):
        t0 = time.monotonic()
        resp, plan = self.submit(self.scene_id, long_request(), wait=30, expect=202)
        elapsed = time.monotonic() - t0
        self.assertGreaterEqual(elapsed, 0.9, "wait ended before the 1 s cap")
        self.assertLess(elapsed, 5.0, "?wait=30 should be capped at --max-wait-seconds 1")
        self.assertIn(plan["status"], ("queued", "running"))
        self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=202)
        self.wait_plan(plan["id"], ("cancelled",), timeout=10)

    def test_plan_wall_time_is_capped_by_max_plan_seconds(self):
        request = long_request()
        del request["optimizer"]["time_limit_ms"]
        _, plan = self.submit(self.scene_id, request)
        done = self.wait_plan(plan["id"], ("succeeded",), timeout=20)
        self.assertTrue(done["result"]["timed_out"], "a plan with no time limit should stop at --max-plan-seconds 3")
        self.assertGreater(done["result"]["elapsed_ms"], 2500)
        self.assertLess(done["result"]["elapsed_ms"], 6000)
        # A longer time limit in the request is capped too.
        _, plan = self.submit(self.scene_id, long_request(time_limit_ms=60000))
        done = self.wait_plan(plan["id"], ("succeeded",), timeout=20)
        self.assertTrue(done["result"]["timed_out"])
        self.assertLess(done["result"]["elapsed_ms"], 6000)

    def test_body_over_max_body_bytes_is_413(self):
        too_big = b'{"objects": [], "name": "' + b"x" * 1500000 + b'"}'
        for route in ("/v1/scenes", "/v1/plans"):
            with self.subTest(route=route):
                resp, doc = self.call("POST", route, body=too_big, expect=413)
                self.assert_problem(resp, doc, 413, "payload-too-large")
                self.assert_healthy()
        # Chunked bodies (no Content-Length) are limited too.
        resp = self.http.request_chunked("POST", "/v1/scenes", too_big)
        self.assertEqual(resp.status, 413, "a chunked body over --max-body-bytes: %r" % resp)
        doc = CONTRACT.check(resp, "/v1/scenes", "POST")
        self.assert_problem(resp, doc, 413, "payload-too-large")
        self.assert_healthy()
        resp, doc = self.call("POST", "/v1/scenes", body=os.urandom(10 * 1024 * 1024), expect=413)
        self.assert_problem(resp, doc, 413, "payload-too-large")
        self.assert_healthy()
        self.call("GET", "/v1/scenes/{id}", id=self.scene_id, expect=200)

    def test_an_endless_chunked_body_is_refused_while_it_is_read(self):
        # 64 MB offered in 64 kB chunks, against the 1 MB limit: the 413 must
        # come while the body is still being sent, not after the server has
        # read (and buffered) all of it.
        sock = socket.create_connection((self.http.host, self.http.port), timeout=30)
        sent, answer = 0, b""
        try:
            sock.sendall(b"POST /v1/scenes HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                         b"Transfer-Encoding: chunked\r\n\r\n")
            chunk = b"10000\r\n" + b" " * 0x10000 + b"\r\n"
            for _ in range(1024):
                if select.select([sock], [], [], 0)[0]:
                    break  # the server answered
                try:
                    sock.sendall(chunk)
                except (BrokenPipeError, ConnectionResetError):
                    break
                sent += 0x10000
            while b"\r\n\r\n" not in answer:
                data = sock.recv(65536)
                if not data:
                    break
                answer += data
        finally:
            sock.close()
        self.assertTrue(answer.startswith(b"HTTP/1.1 413"), answer[:200])
        self.assertIn(b"payload-too-large", answer)
        # Socket buffers hold a few MB at most; the server stopped reading at 1 MB.
        self.assertLess(sent, 16 << 20, "sent %d bytes before the 413" % sent)
        self.assert_healthy()

    def test_the_listen_backlog_takes_a_burst_of_connections(self):
        # cpp-httplib 0.11 listens with a backlog of 5; past it a new
        # connection waits out a SYN retransmit (1 s). ss shows a listening
        # socket's backlog as its Send-Q.
        if not shutil.which("ss"):
            self.fail("ss (iproute2) is needed to read the listen backlog")
        out = subprocess.run(["ss", "-ltnH", "sport = :%d" % self.http.port], capture_output=True,
                             text=True, timeout=30, check=True).stdout.split()
        with open("/proc/sys/net/core/somaxconn") as f:
            cap = int(f.read())
        self.assertEqual(out[0], "LISTEN", out)
        self.assertEqual(int(out[2]), min(512, cap), out)

    def test_the_rest_of_a_refused_body_is_never_read_as_requests(self):
        # A chunked body over the 1 MB limit whose bytes are themselves
        # requests. The server stops reading at the limit; whatever it left
        # unread must never be parsed as requests on the connection (request
        # smuggling): one answer, the 413, then the end of the connection.
        smuggled = b"GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n"
        data = smuggled * (0x10000 // len(smuggled))
        stream = (b"POST /v1/scenes HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                  b"Transfer-Encoding: chunked\r\n\r\n"
                  + (b"%x\r\n" % len(data) + data + b"\r\n") * 20 + b"0\r\n\r\n")
        sock = socket.create_connection((self.http.host, self.http.port), timeout=15)

        def send():
            try:
                sock.sendall(stream)
            except OSError:
                pass  # the server may close first; the answer is what counts

        sender = threading.Thread(target=send)
        sender.start()
        answer, ended = b"", False
        try:
            while True:
                data_in = sock.recv(65536)
                if not data_in:
                    ended = True
                    break
                answer += data_in
        except socket.timeout:
            pass
        finally:
            sender.join()
            sock.close()
        self.assertTrue(answer.startswith(b"HTTP/1.1 413"), answer[:200])
        self.assertEqual(answer.count(b"HTTP/1.1 "), 1, answer[:2000])
        self.assertIn(b"Connection: close", answer)
        self.assertTrue(ended, "the connection stayed open after the 413")
        self.assert_healthy()

    def test_a_request_without_a_length_has_no_body(self):
        # RFC 9112 6.3: neither Content-Length nor Transfer-Encoding means no
        # body. The server used to wait for one until the client closed or its
        # 30-second read timeout, so the answer did not come within 10 s.
        def answer_to(sock, head):
            sock.sendall(head)
            answer = b""
            while b"\r\n\r\n" not in answer or len(answer) < answer.index(b"\r\n\r\n") + 4 + int(
                    re.search(rb"Content-Length: (\d+)", answer).group(1)):
                data_in = sock.recv(65536)
                self.assertTrue(data_in, answer)
                answer += data_in
            return answer

        with socket.create_connection((self.http.host, self.http.port), timeout=10) as sock:
            first = answer_to(sock, b"POST /v1/scenes HTTP/1.1\r\nHost: x\r\n"
                                    b"Content-Type: application/json\r\n\r\n")
            self.assertTrue(first.startswith(b"HTTP/1.1 400 Bad Request\r\n"), first)
            self.assertIn(b"urn:mirsplan:problem:malformed-json", first)
            self.assertIn(b"unexpected end of input", first)
            # The same connection goes on: the next bytes are the next request.
            second = answer_to(sock, b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
            self.assertTrue(second.startswith(b"HTTP/1.1 200 OK\r\n"), second)
            self.assertTrue(second.endswith(b'{"status":"ok"}'), second)


# ====================================================================== auth


class AuthTest(ServerTestCase):
    """--auth-token-file with two write tokens and a read-scoped one."""

    OWN_SERVER = True
    TOKENS = ("first-token-0123456789abcdef", "second-token-fedcba9876543210")
    READ_TOKEN = "viewer-token-00112233445566778899"

    @classmethod
    def setUpClass(cls):
        if BASE_URL:
            raise unittest.SkipTest("starts its own server; MIRSPLAN_BASE_URL is set")
        cls.tmp_tokens = tempfile.mkdtemp(prefix="mirsplan-tokens-")
        path = os.path.join(cls.tmp_tokens, "tokens")
        with open(path, "w") as f:
            f.write("# two operators (write is the default scope) and a viewer\n%s\n%s write\n%s read\n"
                    % (cls.TOKENS + (cls.READ_TOKEN,)))
        cls.SERVER_ARGS = ("--auth-token-file", path)
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp_tokens, ignore_errors=True)
        super().tearDownClass()

    def assert_unauthorized(self, method, route, id=None, body=None, **kw):
        resp, doc = self.call(method, route, id=id, body=body, expect=401, **kw)
        self.assert_problem(resp, doc, 401, "unauthorized")
        self.assertTrue(resp.header("WWW-Authenticate", "").startswith("Bearer"), repr(resp.headers))

    def test_v1_needs_a_listed_token(self):
        scene = dumps(tiny_scene())
        for headers in ({}, {"Authorization": "Bearer wrong-token"}, {"Authorization": "Bearer " + self.TOKENS[0] + "x"},
                        {"Authorization": "Bearer " + self.TOKENS[0][:-1]}, {"Authorization": "Basic Zm9vOmJhcg=="},
                        {"Authorization": self.TOKENS[0]}, {"Authorization": "Bearer "}):
            with self.subTest(headers=headers):
                self.assert_unauthorized("GET", "/v1/scenes", headers=headers)
                self.assert_unauthorized("POST", "/v1/scenes", body=scene, headers=headers)
                self.assert_unauthorized("GET", "/v1/plans", headers=headers)
                self.assert_unauthorized("GET", "/v1/plans/{id}", id="pl_" + "0" * 32, headers=headers)
                self.assert_unauthorized("DELETE", "/v1/scenes/{id}", id="sc_" + "0" * 32, headers=headers)
        for token in self.TOKENS:
            with self.subTest(token=token):
                auth = {"Authorization": "Bearer " + token}
                self.call("GET", "/v1/scenes", headers=auth, expect=200)
                resp, summary = self.call("POST", "/v1/scenes", body=scene, headers=auth, expect=201)
                self.call("GET", "/v1/scenes/{id}", id=summary["id"], headers=auth, expect=200)
                self.assert_unauthorized("GET", "/v1/scenes/{id}", id=summary["id"])
                _, plan = self.call("POST", "/v1/plans", query={"wait": 30}, body=dict(tiny_request(), scene_id=summary["id"]),
                                    headers=auth, expect=200)
                self.assert_unauthorized("GET", "/v1/plans/{id}/events", id=plan["id"])
                self.call("GET", "/v1/plans/{id}", id=plan["id"], headers=auth, expect=200)

    def test_a_read_token_reads_and_streams_but_changes_nothing(self):
        write = {"Authorization": "Bearer " + self.TOKENS[0]}
        read = {"Authorization": "Bearer " + self.READ_TOKEN}
        _, summary = self.call("POST", "/v1/scenes", body=dumps(tiny_scene()), headers=write, expect=201)
        _, plan = self.call("POST", "/v1/plans", query={"wait": 30}, body=dict(tiny_request(), scene_id=summary["id"]),
                            headers=write, expect=200)
        self.call("GET", "/v1/scenes", headers=read, expect=200)
        self.call("GET", "/v1/scenes/{id}", id=summary["id"], headers=read, expect=200)
        self.call("GET", "/v1/plans/{id}", id=plan["id"], headers=read, expect=200)
        self.call("GET", "/v1/plans/{id}/events", id=plan["id"], headers=read, expect=200)
        before = self.call("GET", "/v1/plans", headers=read, expect=200)[1]
        for method, route, id, body in (("POST", "/v1/scenes", None, dumps(tiny_scene())),
                                        ("POST", "/v1/plans", None, dict(tiny_request(), scene_id=summary["id"])),
                                        ("POST", "/v1/scenes/{id}/evaluate", summary["id"], {"tips": [[0, 0, 0]]}),
                                        ("DELETE", "/v1/plans/{id}", plan["id"], None),
                                        ("DELETE", "/v1/scenes/{id}", summary["id"], None)):
            with self.subTest(method=method, route=route):
                resp, doc = self.call(method, route, id=id, body=body, headers=read, expect=403)
                self.assert_problem(resp, doc, 403, "forbidden")
                self.assertIn("read", doc["detail"])
        self.assertEqual(self.call("GET", "/v1/plans", headers=read, expect=200)[1], before, "nothing changed")
        self.call("GET", "/v1/scenes/{id}", id=summary["id"], headers=write, expect=200)
        # The logs name each token by tk_ and 12 hex digits of its SHA-256, and never carry one.
        with open(self.server.log_path, "rb") as f:
            log = f.read().decode("utf-8")
        for token in self.TOKENS + (self.READ_TOKEN,):
            self.assertNotIn(token, log)
        for token in (self.TOKENS[0], self.READ_TOKEN):
            self.assertIn("tk_" + hashlib.sha256(token.encode()).hexdigest()[:12], log)

    def test_max_plans_per_token_holds_a_token_not_the_others(self):
        path = os.path.join(self.tmp_tokens, "two")
        with open(path, "w") as f:
            f.write("busy-token-000000000000\nother-token-11111111111\n")
        server = self.start_server("--auth-token-file", path, "--max-plans-per-token", "1")
        http = Http(server.base_url)
        busy, other = ({"Authorization": "Bearer " + t} for t in ("busy-token-000000000000", "other-token-11111111111"))
        _, summary = self.call("POST", "/v1/scenes", body=dumps(tiny_scene()),
                               headers=busy, expect=201, http=http)
        _, first = self.call("POST", "/v1/plans", body=dict(long_request(tiny_request()), scene_id=summary["id"]),
                             headers=busy, expect=202, http=http)
        resp, doc = self.call("POST", "/v1/plans", body=dict(tiny_request(), scene_id=summary["id"]),
                              headers=busy, expect=429, http=http)
        self.assert_problem(resp, doc, 429, "token-limit")
        self.assertEqual(resp.header("Retry-After"), "5")
        self.call("POST", "/v1/plans", query={"wait": 30}, body=dict(tiny_request(), scene_id=summary["id"]),
                  headers=other, expect=200, http=http)
        self.call("DELETE", "/v1/plans/{id}", id=first["id"], headers=busy, expect=202, http=http)
        deadline = time.monotonic() + 15
        while self.call("GET", "/v1/plans/{id}", id=first["id"], headers=busy, http=http)[1]["status"] not in FINISHED:
            self.assertLess(time.monotonic(), deadline)
            time.sleep(0.05)
        self.call("POST", "/v1/plans", query={"wait": 30}, body=dict(tiny_request(), scene_id=summary["id"]),
                  headers=busy, expect=200, http=http)
        self.assertEqual(server.stop(), 0)

    def test_operations_stay_open(self):
        self.call("GET", "/healthz", expect=200)
        self.call("GET", "/readyz", expect=200)
        self.metrics()
        self.call("GET", "/openapi.yaml", expect=200)

    def test_curl_scripts_send_the_token(self):
        env = dict(os.environ, MIRSPLAN_URL=self.base_url, MIRSPLAN_TOKEN=self.TOKENS[1])
        proc = subprocess.run(["bash", os.path.join(CURL_DIR, "upload-scene.sh"), EXAMPLE_SCENE], env=env,
                              capture_output=True, timeout=60)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertRegex(proc.stdout.decode().strip(), r"^sc_[0-9a-f]{32}$")
        env.pop("MIRSPLAN_TOKEN")
        proc = subprocess.run(["bash", os.path.join(CURL_DIR, "upload-scene.sh"), EXAMPLE_SCENE], env=env,
                              capture_output=True, timeout=60)
        self.assertEqual(proc.returncode, 1)
        self.assertIn(b"401", proc.stderr)


# ==================================================================== config


class SceneLimitTest(ServerTestCase):
    """--max-scene-points: a larger scene is a 422 naming its count, and nothing is stored."""

    OWN_SERVER = True
    START = False

    def test_a_scene_over_max_scene_points_is_refused_with_its_count(self):
        points = sum(len(cube(0, 0, 0)) for _ in range(2))  # tiny_scene: two cubes
        server = self.start_server("--max-scene-points", str(points - 1))
        self.http = Http(server.base_url)
        resp, doc = self.call("POST", "/v1/scenes", body=tiny_scene(), expect=422)
        self.assert_problem(resp, doc, 422, "validation", pointer="/objects")
        message = doc["errors"][0]["message"]
        self.assertIn("has %d surface points" % points, message)
        self.assertIn("at most %d (--max-scene-points)" % (points - 1), message)
        _, page = self.call("GET", "/v1/scenes", expect=200)
        self.assertEqual(page["items"], [], "nothing stored")
        self.assertEqual(server.stop(), 0)
        server = self.start_server("--max-scene-points", str(points))
        self.http = Http(server.base_url)
        self.upload(tiny_scene())  # exactly at the limit
        self.assertEqual(server.stop(), 0)


class SceneCacheTest(ServerTestCase):
    """--scene-cache-mb: twelve 200,000-point scenes through a 48 MiB cache (scene_cache.py;
    the README reports the same run with twenty 1,000,000-point scenes)."""

    OWN_SERVER = True
    SERVER_ARGS = ("--scene-cache-mb", "48")

    def test_uploads_stay_under_the_cache_limit_and_an_evicted_scene_plans_the_same(self):
        figures = scene_cache.run(self.http, self.server.proc.pid, scenes=12, points=20000,
                                  report=lambda line: None)
        self.assertEqual(figures["limit_mib"], 48)
        self.assertGreaterEqual(figures["evictions"], 9, figures)  # about two 17 MiB scenes fit
        for ok, message in scene_cache.check(figures):
            self.assertTrue(ok, "%s: %s" % (message, figures))


class TlsTest(ServerTestCase):
    """--tls-cert and --tls-key: HTTPS with a certificate the test makes, checked with curl."""

    OWN_SERVER = True
    START = False

    def make_certificate(self, name):
        cert, key = (os.path.join(self.tmp, name + ext) for ext in (".crt", ".key"))
        subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out", cert,
                        "-days", "2", "-subj", "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1"],
                       check=True, capture_output=True, timeout=60)
        return cert, key

    def curl(self, *args):
        return subprocess.run(["curl", "-sS", "--max-time", "20"] + list(args), capture_output=True, timeout=60)

    def test_https_with_the_certificate_and_nothing_in_the_clear(self):
        cert, key = self.make_certificate("server")
        server = self.start_server("--tls-cert", cert, "--tls-key", key, "--max-body-bytes", "200000")
        self.assertTrue(server.base_url.startswith("https://127.0.0.1:"), server.base_url)
        done = self.curl("--cacert", cert, server.base_url + "/healthz")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(json.loads(done.stdout), {"status": "ok"})
        # A scene and a plan over HTTPS, byte for byte what the API serves.
        scene_file = os.path.join(self.tmp, "scene.json")
        with open(scene_file, "wb") as f:
            f.write(dumps(tiny_scene()))
        done = self.curl("--cacert", cert, "-H", "Content-Type: application/json", "--data-binary", "@" + scene_file,
                         server.base_url + "/v1/scenes")
        self.assertEqual(done.returncode, 0, done.stderr)
        summary = json.loads(done.stdout)
        self.assertTrue(summary["id"].startswith("sc_"))
        done = self.curl("--cacert", cert, "-w", "%{http_code}", "-o", os.devnull,
                         server.base_url + "/v1/scenes/" + summary["id"])
        self.assertEqual(done.stdout, b"200")
        # A chunked body over the limit: the 413 arrives through TLS, and the
        # connection that is then ended leaves the server serving.
        big_file = os.path.join(self.tmp, "big.json")
        with open(big_file, "wb") as f:
            f.write(b" " * 1000000)
        done = self.curl("--cacert", cert, "-w", "%{http_code}", "-o", os.devnull, "-H", "Content-Type: application/json",
                         "-H", "Transfer-Encoding: chunked", "--data-binary", "@" + big_file,
                         server.base_url + "/v1/scenes")
        self.assertEqual(done.stdout, b"413", done.stderr)
        done = self.curl("--cacert", cert, server.base_url + "/healthz")
        self.assertEqual(json.loads(done.stdout), {"status": "ok"})
        # An unknown certificate is refused by the client; plain HTTP gets no answer.
        self.assertEqual(self.curl(server.base_url + "/healthz").returncode, 60)
        plain = self.curl(server.base_url.replace("https://", "http://") + "/healthz")
        self.assertNotEqual(plain.returncode, 0)
        self.assertNotIn(b'"status"', plain.stdout)
        self.assertEqual(server.stop(), 0)

    def test_bad_certificates_stop_the_server_before_it_touches_the_store(self):
        cert, key = self.make_certificate("one")
        _, other_key = self.make_certificate("two")
        missing = os.path.join(self.tmp, "missing.pem")
        for args, words in ((["--tls-cert", cert], "--tls-cert needs --tls-key"),
                            (["--tls-key", key], "--tls-key needs --tls-cert"),
                            (["--tls-cert", missing, "--tls-key", key], "--tls-cert: cannot read"),
                            (["--tls-cert", cert, "--tls-key", other_key], "--tls-cert/--tls-key"),
                            (["--tls-cert", key, "--tls-key", cert], "--tls-cert/--tls-key")):
            with self.subTest(args=args):
                data = tempfile.mkdtemp(prefix="data-", dir=self.tmp)
                proc = subprocess.run([server_binary(), "--port", "0", "--data-dir", data] + args,
                                      capture_output=True, timeout=30)
                self.assertEqual(proc.returncode, 2, proc.stderr)
                self.assertIn(words.encode(), proc.stderr)
                self.assertEqual(os.listdir(data), [], "the store was opened")


class ConfigTest(ServerTestCase):
    """Flags, their environment variables, --help, logs, SIGINT."""

    OWN_SERVER = True
    START = False

    FLAGS = ("host", "port", "workers", "queue-limit", "max-plan-seconds", "max-wait-seconds", "max-body-bytes",
             "data-dir", "auth-token-file", "log-format", "shutdown-grace-seconds", "web-root", "no-web",
             "database", "lease-seconds", "max-attempts", "replica-name", "tls-cert", "tls-key",
             "max-scene-points", "max-plans-per-token", "scene-cache-mb", "keep-alive-seconds")

    def test_help_lists_every_flag_and_its_environment_variable(self):
        proc = subprocess.run([server_binary(), "--help"], capture_output=True, timeout=20)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        text = proc.stdout.decode() + proc.stderr.decode()
        for flag in self.FLAGS:
            self.assertIn("--" + flag, text)
            self.assertIn("MIRSPLAN_" + flag.upper().replace("-", "_"), text)

    def test_unknown_flag_is_refused(self):
        proc = subprocess.run([server_binary(), "--port", "0", "--data-dir", ":memory:", "--no-such-flag", "1"],
                              capture_output=True, timeout=20)
        self.assertNotEqual(proc.returncode, 0)
        self.assertNotIn(b"listening on", proc.stdout)

    def test_environment_sets_flags_and_flags_win(self):
        env = {"MIRSPLAN_WORKERS": "3", "MIRSPLAN_MAX_BODY_BYTES": "2000", "MIRSPLAN_DATA_DIR": ":memory:"}
        server = self.start_server(workers=None, env=env)
        self.http = Http(server.base_url)
        self.assertEqual(self.workers(), 3)
        resp, doc = self.call("POST", "/v1/scenes", body=b'{"objects": [], "name": "' + b"x" * 3000 + b'"}', expect=413)
        self.assert_problem(resp, doc, 413, "payload-too-large")
        self.assertEqual(server.stop(), 0)
        server = self.start_server("--workers", "1", env=env)
        self.http = Http(server.base_url)
        self.assertEqual(self.workers(), 1)
        self.assertEqual(server.stop(), 0)

    def test_sigint_exits_0(self):
        server = self.start_server()
        self.http = Http(server.base_url)
        self.assert_healthy()
        server.proc.send_signal(signal.SIGINT)
        self.assertEqual(server.proc.wait(20), 0)
        server.kill()

    def test_one_log_line_per_request_text_and_json(self):
        for fmt in ("text", "json"):
            with self.subTest(log_format=fmt):
                server = self.start_server("--log-format", fmt)
                self.http = Http(server.base_url)
                rid = "log-check-" + fmt
                self.call("GET", "/v1/scenes/{id}", id="sc_" + "0" * 32, headers={"X-Request-Id": rid}, expect=404)
                self.assertEqual(server.stop(), 0)
                with open(server.log_path, "rb") as f:
                    lines = [l for l in f.read().decode("utf-8").splitlines() if l.strip()]
                mine = [l for l in lines if rid in l]
                self.assertEqual(len(mine), 1, "one log line for request %s in:\n%s" % (rid, "\n".join(lines)))
                for word in ("GET", "/v1/scenes/", "404"):
                    self.assertIn(word, mine[0])
                if fmt == "json":
                    for line in lines:
                        json.loads(line)

    def test_the_log_counts_the_bytes_of_an_event_stream(self):
        # An event stream has no body but the one its provider writes: the
        # request's log line counts those bytes, as it does for a plain answer.
        server = self.start_server("--log-format", "json")
        self.http = Http(server.base_url)
        scene = self.upload(read_bytes(abdomen_scene_path()))
        _, plan = self.submit(scene["id"], long_request(), cleanup=False)
        self.wait_running(plan["id"])
        conn, resp = self.http.open_stream("/v1/plans/%s/events" % plan["id"], headers={"X-Request-Id": "log-sse"})
        try:
            self.assertEqual(resp.status, 200)
            stream = b""
            while b"event: progress\n" not in stream or not stream.endswith(b"\n\n"):
                line = resp.readline()
                self.assertTrue(line, stream)
                stream += line
            self.call("DELETE", "/v1/plans/{id}", id=plan["id"], expect=202)
            stream += resp.read()
        finally:
            conn.close()
        self.assertIn(b"event: end\n", stream)
        resp = self.http.request("GET", "/v1/plans/" + plan["id"], headers={"X-Request-Id": "log-get"})
        self.assertEqual(resp.status, 200)
        self.assertEqual(server.stop(), 0)
        with open(server.log_path, "rb") as f:
            entries = [json.loads(l) for l in f.read().decode("utf-8").splitlines() if l.strip()]
        by_id = {e["log"].get("request_id"): e["log"] for e in entries if e["log"].get("event") == "request"}
        self.assertEqual(by_id["log-sse"]["bytes"], len(stream))
        self.assertEqual(by_id["log-get"]["bytes"], len(resp.body))


# =================================================================== restart


class RestartTest(ServerTestCase):
    """Restarts with the same data dir: after SIGTERM and after SIGKILL."""

    OWN_SERVER = True
    START = False  # each test starts its own

    def snapshot(self, http, paths):
        out = {}
        for path in paths:
            resp = http.request("GET", path)
            self.assertEqual(resp.status, 200, "%s: %r" % (path, resp))
            out[path] = resp.body
        return out

    def test_sigterm_restart_keeps_scenes_and_plans_byte_for_byte(self):
        data = tempfile.mkdtemp(prefix="data-", dir=self.tmp)
        server = self.start_server(data_dir=data)
        self.http = http = Http(server.base_url)
        abdomen = self.upload(read_bytes(abdomen_scene_path()))
        tiny = self.upload(tiny_scene("kept"))
        _, done = self.submit(abdomen["id"], small_request(), wait=30, expect=200, cleanup=False)
        _, tiny_done = self.submit(tiny["id"], tiny_request(), wait=30, expect=200, cleanup=False)
        _, cancelled = self.submit(abdomen["id"], long_request(), cleanup=False)
        self.wait_running(cancelled["id"])
        self.call("DELETE", "/v1/plans/{id}", id=cancelled["id"], expect=202)
        self.wait_plan(cancelled["id"], ("cancelled",), timeout=10)
        paths = [
            "/v1/scenes/" + abdomen["id"],
            "/v1/scenes/%s?include=points" % abdomen["id"],
            "/v1/scenes/" + tiny["id"],
            "/v1/scenes/%s?include=points" % tiny["id"],
            "/v1/plans/" + done["id"],
            "/v1/plans/" + tiny_done["id"],
            "/v1/plans/" + cancelled["id"],
            "/v1/scenes",
            "/v1/plans",
        ]
        before = self.snapshot(http, paths)
        # A plan still running at SIGTERM gets the grace period (2 s), then is cancelled.
        _, running = self.submit(abdomen["id"], long_request(), cleanup=False)
        self.wait_running(running["id"])
        t0 = time.monotonic()
        server.proc.send_signal(signal.SIGTERM)
        # During the grace period: not ready, and no new plans (503 shutting-down).
        time.sleep(0.2)
        resp, doc = self.call("GET", "/readyz", expect=503)
        self.assertEqual(doc["status"], "not ready")
        resp, doc = self.call("POST", "/v1/plans", body=dict(small_request(), scene_id=abdomen["id"]), expect=503)
        self.assert_problem(resp, doc, 503, "shutting-down")
        try:
            rc = server.proc.wait(15)
        except subprocess.TimeoutExpired:
            rc = None
        server.kill()
        self.assertEqual(rc, 0, "exit code on SIGTERM; log:\n" + server.log_tail())
        self.assertLess(time.monotonic() - t0, 15, "shutdown took longer than the grace period allows")
        self.assertGreater(time.monotonic() - t0, 1.5, "the running plan should get the 2 s grace period")

        server = self.start_server(data_dir=data)
        self.http = http = Http(server.base_url)
        after = self.snapshot(http, paths[:-1])
        for path in paths[:-2]:
            self.assertTrue(before[path] == after[path], "GET %s differs after a restart:\nbefore %r\nafter  %r"
                            % (path, before[path][:300], after[path][:300]))
        self.assertEqual(before["/v1/scenes"], after["/v1/scenes"])
        plan = self.get_plan(running["id"])
        self.assertEqual(plan["status"], "cancelled", plan.get("error"))
        self.assertIsNotNone(plan["result"], "cancelled at shutdown keeps the best so far")
        self.assertGreater(plan["result"]["evaluations"], 0)
        for path in paths[:-2]:
            route = re.sub(r"(sc|pl)_[0-9a-f]{32}", "{id}", path.split("?")[0])
            CONTRACT.check(http.request("GET", path), route, "GET")
        # Still fully working on the stored scene.
        _, again = self.submit(abdomen["id"], small_request(), wait=30, expect=200)
        self.assertEqual(again["result"]["cost"], done["result"]["cost"])
        self.call("GET", "/readyz", expect=200)
        self.assertEqual(server.stop(), 0)

    def kill_with_a_running_and_a_queued_plan(self, data):
        """A server (one worker) SIGKILLed while one plan runs and one waits;
        returns the scene, a finished plan, both unfinished plans and a snapshot."""
        # A short lease: on PostgreSQL the dead process's lease must lapse
        # before another start (SQLite's single process frees it at start).
        server = self.start_server("--workers", "1", "--lease-seconds", "3", data_dir=data)
        self.http = http = Http(server.base_url)
        scene = self.upload(read_bytes(abdomen_scene_path()))
        _, done = self.submit(scene["id"], small_request(), wait=30, expect=200, cleanup=False)
        _, running = self.submit(scene["id"], long_request(), cleanup=False)
        self.wait_running(running["id"])
        _, queued = self.submit(scene["id"], small_request(), cleanup=False)
        self.assertEqual(queued["status"], "queued")
        self.assertEqual(queued["attempts"], 0)
        paths = ["/v1/scenes/" + scene["id"], "/v1/scenes/%s?include=points" % scene["id"], "/v1/plans/" + done["id"]]
        before = self.snapshot(http, paths)
        time.sleep(0.3)
        server.proc.send_signal(signal.SIGKILL)
        server.proc.wait(10)
        server.kill()
        return scene, done, running, queued, paths, before

    def test_sigkill_mid_job_then_restart_runs_both_plans_again(self):
        data = tempfile.mkdtemp(prefix="data-", dir=self.tmp)
        scene, done, running, queued, paths, before = self.kill_with_a_running_and_a_queued_plan(data)
        server = self.start_server("--workers", "1", "--lease-seconds", "3", data_dir=data)
        self.http = http = Http(server.base_url)
        after = self.snapshot(http, paths)
        for path in paths:
            self.assertTrue(before[path] == after[path], "GET %s differs after SIGKILL and restart" % path)
        # The running plan is started again (attempt 2) ahead of the queued one (its first).
        plan = self.wait_plan(running["id"], ("running",), timeout=30, pred=lambda p: p["attempts"] == 2)
        self.assertIsNone(plan["error"])
        self.call("DELETE", "/v1/plans/{id}", id=running["id"], expect=202)
        self.wait_plan(running["id"], ("cancelled",), timeout=20)
        again = self.wait_plan(queued["id"], ("succeeded",), timeout=60)
        self.assertEqual(again["attempts"], 1)
        self.assertEqual(again["result"]["cost"], done["result"]["cost"], "the same request, the same cost")
        _, page = self.call("GET", "/v1/plans", query={"status": "running"}, expect=200)
        self.assertEqual(page["items"], [])
        self.call("GET", "/readyz", expect=200)
        self.assertEqual(server.stop(), 0)

    def test_sigkill_then_restart_past_max_attempts_reports_interrupted(self):
        data = tempfile.mkdtemp(prefix="data-", dir=self.tmp)
        scene, done, running, queued, paths, _ = self.kill_with_a_running_and_a_queued_plan(data)
        server = self.start_server("--workers", "1", "--max-attempts", "1", "--lease-seconds", "3",
                                   data_dir=data)
        self.http = Http(server.base_url)
        plan = self.wait_plan(running["id"], ("failed",), timeout=20)
        self.assertEqual(plan["error"]["reason"], "interrupted")
        self.assertEqual(plan["attempts"], 1)
        self.assertIsNone(plan["result"])
        self.assertIsNotNone(plan["finished_at"])
        # The queued one had never started: it runs.
        again = self.wait_plan(queued["id"], ("succeeded",), timeout=60)
        self.assertEqual(again["attempts"], 1)
        _, page = self.call("GET", "/v1/plans", query={"status": "failed"}, expect=200)
        self.assertEqual([p["id"] for p in page["items"]], [running["id"]])
        # The failed plan is finished: DELETE removes it.
        self.call("DELETE", "/v1/plans/{id}", id=running["id"], expect=204)
        self.assertEqual(server.stop(), 0)

    def test_memory_data_dir_keeps_nothing(self):
        cwd = tempfile.mkdtemp(prefix="cwd-", dir=self.tmp)
        server = self.start_server(data_dir=":memory:", cwd=cwd)
        self.http = Http(server.base_url)
        scene = self.upload(tiny_scene("ephemeral"))
        _, plan = self.submit(scene["id"], tiny_request(), wait=30, expect=200, cleanup=False)
        self.assertEqual(server.stop(), 0)
        self.assertEqual(os.listdir(cwd), [], ":memory: wrote files")
        server = self.start_server(data_dir=":memory:", cwd=cwd)
        self.http = Http(server.base_url)
        self.call("GET", "/v1/scenes/{id}", id=scene["id"], expect=404)
        self.call("GET", "/v1/plans/{id}", id=plan["id"], expect=404)
        self.assertEqual(server.stop(), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
