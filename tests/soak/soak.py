#!/usr/bin/python3
"""A bounded soak of mirsplan-server under mixed load (issue 13, item 4).

    /usr/bin/python3 tests/soak/soak.py [--duration 1200] [--warmup S] [--seed 1]
                                        [--threads 10] [--json OUT] [--keep]

Starts one mirsplan-server ($MIRSPLAN_SERVER, else the build's) on a free
loopback port with `--workers 2 --max-body-bytes 2097152 --queue-limit 8`, a
SQLite store in a temporary directory and its log beside it, and runs for
--duration seconds:

* --threads client threads, each a loop of weighted random operations drawn
  from its own random.Random(seed, thread) (the per-thread sequence of choices
  is repeatable; the interleaving, and so the state each choice sees, is not):
  scene uploads (the synthetic abdomen, small generated scenes, chunked),
  scene GET/list/geometry/delete (of a bounded pool of the soak's own scenes),
  plans with and without `?wait=` (small budgets or short time limits, so both
  workers are busy most of the time; a thread submits only while the queue is
  below the limit and honours 429 + Retry-After), plan GET/list (with a status
  filter), cancels of queued/running plans, deletes of finished ones, SSE
  followers until `end`, evaluates, and garbage: malformed JSON, wrong content
  types, invalid documents, oversize bodies (Content-Length and chunked), bad
  query parameters, unknown routes, wrong methods, methods no route has,
  OPTIONS, and clients that go away (a body cut short, a `?wait=` or an event
  stream dropped).
  Every request carries its own X-Request-Id, so the server's log lines of a
  failing request can be found. Every answer is checked against the statuses
  expected for that operation in the state the client knows; a 404/409/422 for
  a scene or plan is expected only when the soak itself deleted it. Anything
  else, every 5xx and every request without an answer is an error, counted by
  (operation, status, problem type), the first few of each kind logged with
  the request, the answer and the server's log lines. A sample of the JSON
  answers is also validated against api/openapi.yaml, and the contents are
  checked where the client knows the truth: a finished plan never changes
  status, no plan ends `failed` (they are all valid), an event stream ends
  with exactly one `end`, a status-filtered list holds only that status.
  Known races that the contract allows (a cancel answered 202 by a plan that
  ended meanwhile) are counted as "tolerated", not errors. At the end the
  server's log is scanned: a request line with no method, or a duration
  longer than the run, is an answer to something no client sent (an error).
* a sampler (every --sample-seconds) reads VmRSS and Threads from
  /proc/PID/status, the open fds from /proc/PID/fd, /healthz and /metrics
  (mirsplan_workers_busy, mirsplan_queue_depth, plans by status, and the
  number of series, which must stay bounded too; /metrics must parse);
* a prober, in a process of its own (in the clients' process the GIL would
  add to its timings), times `GET /v1/plans/{id}` of one finished plan (made at the start
  on a scene the soak never deletes; its bytes must never change) every
  --probe-interval seconds, alternately on one keep-alive connection and on a
  fresh connection. It reads mirsplan_workers_busy just before and just after
  each GET (on its keep-alive connection); the GET counts as "both workers
  planning" only when both readings say 2.

Growth. RSS, fds and threads are compared over the samples after the warm-up:
the maximum over the last quarter must not exceed the maximum over the first
quarter by more than a tolerance (RSS: 16 MiB plus 10 %; fds: 6; threads: 2;
/metrics series: 20).
Maxima over a quarter, because the instantaneous values swing with what is in
flight (a 2 MB body being read, an upload's hulls being built, up to
--threads + 2 client connections), while a leak raises the peaks themselves;
comparing peak to peak lets a bounded swing pass and makes a steady leak
fail as soon as it exceeds the tolerance. The warm-up lets the allocator's
arenas, SQLite's page cache and the scene cache reach their working size.
The tolerances are absolute floors (a few fds, one upload's transient
memory) plus, for RSS, a relative part for the allocator's noise.

The run fails (exit 1) on: any error above; growth past a tolerance; the
server exiting, or /healthz not answering 200, during the run; a client
thread that does not finish; the server not exiting 0 on SIGTERM. The
p99 < 50 ms goal of the GET while both workers plan is reported, not
asserted. On failure the server's log tail is printed; --keep keeps the
temporary directory (the whole log and the store).
"""

import argparse
import collections
import copy
import http.client
import json
import math
import multiprocessing
import os
import random
import re
import shutil
import socket
import sys
import tempfile
import threading
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "integration"))

from mirsplan_http import (  # noqa: E402
    EXAMPLE_REQUEST,
    EXAMPLE_SCENE,
    Contract,
    Http,
    Response,
    ServerProcess,
    dumps,
    metric_sum,
    parse_metrics,
    read_sse,
    server_binary,
    strict_json,
)

MAX_BODY = 2 * 1024 * 1024
QUEUE_LIMIT = 8
FINAL = ("succeeded", "failed", "cancelled")
STATES = ("queued", "running") + FINAL
PROBLEM = "urn:mirsplan:problem:"
BUSY_RE = re.compile(rb"^mirsplan_workers_busy\s+(\S+)", re.M)
QUEUE_RE = re.compile(rb"^mirsplan_queue_depth\s+(\S+)", re.M)
MAX_SCENES = 10  # the soak's own scenes, besides the reference one
MAX_ABDOMENS = 3
MAX_FINISHED = 60  # finished plans kept before deletes are preferred
ERROR_LOG_PER_KIND = 5

# Growth tolerances (see the docstring).
RSS_TOL_BYTES = 16 * 1024 * 1024
RSS_TOL_FRACTION = 0.10
FD_TOL = 6
THREAD_TOL = 2
SERIES_TOL = 20  # /metrics sample lines: a label set first seen late (a rare status) is fine, a label per request is not
LOG_LINE = re.compile(r"^\[[^\]]*\] \[(\w+)\] request (\S+) (\S*) (\S*) (\d{3}) (\d+) B ([\d.]+) ms$")


def load(path):
    with open(path, "rb") as f:
        return f.read()


def percentile(values, p):
    """Nearest rank."""
    if not values:
        return None
    s = sorted(values)
    return s[max(0, math.ceil(p / 100.0 * len(s)) - 1)]


def problem_type(resp):
    if resp is None or resp.media_type != "application/problem+json":
        return None
    try:
        t = resp.json().get("type", "")
    except (ValueError, AttributeError):
        return "unparsable-problem"
    return t[len(PROBLEM):] if t.startswith(PROBLEM) else t


# ---------------------------------------------------------------- documents


def tiny_scene(rng, name):
    """1 to 4 objects of 8 to 120 random points in a 40 mm box (some as 2 parts)."""
    objects = []
    for i in range(rng.randint(1, 4)):
        c = [rng.uniform(5, 35), rng.uniform(5, 35), rng.uniform(5, 25)]
        r = rng.uniform(2, 6)

        def cloud(n):
            return [[round(c[k] + rng.uniform(-r, r), 3) for k in range(3)] for _ in range(n)]

        obj = {"name": "o%d" % i, "stiffness": round(rng.uniform(0.1, 5.0), 3)}
        if rng.random() < 0.5:
            obj["max_penetration"] = round(rng.uniform(0.5, 3.0), 3)
        n = rng.choice((8, 20, 60, 120))
        if rng.random() < 0.3:
            obj["parts"] = [{"points": cloud(n)}, {"points": cloud(8)}]
        else:
            obj["points"] = cloud(n)
        objects.append(obj)
    return {"name": name, "objects": objects}


def tiny_plan(rng):
    return {
        "entry_point": [20.0, 20.0, 45.0],
        "start": [20.0, 20.0, 38.0],
        "goal": [round(rng.uniform(5, 35), 2), round(rng.uniform(5, 35), 2), 5.0],
        "bounding_box": {"min": [-10.0, -10.0, -10.0], "max": [50.0, 50.0, 50.0]},
        "degree": rng.choice((3, 4, 5)),
        "steps": rng.choice((20, 40)),
        "optimizer": {"max_evaluations": rng.choice((100, 300, 1000)), "seed": rng.randint(1, 1000)},
    }


def abdomen_plan(rng, base):
    r = copy.deepcopy(base)
    if rng.random() < 0.6:
        # Runs until its time limit: keeps a worker busy for a known time.
        r["steps"] = 50
        r["optimizer"] = {"method": "nelder-mead", "max_evaluations": 10000000, "restarts": 1000,
                          "tolerance": 1e-12, "seed": rng.randint(1, 1000),
                          "time_limit_ms": rng.choice((500, 1000, 1500, 2500, 4000))}
    else:
        r["steps"] = rng.choice((20, 30, 50))
        r["optimizer"] = dict(r["optimizer"], max_evaluations=rng.choice((100, 300, 600, 1200)),
                              seed=rng.randint(1, 1000))
    return r


def evaluate_doc(rng, kind, base):
    if kind == "abdomen":
        s, g = base["start"], base["goal"]
        pts = [s]
        for k in range(1, 5):
            t = k / 5.0
            pts.append([round(s[i] + t * (g[i] - s[i]) + rng.uniform(-10, 10), 3) for i in range(3)])
        pts.append(g)
        return {"entry_point": base["entry_point"], "control_points": pts,
                "steps": rng.choice((50, 100, 200)), "trace": rng.random() < 0.5}
    tips = [[round(rng.uniform(0, 40), 2), round(rng.uniform(0, 40), 2), round(rng.uniform(0, 30), 2)]
            for _ in range(rng.randint(1, 50))]
    return {"entry_point": [20.0, 20.0, 45.0], "tips": tips}


# -------------------------------------------------------------------- state


class Stats:
    def __init__(self):
        self.lock = threading.Lock()
        self.served = collections.Counter()  # (op, status)
        self.errors = collections.Counter()  # (op, status, problem/kind)
        self.error_log = collections.defaultdict(list)
        self.plan_ends = collections.Counter()
        self.contract_checked = 0
        self.notes = collections.Counter()  # tolerated races, reported

    def note(self, op, what):
        with self.lock:
            self.notes[(op, what)] += 1

    def count(self, op, status):
        with self.lock:
            self.served[(op, status)] += 1

    def error(self, op, status, kind, detail):
        key = (op, str(status), kind or "-")
        with self.lock:
            self.errors[key] += 1
            first = self.errors[key] <= ERROR_LOG_PER_KIND
            if first:
                self.error_log[key].append(detail)
        if first:
            sys.stderr.write("soak: ERROR %s %s %s: %s\n" % (op, status, kind, json.dumps(detail)[:1500]))


class World:
    """What the clients know: their scenes and plans, and what they deleted."""

    def __init__(self):
        self.lock = threading.Lock()
        self.scenes = {}  # id -> kind ("abdomen" | "tiny")
        self.plans = {}  # id -> {"scene", "status", "final"}
        self.deleted_scenes = set()  # including the ones being deleted
        self.deleted_plans = set()
        self.recently_deleted_scenes = collections.deque(maxlen=20)
        self.ref_scene = None
        self.queue_value = None  # a multiprocessing.Value, shared with the prober

    @property
    def queue_depth(self):
        return self.queue_value.value

    @queue_depth.setter
    def queue_depth(self, v):
        self.queue_value.value = v

    def scene_gone(self, sid):
        with self.lock:
            return sid in self.deleted_scenes

    def plan_gone(self, pid):
        with self.lock:
            return pid in self.deleted_plans

    def add_scene(self, sid, kind):
        with self.lock:
            self.scenes[sid] = kind

    def pick_scene(self, rng, kind=None):
        with self.lock:
            ids = sorted(s for s, k in self.scenes.items() if kind is None or k == kind)
            sid = rng.choice(ids) if ids else None
            return sid, self.scenes.get(sid)

    def take_scene_for_delete(self, rng):
        with self.lock:
            ids = sorted(self.scenes)
            if len(ids) <= 2:
                return None
            sid = rng.choice(ids)
            del self.scenes[sid]
            self.deleted_scenes.add(sid)
            self.recently_deleted_scenes.append(sid)
            return sid

    def note_plan(self, pid, sid, status, stats):
        """Records a status seen for a plan: (problem if it went back, True if it just ended)."""
        with self.lock:
            if pid in self.deleted_plans:
                return None, False
            p = self.plans.setdefault(pid, {"scene": sid, "status": status, "final": None})
            if p["final"] is not None:
                if status != p["final"]:
                    return "plan was %s, now %s" % (p["final"], status), False
                return None, False
            p["status"] = status
            if status in FINAL:
                p["final"] = status
                stats.plan_ends[status] += 1
                return None, True
        return None, False

    def pick_plan(self, rng, want):
        """want: 'active' (queued/running as last seen), 'final', or 'any'."""
        with self.lock:
            if want == "active":
                # The newest ones: the older a plan the client has not seen end, the likelier it
                # ended already; the newest are the ones still queued or running.
                ids = [p for p, v in self.plans.items() if v["final"] is None][-6:]
            elif want == "final":
                ids = [p for p, v in self.plans.items() if v["final"] is not None]
            else:
                ids = list(self.plans)
        return rng.choice(ids) if ids else None

    def take_plan_for_delete(self, rng):
        with self.lock:
            ids = sorted(p for p, v in self.plans.items() if v["final"] is not None)
            if not ids:
                return None
            pid = rng.choice(ids)
            del self.plans[pid]
            self.deleted_plans.add(pid)
            return pid

    def counts(self):
        with self.lock:
            final = sum(1 for v in self.plans.values() if v["final"] is not None)
            return len(self.scenes), sum(1 for k in self.scenes.values() if k == "abdomen"), final


# ------------------------------------------------------------------- client


class Client(threading.Thread):
    OPS = [
        # (name, weight)
        ("scene_upload_tiny", 4), ("scene_upload_abdomen", 1), ("scene_upload_chunked", 1),
        ("scene_delete", 3), ("scene_get", 5), ("scene_list", 3), ("scene_geometry", 2),
        ("plan_submit", 10), ("plan_submit_wait", 6), ("plan_submit_stale", 1),
        ("plan_get", 10), ("plan_list", 4), ("plan_cancel", 3), ("plan_delete", 5),
        ("sse_follow", 4), ("sse_abandon", 1), ("wait_abandon", 1),
        ("evaluate", 6),
        ("bad_json", 2), ("bad_content_type", 2), ("bad_document", 2), ("oversize", 1),
        ("oversize_chunked", 1), ("bad_chunked", 1), ("bad_query", 2), ("unknown_route", 2),
        ("wrong_method", 2), ("options", 1), ("cut_body", 1), ("bad_request_line", 1),
    ]

    def __init__(self, index, soak):
        super().__init__(name="client-%d" % index, daemon=True)
        self.index = index
        self.soak = soak
        self.rng = random.Random("%s/%d" % (soak.args.seed, index))
        self.http = soak.http
        self.world = soak.world
        self.stats = soak.stats
        self.n = 0
        self.names = [n for n, _ in self.OPS]
        self.weights = [w for _, w in self.OPS]
        self.finished = False

    # -- plumbing

    def rid(self):
        self.n += 1
        return "soak-%d-%d" % (self.index, self.n)

    def remaining(self):
        return self.soak.end_at - time.monotonic()

    def send(self, op, method, path, body=None, content_type="application/json", headers=None, timeout=30.0):
        rid = self.rid()
        hdrs = {"X-Request-Id": rid}
        if headers:
            hdrs.update(headers)
        try:
            resp = self.http.request(method, path, body=body, headers=hdrs, content_type=content_type,
                                     timeout=timeout)
        except Exception as e:  # no answer at all
            self.stats.error(op, "none", "no-response", {"request": "%s %s" % (method, path), "request_id": rid,
                                                          "exception": repr(e)[:500]})
            return None, rid
        return resp, rid

    def check(self, op, method, path, resp, rid, ok, route=None, req_body=None, problem=None):
        """ok: the expected statuses; problem: {status: expected problem type}."""
        if resp is None:
            return False
        self.stats.count(op, resp.status)
        ptype = problem_type(resp)
        detail = None
        kind = ptype
        if resp.status not in ok or resp.status >= 500:
            detail = "unexpected status (expected %s)" % sorted(ok)
        elif problem and resp.status in problem and ptype != problem[resp.status]:
            detail = "problem type %r, expected %r" % (ptype, problem[resp.status])
            kind = "wrong-type:%s" % ptype
        elif resp.header("X-Request-Id") != rid:
            detail = "X-Request-Id %r, sent %r" % (resp.header("X-Request-Id"), rid)
            kind = "request-id"
        elif route and self.rng.random() < self.soak.args.contract_sample:
            try:
                self.soak.contract.check(resp, route, method)
                with self.stats.lock:
                    self.stats.contract_checked += 1
            except AssertionError as e:
                detail = str(e)[:1500]
                kind = "contract"
        if detail is None:
            return True
        self.stats.error(op, resp.status, kind, {
            "request": "%s %s" % (method, path),
            "request_body": (req_body[:300].decode("utf-8", "replace") if isinstance(req_body, bytes)
                             else None),
            "request_id": rid, "problem": detail,
            "answer": "%d %s" % (resp.status, resp.body[:800].decode("utf-8", "replace")),
            "t": round(time.monotonic() - self.soak.t0, 1)})
        return False

    def content_error(self, op, what, detail):
        self.stats.error(op, "-", what, detail)

    # -- the loop

    def run(self):
        try:
            while not self.soak.stop.is_set() and self.remaining() > 0:
                op = self.rng.choices(self.names, self.weights)[0]
                getattr(self, "op_" + op)()
                think = self.rng.expovariate(1.0 / self.soak.args.think_ms) / 1000.0
                self.soak.stop.wait(min(think, 1.0))
        except Exception:
            self.stats.error("client", "-", "exception", {"traceback": traceback.format_exc()[-3000:]})
        finally:
            self.finished = True

    # -- scenes

    def upload(self, op, body, kind, chunked=False):
        s_count, a_count, _ = self.world.counts()
        if s_count >= MAX_SCENES or (kind == "abdomen" and a_count >= MAX_ABDOMENS):
            return self.op_scene_delete()
        if chunked:
            resp, rid = self.send_chunked(op, "/v1/scenes", body)
        else:
            resp, rid = self.send(op, "POST", "/v1/scenes", body=body)
        if self.check(op, "POST", "/v1/scenes", resp, rid, {201}, route="/v1/scenes", req_body=body):
            sid = resp.json()["id"]
            if resp.header("Location") != "/v1/scenes/" + sid:
                self.content_error(op, "location", {"location": resp.header("Location"), "id": sid})
            self.world.add_scene(sid, kind)

    def op_scene_upload_tiny(self):
        self.upload("scene_upload_tiny", dumps(tiny_scene(self.rng, "soak-tiny")), "tiny")

    def op_scene_upload_abdomen(self):
        self.upload("scene_upload_abdomen", self.soak.abdomen_bytes, "abdomen")

    def op_scene_upload_chunked(self):
        self.upload("scene_upload_chunked", dumps(tiny_scene(self.rng, "soak-chunked")), "tiny", chunked=True)

    def op_scene_delete(self):
        sid = self.world.take_scene_for_delete(self.rng)
        if sid is None:
            return self.op_scene_upload_tiny()
        path = "/v1/scenes/" + sid
        resp, rid = self.send("scene_delete", "DELETE", path)
        self.check("scene_delete", "DELETE", path, resp, rid, {204}, route="/v1/scenes/{id}")

    def op_scene_get(self):
        sid, kind = self.world.pick_scene(self.rng)
        if sid is None:
            return self.op_scene_upload_tiny()
        path = "/v1/scenes/" + sid + ("?include=points" if kind == "tiny" and self.rng.random() < 0.5 else "")
        resp, rid = self.send("scene_get", "GET", path)
        ok = {200, 404} if self.world.scene_gone(sid) else {200}
        self.check("scene_get", "GET", path, resp, rid, ok, route="/v1/scenes/{id}")

    def op_scene_geometry(self):
        sid, _ = self.world.pick_scene(self.rng)
        if sid is None:
            return self.op_scene_upload_tiny()
        path = "/v1/scenes/%s/geometry" % sid
        resp, rid = self.send("scene_geometry", "GET", path)
        ok = {200, 404} if self.world.scene_gone(sid) else {200}
        if self.check("scene_geometry", "GET", path, resp, rid, ok) and resp.status == 200:
            etag = resp.header("ETag")
            resp2, rid2 = self.send("scene_geometry", "GET", path, headers={"If-None-Match": etag})
            ok = {304, 404} if self.world.scene_gone(sid) else {304}
            self.check("scene_geometry", "GET", path, resp2, rid2, ok)

    def op_scene_list(self):
        path = "/v1/scenes?limit=%d" % self.rng.choice((1, 5, 50))
        resp, rid = self.send("scene_list", "GET", path)
        if self.check("scene_list", "GET", path, resp, rid, {200}, route="/v1/scenes"):
            token = resp.json().get("next_page_token")
            if token is not None and self.rng.random() < 0.5:
                path2 = path + "&page_token=" + token
                resp, rid = self.send("scene_list", "GET", path2)
                self.check("scene_list", "GET", path2, resp, rid, {200}, route="/v1/scenes")

    # -- plans

    def plan_doc(self):
        # Mostly the abdomen, whose plans take long enough to keep the workers busy.
        sid, kind = self.world.pick_scene(self.rng, "abdomen" if self.rng.random() < 0.7 else None)
        if sid is None:
            sid, kind = self.world.ref_scene, "abdomen"
        doc = abdomen_plan(self.rng, self.soak.abdomen_request) if kind == "abdomen" else tiny_plan(self.rng)
        doc["scene_id"] = sid
        return sid, doc

    def queue_full(self):
        # Two below the limit: the depth read is up to a probe interval old, and a 429
        # costs its Retry-After (5 s) of this thread's time.
        return self.world.queue_depth >= QUEUE_LIMIT - 2

    def submit(self, op, wait=None, stale=False):
        if self.queue_full() and not stale:
            return self.op_plan_get()
        sid, doc = self.plan_doc()
        if stale:
            with self.world.lock:
                gone = list(self.world.recently_deleted_scenes)
            if not gone:
                return self.op_plan_get()
            sid = self.rng.choice(gone)
            doc["scene_id"] = sid
        path = "/v1/plans" + ("?wait=%g" % wait if wait is not None else "")
        body = dumps(doc)
        resp, rid = self.send(op, "POST", path, body=body, timeout=(wait or 0) + 30)
        ok = {202, 429} | ({200} if wait is not None else set())
        problem = {429: "queue-full"}
        if self.world.scene_gone(sid):
            ok |= {409, 422}
            problem[409] = "conflict"
            problem[422] = "validation"
        if stale:
            ok = {422}
        if not self.check(op, "POST", path, resp, rid, ok, route="/v1/plans", req_body=body, problem=problem):
            return
        if resp.status == 429:
            ra = resp.header("Retry-After")
            if ra is None or not ra.isdigit():
                self.content_error(op, "retry-after", {"request_id": rid, "retry_after": ra})
                ra = "1"
            self.soak.stop.wait(min(int(ra), max(0.0, self.remaining())))
            return
        if resp.status == 422:
            pointers = [e.get("pointer") for e in resp.json().get("errors", [])]
            if pointers != ["/scene_id"]:
                self.content_error(op, "422-pointer", {"request_id": rid, "pointers": pointers})
            return
        if resp.status == 409:
            return
        plan = resp.json()
        if resp.status == 200 and plan["status"] not in FINAL:
            self.content_error(op, "wait-200-unfinished", {"request_id": rid, "status": plan["status"]})
        self.observe(op, plan, rid)

    def observe(self, op, plan, rid):
        problem, ended = self.world.note_plan(plan["id"], plan["scene_id"], plan["status"], self.stats)
        if problem:
            self.content_error(op, "status-regressed", {"request_id": rid, "plan": plan["id"], "problem": problem})
        if ended and plan["status"] == "failed":
            # The soak's plans are all valid and within their limits: none may fail. A plan
            # whose scene is deleted is documented to end `cancelled`.
            self.content_error(op, "plan-failed", {"request_id": rid, "plan": plan["id"],
                                                   "error": plan.get("error")})

    def op_plan_submit(self):
        self.submit("plan_submit")

    def op_plan_submit_wait(self):
        wait = self.rng.choice((0.5, 2, 5))
        self.submit("plan_submit_wait", wait=min(wait, max(0.1, self.remaining())))

    def op_plan_submit_stale(self):
        self.submit("plan_submit_stale", stale=True)

    def op_plan_get(self):
        pid = self.world.pick_plan(self.rng, "any")
        if pid is None:
            return self.op_scene_list()
        path = "/v1/plans/" + pid
        resp, rid = self.send("plan_get", "GET", path)
        ok = {200, 404} if self.world.plan_gone(pid) else {200}
        if self.check("plan_get", "GET", path, resp, rid, ok, route="/v1/plans/{id}") and resp.status == 200:
            self.observe("plan_get", resp.json(), rid)

    def op_plan_list(self):
        status = self.rng.choice(STATES)
        path = "/v1/plans?status=%s&limit=%d" % (status, self.rng.choice((5, 50, 200)))
        sid = None
        if self.rng.random() < 0.3:
            sid, _ = self.world.pick_scene(self.rng)
            if sid:
                path += "&scene_id=" + sid
        resp, rid = self.send("plan_list", "GET", path)
        if not self.check("plan_list", "GET", path, resp, rid, {200}, route="/v1/plans"):
            return
        for item in resp.json()["items"]:
            if item["status"] != status:
                # The filter reads the live status; a plan may still move on
                # between the filter and the item's serialisation, but only
                # forward, never from a final state.
                if status in FINAL or STATES.index(item["status"]) < STATES.index(status):
                    self.content_error("plan_list", "status-filter", {"request_id": rid, "filter": status,
                                                                      "item": item["id"],
                                                                      "item_status": item["status"]})
            if sid and item["scene_id"] != sid:
                self.content_error("plan_list", "scene-filter", {"request_id": rid, "item": item["id"]})
            # Adopt plans whose submitter went away (wait_abandon), so they get deleted.
            with self.world.lock:
                known = item["id"] in self.world.plans or item["id"] in self.world.deleted_plans
            if not known and item["id"] != self.soak.ref_plan:
                self.world.note_plan(item["id"], item["scene_id"], item["status"], self.stats)

    def op_plan_cancel(self):
        pid = self.world.pick_plan(self.rng, "active")
        if pid is None:
            return self.op_plan_submit()
        path = "/v1/plans/" + pid
        # A plan that ended meanwhile is removed (204): it then counts as deleted.
        with self.world.lock:
            self.world.deleted_plans.add(pid)
            p = self.world.plans.pop(pid, None)
        resp, rid = self.send("plan_cancel", "DELETE", path)
        if self.check("plan_cancel", "DELETE", path, resp, rid, {202, 204}, route="/v1/plans/{id}"):
            if resp.status == 202 and p is not None:
                with self.world.lock:
                    self.world.deleted_plans.discard(pid)
                    self.world.plans[pid] = p
                plan = resp.json()
                if plan["status"] in ("succeeded", "failed"):
                    # The plan ended between the cancel's look-up and its answer: cancelling is
                    # cooperative (one cost evaluation), so the last one may finish the plan. The
                    # answer tells the truth; counted, not an error.
                    self.stats.note("plan_cancel", "202-ended-meanwhile:" + plan["status"])
                elif plan["status"] not in ("running", "cancelled"):
                    # Queued plans are cancelled at once; running ones go on for one evaluation.
                    self.content_error("plan_cancel", "cancel-status", {"request_id": rid, "status": plan["status"]})
                self.observe("plan_cancel", plan, rid)

    def op_plan_delete(self):
        pid = self.world.take_plan_for_delete(self.rng)
        if pid is None:
            return self.op_plan_submit()
        path = "/v1/plans/" + pid
        resp, rid = self.send("plan_delete", "DELETE", path)
        if self.check("plan_delete", "DELETE", path, resp, rid, {204}, route="/v1/plans/{id}"):
            resp, rid = self.send("plan_get", "GET", path)
            self.check("plan_get", "GET", path, resp, rid, {404}, route="/v1/plans/{id}",
                       problem={404: "not-found"})

    def op_sse_follow(self):
        pid = self.world.pick_plan(self.rng, "active")
        if pid is None:
            return self.op_plan_submit()
        path = "/v1/plans/%s/events" % pid
        rid = self.rid()
        deadline = time.monotonic() + 40.0
        try:
            conn, resp = self.http.open_stream(path, headers={"X-Request-Id": rid}, timeout=15.0)
        except Exception as e:
            return self.stats.error("sse_follow", "none", "no-response", {"request": path, "request_id": rid,
                                                                          "exception": repr(e)})
        try:
            if resp.status != 200:
                r = Response(resp.status, resp.getheaders(), resp.read(), 0.0)
                ok = {200, 404} if self.world.plan_gone(pid) else {200}
                self.check("sse_follow", "GET", path, r, rid, ok)
                return
            self.stats.count("sse_follow", 200)
            try:
                events, closed = read_sse(resp, deadline)
            except Exception as e:
                return self.content_error("sse_follow", "sse-read", {"request_id": rid, "exception": repr(e)})
        finally:
            conn.close()
        names = [e["event"] for e in events]
        if not closed or not names or names[-1] != "end" or names.count("end") != 1 \
                or any(n not in ("progress", "end") for n in names):
            return self.content_error("sse_follow", "sse-stream", {"request_id": rid, "plan": pid, "closed": closed,
                                                                  "events": names[-10:]})
        try:
            for e in events:
                self.soak.contract.check_event(e["event"], e["data"])
            end = strict_json(events[-1]["data"])
        except (AssertionError, ValueError) as e:
            return self.content_error("sse_follow", "sse-event", {"request_id": rid, "error": str(e)[:800]})
        if end.get("id") != pid or end.get("status") not in FINAL:
            return self.content_error("sse_follow", "sse-end", {"request_id": rid, "end": end})
        plan = {"id": pid, "scene_id": None, "status": end["status"]}
        self.observe("sse_follow", plan, rid)

    def op_sse_abandon(self):
        pid = self.world.pick_plan(self.rng, "any")
        if pid is None:
            return self.op_plan_submit()
        path = "/v1/plans/%s/events" % pid
        rid = self.rid()
        try:
            conn, resp = self.http.open_stream(path, headers={"X-Request-Id": rid}, timeout=5.0)
            self.stats.count("sse_abandon", resp.status)
            ok = {200, 404} if self.world.plan_gone(pid) else {200}
            if resp.status not in ok:
                self.stats.error("sse_abandon", resp.status, problem_type(
                    Response(resp.status, resp.getheaders(), resp.read(), 0)), {"request": path, "request_id": rid})
            elif resp.status == 200:
                resp.fp.readline()  # the first line, then go away mid-stream
            conn.close()
        except Exception as e:
            self.stats.error("sse_abandon", "none", "no-response", {"request": path, "request_id": rid,
                                                                    "exception": repr(e)})

    def raw(self, op, data, hold=0.0):
        """Sends raw bytes and closes (a client that goes away); True if the connection worked."""
        try:
            s = socket.create_connection((self.http.host, self.http.port), timeout=10)
            try:
                s.sendall(data)
                if hold:
                    time.sleep(hold)
            finally:
                s.close()
            self.stats.count(op, "dropped")
        except OSError as e:
            self.stats.error(op, "none", "no-connection", {"exception": repr(e)})

    def op_bad_request_line(self):
        """A method no route has, as a client may send: 400 (or 405/501), never a broken /metrics."""
        method = self.rng.choice(("SOAK%d" % self.rng.randint(0, 10 ** 6), "BREW", 'GE"T', "G\\ET"))
        rid = self.rid()
        data = ("%s /v1/plans HTTP/1.1\r\nHost: x\r\nX-Request-Id: %s\r\nContent-Length: 0\r\n\r\n"
                % (method, rid)).encode()
        try:
            with socket.create_connection((self.http.host, self.http.port), timeout=10) as sock:
                sock.sendall(data)
                head = sock.recv(4096).split(b"\r\n")[0].decode("latin-1")
        except OSError as e:
            return self.stats.error("bad_request_line", "none", "no-response", {"request": method, "exception": repr(e)})
        m = re.match(r"HTTP/1\.1 (\d{3}) ", head)
        status = int(m.group(1)) if m else "garbled"
        self.stats.count("bad_request_line", status)
        if status not in (400, 405, 501):
            self.stats.error("bad_request_line", status, "-", {"request": "%s /v1/plans" % method, "request_id": rid,
                                                               "answer": head})

    def op_wait_abandon(self):
        if self.queue_full():
            return self.op_plan_get()
        _, doc = self.plan_doc()
        body = dumps(doc)
        head = ("POST /v1/plans?wait=5 HTTP/1.1\r\nHost: x\r\nX-Request-Id: %s\r\nContent-Type: application/json\r\n"
                "Content-Length: %d\r\n\r\n" % (self.rid(), len(body))).encode()
        self.raw("wait_abandon", head + body, hold=0.2)

    def op_cut_body(self):
        body = dumps(tiny_scene(self.rng, "soak-cut"))
        head = ("POST /v1/scenes HTTP/1.1\r\nHost: x\r\nX-Request-Id: %s\r\nContent-Type: application/json\r\n"
                "Content-Length: %d\r\n\r\n" % (self.rid(), len(body) + 100)).encode()
        self.raw("cut_body", head + body[: len(body) // 2])

    # -- evaluate

    def op_evaluate(self):
        sid, kind = self.world.pick_scene(self.rng)
        if sid is None:
            sid, kind = self.world.ref_scene, "abdomen"
        body = dumps(evaluate_doc(self.rng, kind, self.soak.abdomen_request))
        path = "/v1/scenes/%s/evaluate" % sid
        resp, rid = self.send("evaluate", "POST", path, body=body)
        ok = {200, 404} if self.world.scene_gone(sid) else {200}
        self.check("evaluate", "POST", path, resp, rid, ok, route="/v1/scenes/{id}/evaluate", req_body=body)

    # -- garbage

    def post_targets(self):
        """(path, route, scene id the path names or None)."""
        sid, _ = self.world.pick_scene(self.rng)
        sid = sid or self.world.ref_scene
        return [("/v1/scenes", "/v1/scenes", None), ("/v1/plans", "/v1/plans", None),
                ("/v1/scenes/%s/evaluate" % sid, "/v1/scenes/{id}/evaluate", sid)]

    def gone_by_now(self, sid):
        """Whether the scene a request named was deleted by the time its answer came
        (another client may delete it while the request is on its way)."""
        return sid is not None and self.world.scene_gone(sid)

    def op_bad_json(self):
        path, route, sid = self.rng.choice(self.post_targets())
        body = self.rng.choice((b'{"objects": [', b"\xff\xfe{}", b'{"a": 1}}', b"", b"[1, 2,]", b"nul",
                                b'{"objects": [{"name": "a" "stiffness": 1}]}'))
        resp, rid = self.send("bad_json", "POST", path, body=body)
        # The evaluate route looks up the scene first: a deleted one is a 404.
        ok = {400, 404} if self.gone_by_now(sid) else {400}
        self.check("bad_json", "POST", path, resp, rid, ok, route=route, req_body=body,
                   problem={400: "malformed-json"})

    def op_bad_content_type(self):
        path, route, sid = self.rng.choice(self.post_targets())
        ctype = self.rng.choice(("text/plain", "application/x-www-form-urlencoded", None, "application/jsonx",
                                 "multipart/form-data; boundary=x"))
        resp, rid = self.send("bad_content_type", "POST", path, body=b"{}", content_type=ctype)
        ok = {415, 404} if self.gone_by_now(sid) else {415}
        self.check("bad_content_type", "POST", path, resp, rid, ok, route=route,
                   problem={415: "unsupported-media-type"})

    def op_bad_document(self):
        sid, kind = self.world.pick_scene(self.rng)
        sid = sid or self.world.ref_scene
        plan = tiny_plan(self.rng)
        plan["scene_id"] = self.world.ref_scene
        choices = [
            ("/v1/scenes", "/v1/scenes", {"objects": [{"name": "a", "stiffness": -1, "points": [[0, 0, 0]]}]}),
            ("/v1/scenes", "/v1/scenes", {"objects": []}),
            ("/v1/scenes", "/v1/scenes", b'{"objects": [{"name": "a", "stiffness": 1e400, "points": '
                                         b'[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]}]}'),
            ("/v1/scenes", "/v1/scenes", b'{"name": "a", "name": "b", "objects": []}'),
            ("/v1/plans", "/v1/plans", dict(plan, degree=0)),
            ("/v1/plans", "/v1/plans", dict(plan, steps=-3, colour="red")),
            ("/v1/plans", "/v1/plans", {"entry_point": [0, 0, 0]}),
            ("/v1/scenes/%s/evaluate" % sid, "/v1/scenes/{id}/evaluate", {"control_points": [[0, 0, 0], [1, 1, 1]]}),
            ("/v1/scenes/%s/evaluate" % sid, "/v1/scenes/{id}/evaluate",
             {"entry_point": [0, 0, 0], "tips": [[0, 0, 0]], "steps": 10}),
        ]
        path, route, doc = self.rng.choice(choices)
        body = doc if isinstance(doc, bytes) else dumps(doc)
        resp, rid = self.send("bad_document", "POST", path, body=body)
        ok = {422, 404} if "evaluate" in path and self.gone_by_now(sid) else {422}
        self.check("bad_document", "POST", path, resp, rid, ok, route=route, req_body=body,
                   problem={422: "validation"})

    def op_oversize(self):
        path, route, sid = self.rng.choice(self.post_targets())
        body = self.soak.oversize_body
        resp, rid = self.send("oversize", "POST", path, body=body)
        ok = {413, 404} if self.gone_by_now(sid) else {413}
        self.check("oversize", "POST", path, resp, rid, ok, route=route)

    def send_chunked(self, op, path, body, chunk=16384):
        rid = self.rid()
        conn = http.client.HTTPConnection(self.http.host, self.http.port, timeout=30)
        try:
            try:
                conn.request("POST", path, body=(body[i:i + chunk] for i in range(0, len(body), chunk)),
                             headers={"Content-Type": "application/json", "X-Request-Id": rid},
                             encode_chunked=True)
            except (BrokenPipeError, ConnectionResetError):
                pass  # answered early (413): the answer is still to be read
            r = conn.getresponse()
            return Response(r.status, r.getheaders(), r.read(), 0.0), rid
        except Exception as e:
            self.stats.error(op, "none", "no-response", {"request": "POST %s (chunked)" % path, "request_id": rid,
                                                         "exception": repr(e)})
            return None, rid
        finally:
            conn.close()

    def op_oversize_chunked(self):
        path, route, sid = self.rng.choice(self.post_targets())
        resp, rid = self.send_chunked("oversize_chunked", path, self.soak.oversize_body, chunk=65536)
        ok = {413, 404} if self.gone_by_now(sid) else {413}
        self.check("oversize_chunked", "POST", path, resp, rid, ok, route=route)

    def op_bad_chunked(self):
        path, route, sid = self.rng.choice(self.post_targets())
        resp, rid = self.send_chunked("bad_chunked", path, b'{"objects": [{"name": ' + b" " * 3000, chunk=500)
        ok = {400, 404} if self.gone_by_now(sid) else {400}
        self.check("bad_chunked", "POST", path, resp, rid, ok, route=route, problem={400: "malformed-json"})

    def op_bad_query(self):
        ref = self.world.ref_scene
        choices = [
            ("GET", "/v1/plans?status=bogus", None, "/v1/plans"),
            ("GET", "/v1/plans?limit=0", None, "/v1/plans"),
            ("GET", "/v1/plans?limit=abc", None, "/v1/plans"),
            ("GET", "/v1/scenes?limit=201", None, "/v1/scenes"),
            ("GET", "/v1/scenes?page_token=xyz", None, "/v1/scenes"),
            ("GET", "/v1/scenes/%s?include=everything" % ref, None, "/v1/scenes/{id}"),
            ("POST", "/v1/plans?wait=-1", dumps(dict(tiny_plan(self.rng), scene_id=ref)), "/v1/plans"),
            ("POST", "/v1/plans?wait=soon", dumps(dict(tiny_plan(self.rng), scene_id=ref)), "/v1/plans"),
        ]
        method, path, body, route = self.rng.choice(choices)
        resp, rid = self.send("bad_query", method, path, body=body)
        self.check("bad_query", method, path, resp, rid, {400}, route=route, problem={400: "bad-request"})

    def op_unknown_route(self):
        hexid = "%032x" % self.rng.getrandbits(128)
        choices = [
            ("GET", "/v1/nope"), ("POST", "/v1/scenes/sc_%s/evaluatex" % hexid), ("GET", "/v2/plans"),
            ("GET", "/v1/plans/pl_%s" % hexid), ("DELETE", "/v1/scenes/sc_%s" % hexid),
            ("GET", "/v1/plans/pl_%s/events" % hexid), ("DELETE", "/v1/plans/pl_%s" % hexid),
            ("GET", "/v1/scenes/%s/../../etc/passwd" % hexid), ("GET", "/nothing-here"),
        ]
        method, path = self.rng.choice(choices)
        resp, rid = self.send("unknown_route", method, path)
        self.check("unknown_route", method, path, resp, rid, {404}, problem={404: "not-found"})

    def op_wrong_method(self):
        pid = self.soak.ref_plan
        choices = [
            ("PUT", "/v1/scenes"), ("DELETE", "/v1/plans"), ("POST", "/v1/plans/" + pid),
            ("PATCH", "/v1/scenes/" + self.world.ref_scene), ("POST", "/v1/plans/%s/events" % pid),
            ("PUT", "/healthz"), ("POST", "/metrics"), ("GET", "/v1/scenes/%s/evaluate" % self.world.ref_scene),
        ]
        method, path = self.rng.choice(choices)
        resp, rid = self.send("wrong_method", method, path)
        if self.check("wrong_method", method, path, resp, rid, {405}, problem={405: "method-not-allowed"}):
            if not resp.header("Allow"):
                self.content_error("wrong_method", "no-allow", {"request": "%s %s" % (method, path), "request_id": rid})

    def op_options(self):
        path = self.rng.choice(("/v1/plans", "/v1/scenes", "/v1/plans/" + self.soak.ref_plan, "/healthz"))
        resp, rid = self.send("options", "OPTIONS", path)
        if self.check("options", "OPTIONS", path, resp, rid, {204}) and not resp.header("Allow"):
            self.content_error("options", "no-allow", {"request": path, "request_id": rid})


# ------------------------------------------------------------------ prober


def probe_process(base_url, path, ref_body, interval, stop, queue_depth, out):
    """Times GET path in a process of its own: in the clients' process the GIL, shared
    with a dozen busy threads, would add its own milliseconds to every reading."""
    http = Http(base_url, timeout=30)
    probes, errors, served = [], [], collections.Counter()
    keep = None
    n = 0

    def busy_now(send):
        r = send("GET", "/metrics")
        m, q = BUSY_RE.search(r.body), QUEUE_RE.search(r.body)
        if q:
            queue_depth.value = float(q.group(1))
        return float(m.group(1)) if m else -1

    while not stop.wait(interval):
        n += 1
        try:
            if keep is None:
                keep = http.keep_alive()
            send = keep[0]
            b0 = busy_now(send)
            if n % 2:
                t = time.monotonic()
                r = send("GET", path)
                dt = time.monotonic() - t
                mode = "keep-alive"
            else:
                r = http.request("GET", path, timeout=30)
                dt, mode = r.elapsed, "fresh"
            b1 = busy_now(send)
        except Exception as e:
            if keep is not None:
                keep[1]()
            keep = None
            # The server closes a keep-alive connection after its idle timeout or its
            # request count; the next request on it fails and a new one is made.
            if isinstance(e, (http_client_closed())):
                served["reconnect"] += 1
            else:
                errors.append(("probe", "none", "no-response", {"exception": repr(e)}))
            continue
        served[r.status] += 1
        if r.status != 200 or r.body != ref_body:
            errors.append(("probe", r.status, "probe-body",
                           {"request": path, "answer": r.body[:300].decode("utf-8", "replace")}))
            continue
        probes.append((time.monotonic(), mode, b0 >= 2 and b1 >= 2, dt))
    if keep is not None:
        keep[1]()
    out.send({"probes": probes, "errors": errors, "served": dict(served)})
    out.close()


def http_client_closed():
    return (http.client.RemoteDisconnected, ConnectionResetError, BrokenPipeError)


# ------------------------------------------------------------------- the run


def proc_sample(pid):
    out = {}
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                out["rss"] = int(line.split()[1]) * 1024
            elif line.startswith("Threads:"):
                out["threads"] = int(line.split()[1])
    out["fds"] = len(os.listdir("/proc/%d/fd" % pid))
    return out


class Soak:
    def __init__(self, args):
        self.args = args
        self.stats = Stats()
        self.world = World()
        self.stop = threading.Event()
        self.contract = Contract()
        self.samples = []
        self.probes = []  # (monotonic t, mode, both_busy, seconds)
        self.mp = multiprocessing.get_context("spawn")
        self.world.queue_value = self.mp.Value("d", 0.0, lock=False)
        self.failures = []
        self.health_failures = []
        self.abdomen_bytes = load(EXAMPLE_SCENE)
        self.abdomen_request = strict_json(load(EXAMPLE_REQUEST))
        # Valid JSON that only the length makes wrong: 413 must come first.
        pad = MAX_BODY + 256 * 1024
        self.oversize_body = b'{"objects": [], "name": "' + b"x" * pad + b'"}'

    def sample(self, phase):
        t = time.monotonic() - self.t0
        s = {"t": round(t, 1), "phase": phase}
        try:
            s.update(proc_sample(self.server.proc.pid))
        except OSError:
            s["gone"] = True
        try:
            h = self.http.request("GET", "/healthz", timeout=10)
            s["healthz"] = h.status
        except Exception as e:
            s["healthz"] = repr(e)
        if s["healthz"] != 200 and phase != "stopped":
            self.health_failures.append(s)
        try:
            m = self.http.request("GET", "/metrics", timeout=10)
        except Exception as e:
            m = None
            s["metrics_error"] = repr(e)
            self.stats.error("sampler", "none", "no-response", {"request": "GET /metrics", "exception": repr(e)})
        if m is not None:
            s["series"] = sum(1 for l in m.body.splitlines() if l and not l.startswith(b"#"))
            try:
                _, samples = parse_metrics(m.body.decode("utf-8"))
                s["busy"] = metric_sum(samples, "mirsplan_workers_busy")
                s["queue"] = metric_sum(samples, "mirsplan_queue_depth")
                s["plans"] = {st: metric_sum(samples, "mirsplan_plans", status=st) for st in STATES}
                s["scene_cache_bytes"] = metric_sum(samples, "mirsplan_scene_cache_bytes")
            except (AssertionError, UnicodeDecodeError, ValueError) as e:
                # A scraper would drop the whole scrape.
                s["metrics_error"] = str(e)[:300]
                self.stats.error("sampler", m.status, "metrics-unparsable", {"request": "GET /metrics",
                                                                             "error": str(e)[:500]})
                b, q = BUSY_RE.search(m.body), QUEUE_RE.search(m.body)
                s["busy"] = float(b.group(1)) if b else -1
                s["queue"] = float(q.group(1)) if q else -1
            if s.get("queue", -1) >= 0:
                self.world.queue_depth = s["queue"]
        self.samples.append(s)
        return s

    def sampler(self):
        while not self.stop.wait(self.args.sample_seconds):
            if self.server.proc.poll() is not None:
                self.failures.append("the server exited during the run (code %s)" % self.server.proc.returncode)
                self.stop.set()
                return
            phase = "warmup" if time.monotonic() < self.warm_at else "load"
            self.sample(phase)

    def setup(self):
        """The reference scene and finished plan that the prober reads."""
        r = self.http.request("POST", "/v1/scenes", body=self.abdomen_bytes)
        assert r.status == 201, r
        self.world.ref_scene = r.json()["id"]
        req = dict(self.abdomen_request, scene_id=self.world.ref_scene)
        r = self.http.request("POST", "/v1/plans?wait=60", body=req)
        assert r.status == 200 and r.json()["status"] == "succeeded", r
        self.ref_plan = r.json()["id"]
        r = self.http.request("GET", "/v1/plans/" + self.ref_plan)
        assert r.status == 200, r
        self.ref_body = r.body

    def run(self):
        a = self.args
        self.tmp = tempfile.mkdtemp(prefix="mirsplan-soak-")
        log_path = os.path.join(self.tmp, "server.log")
        server_args = ["--port", "0", "--workers", "2", "--data-dir", os.path.join(self.tmp, "data"),
                       "--max-body-bytes", str(MAX_BODY), "--queue-limit", str(QUEUE_LIMIT),
                       "--shutdown-grace-seconds", "2", "--no-web"]
        self.server = ServerProcess(a.server, server_args, log_path)
        self.t0 = time.monotonic()
        print("soak: %s %s" % (a.server, " ".join(server_args)), flush=True)
        self.server.start()
        print("soak: server at %s (pid %d), log %s" % (self.server.base_url, self.server.proc.pid, log_path),
              flush=True)
        self.http = Http(self.server.base_url, timeout=60)
        exit_code = None
        try:
            self.setup()
            self.sample("start")
            start = time.monotonic()
            self.warm_at = start + a.warmup
            self.end_at = start + a.duration
            probe_stop = self.mp.Event()
            probe_in, probe_out = self.mp.Pipe(duplex=False)
            prober = self.mp.Process(target=probe_process, name="prober", daemon=True,
                                     args=(self.server.base_url, "/v1/plans/" + self.ref_plan, self.ref_body,
                                           a.probe_interval, probe_stop, self.world.queue_value, probe_out))
            prober.start()
            threads = [threading.Thread(target=self.sampler, name="sampler", daemon=True)]
            clients = [Client(i, self) for i in range(a.threads)]
            for t in threads + clients:
                t.start()
            warm_sampled = False
            while time.monotonic() < self.end_at and not self.stop.is_set():
                time.sleep(0.5)
                if not warm_sampled and time.monotonic() >= self.warm_at:
                    warm_sampled = True
                    self.sample("after-warmup")
                    print("soak: warm-up over at %.0f s" % (time.monotonic() - self.t0), flush=True)
            self.end_sample = self.sample("end") if self.server.proc.poll() is None else None
            self.stop.set()
            probe_stop.set()
            if probe_in.poll(40):
                got = probe_in.recv()
                self.probes = got["probes"]
                for e in got["errors"]:
                    self.stats.error(*e)
                for status, n in got["served"].items():
                    self.stats.served[("probe", status)] += n
            else:
                self.failures.append("the prober did not report within 40 s of the end")
            prober.join(10)
            if prober.is_alive():
                prober.kill()
            for t in clients + threads:
                t.join(max(1.0, 70.0 - (time.monotonic() - self.end_at)))
            hung = [t.name for t in clients + threads if t.is_alive()]
            if hung:
                self.failures.append("threads still running 70 s after the end: %s" % hung)
            if self.server.proc.poll() is not None:
                self.failures.append("the server exited during the run (code %s)" % self.server.proc.returncode)
            else:
                time.sleep(3)  # let cancelled plans and dropped connections settle
                self.idle_sample = self.sample("idle")
        finally:
            exit_code = self.server.stop(timeout=30)
        if exit_code != 0:
            self.failures.append("mirsplan-server exited %r on SIGTERM (expected 0)" % exit_code)
        return self.report(exit_code)

    # -- the report

    def growth(self):
        post = [s for s in self.samples if s["phase"] in ("after-warmup", "load", "end") and "rss" in s]
        out = {}
        if len(post) < 8:
            self.failures.append("only %d samples after the warm-up: too few to judge growth" % len(post))
            return out
        q = max(2, len(post) // 4)
        first, last = post[:q], post[-q:]
        for key, tol in (("rss", None), ("fds", FD_TOL), ("threads", THREAD_TOL), ("series", SERIES_TOL)):
            if any(key not in s for s in first + last):
                continue
            m1 = max(s[key] for s in first)
            m4 = max(s[key] for s in last)
            allowed = tol if tol is not None else RSS_TOL_BYTES + RSS_TOL_FRACTION * m1
            out[key] = {"first_quarter_max": m1, "last_quarter_max": m4, "growth": m4 - m1,
                        "tolerance": allowed, "samples_per_quarter": q, "ok": m4 - m1 <= allowed}
            if m4 - m1 > allowed:
                self.failures.append("%s grew after the warm-up: max %s over the first quarter, %s over the last "
                                     "(tolerance %s)" % (key, m1, m4, int(allowed)))
        return out

    def latency(self):
        out = {}
        for label, pick in (("both_busy", lambda p: p[2]), ("not_both_busy", lambda p: not p[2]),
                            ("all", lambda p: True)):
            for mode in ("keep-alive", "fresh", "any"):
                v = [p[3] * 1000 for p in self.probes
                     if pick(p) and (mode == "any" or p[1] == mode) and p[0] >= self.warm_at]
                out["%s/%s" % (label, mode)] = {"n": len(v), "p50_ms": percentile(v, 50), "p99_ms": percentile(v, 99),
                                                "max_ms": max(v) if v else None}
        return out

    def scan_log(self):
        """The server's own view: request lines no client could have caused (an empty method, a
        duration longer than the run) are errors; warn/error lines are counted and shown."""
        levels = collections.Counter()
        shown = collections.defaultdict(list)
        limit_ms = (time.monotonic() - self.t0 + 60) * 1000
        try:
            f = open(self.server.log_path, "rb")
        except OSError:
            return {}
        # The server logs a request it could not parse as "other -". The soak
        # sends such requests itself (op_bad_request_line), one line each: more
        # of them are answers to bytes no client meant as a request, e.g. the
        # rest of a body the server refused (the smuggling finding).
        with self.stats.lock:
            bad_lines_sent = sum(n for (op, _), n in self.stats.served.items() if op == "bad_request_line")
        unparsed = []
        with f:
            for raw in f:
                line = raw.decode("utf-8", "replace").rstrip("\n")
                m = LOG_LINE.match(line)
                if m:
                    method, path, ms = m.group(3), m.group(4), float(m.group(7))
                    if method == "" or ms > limit_ms:
                        kind = "empty-method" if method == "" else "duration-past-run"
                        self.stats.error("server_log", m.group(5), kind, {"log": line})
                    if method == "other" and path == "-":
                        unparsed.append(line)
                    continue
                lm = re.match(r"^\[[^\]]*\] \[(\w+)\] (.*)$", line)
                level = lm.group(1) if lm else "unformatted"
                levels[level] += 1
                if level not in ("info", "debug") and len(shown[level]) < 10:
                    shown[level].append(line[:400])
        for line in unparsed[bad_lines_sent:]:
            self.stats.error("server_log", "-", "unparsed-request-no-client-sent", {"log": line})
        return {"levels": dict(levels), "first": dict(shown), "unparsed_requests": len(unparsed),
                "bad_request_lines_sent": bad_lines_sent}

    def log_lines(self, rid):
        try:
            with open(self.server.log_path, "rb") as f:
                key = (" %s " % rid).encode()
                return [l.decode("utf-8", "replace").rstrip("\n") for l in f if key in l][:10]
        except OSError:
            return []

    def report(self, exit_code):
        st = self.stats
        log_scan = self.scan_log()
        if st.errors:
            self.failures.append("%d unexpected answers or errors (%d kinds)" % (sum(st.errors.values()),
                                                                                  len(st.errors)))
        if self.health_failures:
            self.failures.append("/healthz failed %d times, first at %s s" % (len(self.health_failures),
                                                                              self.health_failures[0]["t"]))
        growth = self.growth()
        lat = self.latency()
        served = collections.defaultdict(dict)
        for (op, status), n in sorted(st.served.items(), key=lambda x: (x[0][0], str(x[0][1]))):
            served[op][str(status)] = n
        errors = []
        for key, n in sorted(st.errors.items()):
            details = []
            for d in st.error_log[key]:
                d = dict(d)
                if d.get("request_id"):
                    d["server_log"] = self.log_lines(d["request_id"])
                details.append(d)
            errors.append({"operation": key[0], "status": key[1], "kind": key[2], "count": n, "first": details})
        marks = {}
        for phase in ("start", "after-warmup", "end", "idle"):
            s = next((s for s in self.samples if s["phase"] == phase), None)
            if s:
                marks[phase] = {k: s.get(k) for k in ("t", "rss", "fds", "threads", "busy", "queue")}
        load = [s for s in self.samples if s["phase"] in ("load", "after-warmup") and "busy" in s]
        both = sum(1 for s in load if s["busy"] >= 2)
        result = {
            "args": {k: v for k, v in vars(self.args).items()},
            "server_exit_code": exit_code,
            "requests_total": sum(st.served.values()),
            "requests": served,
            "errors": errors,
            "plan_ends": dict(st.plan_ends),
            "tolerated": {"%s %s" % k: n for k, n in sorted(st.notes.items())},
            "server_log": log_scan,
            "contract_checked": st.contract_checked,
            "resources": marks,
            "growth": growth,
            "samples_both_workers_busy": "%d of %d" % (both, len(load)),
            "queue_depth_max": max((s.get("queue", 0) for s in self.samples), default=None),
            "get_plan_latency_ms": lat,
            "goal_p99_both_busy_under_50ms": (lat["both_busy/any"]["p99_ms"] is not None
                                              and lat["both_busy/any"]["p99_ms"] < 50),
            "failures": self.failures,
            "ok": not self.failures,
            "samples": self.samples,
        }
        self.print_report(result)
        if self.args.json:
            with open(self.args.json, "w") as f:
                json.dump(result, f, indent=1)
        if self.failures:
            print("\nsoak: FAILED\n  " + "\n  ".join(self.failures))
            print("\nsoak: server log tail (%s):\n%s" % (self.server.log_path, self.server.log_tail(40)))
        else:
            print("\nsoak: OK")
        if self.args.keep or self.failures:
            print("soak: kept %s" % self.tmp)
        else:
            shutil.rmtree(self.tmp, ignore_errors=True)
        return 0 if not self.failures else 1

    def print_report(self, r):
        mib = lambda b: "%.1f MiB" % (b / 1048576.0) if b is not None else "-"  # noqa: E731
        print("\n== requests served: %d" % r["requests_total"])
        for op, by in sorted(r["requests"].items()):
            print("  %-22s %6d  %s" % (op, sum(by.values()), " ".join("%s:%d" % kv for kv in by.items())))
        print("== plan ends seen: %s; contract-checked answers: %d" % (r["plan_ends"], r["contract_checked"]))
        if r["tolerated"]:
            print("== tolerated races: %s" % r["tolerated"])
        print("== server log lines other than requests, by level: %s" % r["server_log"].get("levels"))
        for level, lines in r["server_log"].get("first", {}).items():
            for line in lines[:5]:
                print("    " + line)
        print("== errors: %d" % sum(e["count"] for e in r["errors"]))
        for e in r["errors"]:
            print("  %s %s %s: %d" % (e["operation"], e["status"], e["kind"], e["count"]))
            for d in e["first"][:2]:
                print("    " + json.dumps(d)[:2000])
        print("== resources (rss / fds / threads)")
        for phase, s in r["resources"].items():
            print("  %-13s t=%6.1fs  %-10s %4s fds %4s threads  busy %s queue %s"
                  % (phase, s["t"], mib(s["rss"]), s["fds"], s["threads"], s["busy"], s["queue"]))
        for k, g in r["growth"].items():
            fmt = mib if k == "rss" else str
            print("  growth %-7s first-quarter max %s, last-quarter max %s, growth %s, tolerance %s: %s"
                  % (k, fmt(g["first_quarter_max"]), fmt(g["last_quarter_max"]), fmt(g["growth"]),
                     fmt(g["tolerance"]), "ok" if g["ok"] else "GREW"))
        print("== samples with both workers busy: %s; queue depth at most %s (limit %d)"
              % (r["samples_both_workers_busy"], r["queue_depth_max"], QUEUE_LIMIT))
        print("== GET /v1/plans/{id} (after warm-up), ms")
        for k, v in r["get_plan_latency_ms"].items():
            if v["n"]:
                print("  %-26s n=%5d  p50 %7.2f  p99 %7.2f  max %7.2f" % (k, v["n"], v["p50_ms"], v["p99_ms"],
                                                                          v["max_ms"]))
        print("  goal p99 < 50 ms while both workers plan: %s"
              % ("met" if r["goal_p99_both_busy_under_50ms"] else "NOT met"))
        print("== server exit code on SIGTERM: %s" % r["server_exit_code"])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--duration", type=float, default=1200.0, help="seconds of load (default 1200)")
    p.add_argument("--warmup", type=float, default=None, help="seconds (default 10%% of the duration, at least 20)")
    p.add_argument("--seed", default="1")
    p.add_argument("--threads", type=int, default=10)
    p.add_argument("--think-ms", type=float, default=20.0, help="mean pause between a client's operations")
    p.add_argument("--sample-seconds", type=float, default=None, help="default: duration/60, within 1..5")
    p.add_argument("--probe-interval", type=float, default=0.25)
    p.add_argument("--contract-sample", type=float, default=0.05,
                   help="fraction of JSON answers validated against api/openapi.yaml")
    p.add_argument("--server", default=server_binary())
    p.add_argument("--json", help="write the full report (with every sample) here")
    p.add_argument("--keep", action="store_true", help="keep the temporary directory (log, store)")
    args = p.parse_args()
    if args.warmup is None:
        args.warmup = max(20.0, 0.1 * args.duration)
    if args.sample_seconds is None:
        args.sample_seconds = min(5.0, max(1.0, args.duration / 60.0))
    if args.warmup >= args.duration:
        p.error("--warmup must be shorter than --duration")
    return Soak(args).run()


if __name__ == "__main__":
    sys.exit(main())
