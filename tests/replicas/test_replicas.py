"""Several mirsplan-server replicas over one PostgreSQL: shared queue, leases,
fencing, failover, a database outage, cross-replica streams and cancels.

Each test starts its own replicas (real processes on free loopback ports) on a
fresh database of a throwaway PostgreSQL 15 cluster (pg_cluster.py), and
checks results against the same plans run by one SQLite server.

    MIRSPLAN_SERVER=build/server/mirsplan-server /usr/bin/python3 -m unittest -v test_replicas
"""

import concurrent.futures
import copy
import datetime
import json
import os
import shutil
import signal
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "integration"))

from mirsplan_http import Contract, Http, ServerProcess, abdomen_dir, read_sse, server_binary, strict_json  # noqa: E402
from pg_cluster import PgCluster  # noqa: E402

CONTRACT = Contract()
FINISHED = ("succeeded", "failed", "cancelled")


def load_json(path):
    with open(path, "rb") as f:
        return strict_json(f.read())


def scene_bytes():
    with open(os.path.join(abdomen_dir(), "scene.json"), "rb") as f:
        return f.read()


def request(evaluations, seed=1, steps=30, degree=5):
    """The cholecystectomy with a budget of `evaluations` and no time limit, so
    that every run of it (on any replica, any attempt) gives the same result."""
    doc = load_json(os.path.join(abdomen_dir(), "requests", "cholecystectomy.json"))
    doc["steps"] = steps
    doc["degree"] = degree
    doc["optimizer"] = {"method": "nelder-mead", "max_evaluations": evaluations, "restarts": 1000,
                        "tolerance": 1e-12, "seed": seed}
    return doc


def small(seed):
    return request(200, seed=seed)


def medium(evaluations=250):
    """About 12 ms an evaluation (degree 15 over 1000 poses): 250 take ~3 s of one core."""
    return request(evaluations, steps=1000, degree=15)


def comparable(result):
    """The result without its wall time, the one field a re-run may change."""
    out = copy.deepcopy(result)
    out.pop("elapsed_ms")
    return json.dumps(out, sort_keys=True)


class ReplicaCase(unittest.TestCase):
    """A PostgreSQL cluster for the class; replicas and a database per test."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mirsplan-replicas-")
        cls.cluster = PgCluster()
        cls.cluster.start()

    @classmethod
    def tearDownClass(cls):
        cls.cluster.remove()
        if os.environ.get("MIRSPLAN_TEST_KEEP") is None:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def setUp(self):
        self.database = self.cluster.create_database()
        self.servers = []
        self.addCleanup(self.stop_servers)

    def stop_servers(self):
        for server in self.servers:
            if server.proc.poll() is None:
                try:
                    os.kill(server.proc.pid, signal.SIGCONT)
                except OSError:
                    pass
                server.stop()
            else:
                server.kill()  # already dead (SIGKILL): closes its log

    def replica(self, name, *args, database=True, workers="1"):
        flags = ["--port", "0", "--no-web", "--workers", workers, "--replica-name", name,
                 "--shutdown-grace-seconds", "1", "--queue-limit", "1000"]
        if database:
            flags += ["--database", self.cluster.url(self.database)]
        else:
            flags += ["--data-dir", tempfile.mkdtemp(prefix="sqlite-", dir=self.tmp)]
        log = os.path.join(self.tmp, "%s-%s-%s.log" % (self.id().rsplit(".", 1)[-1], name, len(self.servers)))
        server = ServerProcess(server_binary(), flags + list(args), log)
        server.start()
        server.http = Http(server.base_url)
        server.name = name
        self.servers.append(server)
        return server

    # -------------------------------------------------------------- helpers

    def call(self, server, method, route, id=None, body=None, query=None, expect=None):
        path = route.replace("{id}", id) if id else route
        if query:
            path += "?" + "&".join("%s=%s" % kv for kv in query.items())
        resp = server.http.request(method, path, body=body)
        if expect is not None:
            expected = expect if isinstance(expect, tuple) else (expect,)
            self.assertIn(resp.status, expected, "%s %s on %s: %r\n%s" % (method, path, server.name, resp,
                                                                          server.log_tail()))
        return resp, CONTRACT.check(resp, route, method)

    def upload(self, server):
        resp, summary = self.call(server, "POST", "/v1/scenes", body=scene_bytes(), expect=201)
        return summary["id"]

    def submit(self, server, scene_id, doc):
        _, plan = self.call(server, "POST", "/v1/plans", body=dict(doc, scene_id=scene_id), expect=202)
        return plan["id"]

    def get(self, server, plan_id):
        return self.call(server, "GET", "/v1/plans/{id}", id=plan_id, expect=200)[1]

    def wait_plan(self, server, plan_id, until=FINISHED, timeout=60, pred=None):
        deadline = time.monotonic() + timeout
        plan = None
        while time.monotonic() < deadline:
            resp = server.http.request("GET", "/v1/plans/" + plan_id)
            if resp.status == 200:
                plan = resp.json()
                if plan["status"] in until and (pred is None or pred(plan)):
                    return plan
            time.sleep(0.05)
        self.fail("plan %s not %s within %.0f s on %s; last %s" % (plan_id, until, timeout, server.name,
                                                                  plan and {k: plan[k] for k in ("status", "attempts")}))

    def rows(self):
        """plan id -> (status, attempt, lease_owner) as the database has them."""
        return {r[0]: (r[1], int(r[2]), r[3]) for r in
                self.cluster.psql("SELECT id, status, attempt, COALESCE(lease_owner, '') FROM plans",
                                  self.database)}

    def owner(self, plan_id, timeout=30):
        """The replica name holding a running plan's lease."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            status, _, owner = self.rows().get(plan_id, ("", 0, ""))
            if status == "running" and owner:
                return owner
            time.sleep(0.05)
        self.fail("plan %s was not claimed within %d s" % (plan_id, timeout))

    def counter(self, server, name):
        resp = server.http.request("GET", "/metrics")
        self.assertEqual(resp.status, 200)
        for line in resp.body.decode().splitlines():
            if line.startswith(name + " "):
                return float(line.split()[1])
        self.fail("no %s in /metrics of %s" % (name, server.name))

    def reference(self, docs):
        """The same plans on one SQLite server: the results to compare with."""
        server = self.replica("sqlite-reference", database=False, workers="2")
        scene_id = self.upload(server)
        ids = [self.submit(server, scene_id, doc) for doc in docs]
        out = [comparable(self.wait_plan(server, i, ("succeeded",), timeout=300)["result"]) for i in ids]
        server.stop()
        return out


class SharedQueueTest(ReplicaCase):
    def test_sixty_plans_round_robin_on_three_replicas_each_run_once_as_on_sqlite(self):
        docs = [small(seed) for seed in range(1, 61)]
        expected = self.reference(docs)
        replicas = [self.replica("r%d" % i) for i in range(3)]
        # Uploaded to one replica, planned on all.
        scene_id = self.upload(replicas[0])
        with concurrent.futures.ThreadPoolExecutor(6) as pool:
            ids = list(pool.map(lambda k: self.submit(replicas[k % 3], scene_id, docs[k]), range(60)))
        plans = [self.wait_plan(replicas[(k + 1) % 3], ids[k], timeout=120) for k in range(60)]
        for k, plan in enumerate(plans):
            self.assertEqual(plan["status"], "succeeded", plan.get("error"))
            self.assertEqual(plan["attempts"], 1)
            self.assertEqual(comparable(plan["result"]), expected[k], "plan %d differs from SQLite's" % k)
        # One finished attempt per plan, as the database has it, and no lease left.
        rows = self.rows()
        self.assertEqual(sorted(rows), sorted(ids))
        self.assertEqual({v for v in rows.values()}, {("succeeded", 1, "")})
        attempts = [self.counter(r, "mirsplan_plan_attempts_total") for r in replicas]
        self.assertEqual(sum(attempts), 60)
        self.assertGreater(min(attempts), 0, "every replica took plans: %s" % attempts)
        for r in replicas:
            self.assertEqual(self.counter(r, "mirsplan_database_push"), 1)
        # Every replica lists all of them, newest first.
        _, page = self.call(replicas[2], "GET", "/v1/plans", query={"limit": 200}, expect=200)
        self.assertEqual(sorted(p["id"] for p in page["items"]), sorted(ids))


class FailoverTest(ReplicaCase):
    LEASE = "2"

    def test_kill_minus_nine_one_replica_its_plans_finish_on_another_with_attempt_two(self):
        docs = [medium(150 + 10 * k) for k in range(4)]
        expected = self.reference(docs)
        a = self.replica("a", "--lease-seconds", self.LEASE, workers="2")
        scene_id = self.upload(a)
        ids = [self.submit(a, scene_id, doc) for doc in docs[:2]]
        for plan_id in ids:
            self.assertEqual(self.owner(plan_id), "a")
        # b has workers to spare, so a rescued plan starts as soon as its lease lapses.
        b = self.replica("b", "--lease-seconds", self.LEASE, workers="4")
        ids += [self.submit(b, scene_id, doc) for doc in docs[2:]]
        time.sleep(0.3)
        a.proc.send_signal(signal.SIGKILL)
        a.proc.wait(10)
        killed = time.time()
        plans = [self.wait_plan(b, plan_id, timeout=120) for plan_id in ids]
        for k, plan in enumerate(plans):
            self.assertEqual(plan["status"], "succeeded", plan.get("error"))
            self.assertEqual(comparable(plan["result"]), expected[k])
        self.assertEqual([p["attempts"] for p in plans[:2]], [2, 2], "the killed replica's plans ran again")
        self.assertEqual([p["attempts"] for p in plans[2:]], [1, 1])
        self.assertEqual(self.counter(b, "mirsplan_plan_rescues_total"), 2)
        # Taken over within the lease (2 s) and the 1 s poll of an idle dispatcher, plus slack.
        for plan in plans[:2]:
            started = datetime.datetime.strptime(plan["started_at"], "%Y-%m-%dT%H:%M:%S.%fZ").replace(
                tzinfo=datetime.timezone.utc).timestamp()
            self.assertLess(started - killed, float(self.LEASE) + 3, plan["id"])

    def test_a_stopped_replica_past_its_lease_is_fenced_out_and_the_second_attempt_wins(self):
        expected = self.reference([medium(200)])[0]
        a = self.replica("a", "--lease-seconds", self.LEASE)
        scene_id = self.upload(a)
        plan_id = self.submit(a, scene_id, medium(200))
        self.assertEqual(self.owner(plan_id), "a")
        self.wait_plan(a, plan_id, ("running",), pred=lambda p: p["progress"]["evaluations"] > 5)
        a.proc.send_signal(signal.SIGSTOP)
        b = self.replica("b", "--lease-seconds", self.LEASE)
        taken = self.wait_plan(b, plan_id, ("running",), timeout=30, pred=lambda p: p["attempts"] == 2)
        self.assertEqual(self.owner(plan_id), "b")
        a.proc.send_signal(signal.SIGCONT)
        done = self.wait_plan(b, plan_id, ("succeeded",), timeout=120)
        self.assertEqual(done["attempts"], 2)
        self.assertEqual(done["started_at"], taken["started_at"], "the result is the second attempt's")
        self.assertEqual(comparable(done["result"]), expected)
        # a woke, tried to renew or to write its end, and was refused.
        deadline = time.monotonic() + 10
        while self.counter(a, "mirsplan_leases_lost_total") < 1 and time.monotonic() < deadline:
            time.sleep(0.1)
        self.assertEqual(self.counter(a, "mirsplan_leases_lost_total"), 1)
        self.assertEqual(self.rows()[plan_id], ("succeeded", 2, ""))
        self.assertEqual(self.get(a, plan_id), done, "a serves the stored (second) attempt too")
        with open(a.log_path, "rb") as f:
            self.assertIn(b"lost its lease", f.read())


class DatabaseOutageTest(ReplicaCase):
    def test_postgres_down_ten_seconds_replicas_answer_503_then_every_accepted_plan_finishes(self):
        replicas = [self.replica("r%d" % i) for i in range(2)]
        scene_id = self.upload(replicas[0])
        ids = [self.submit(replicas[k % 2], scene_id, medium(60 + 10 * k)) for k in range(6)]
        self.wait_plan(replicas[0], ids[0], ("running",))
        self.cluster.stop("fast")
        try:
            down = time.monotonic()
            time.sleep(1)
            for r in replicas:
                self.call(r, "GET", "/healthz", expect=200)
                _, ready = self.call(r, "GET", "/readyz", expect=503)
                self.assertEqual(ready["status"], "not ready")
                resp, problem = self.call(r, "POST", "/v1/plans", body=dict(small(1), scene_id=scene_id),
                                          expect=503)
                self.assertEqual(problem["type"], "urn:mirsplan:problem:store-unavailable")
                self.assertTrue(resp.header("Retry-After"))
                # A plan this replica does not hold in memory needs the database.
                self.call(r, "GET", "/v1/plans/{id}", id="pl_" + "0" * 32, expect=503)
            time.sleep(max(0, 10 - (time.monotonic() - down)))
        finally:
            self.cluster.start()
        for r in replicas:
            deadline = time.monotonic() + 15
            while r.http.request("GET", "/readyz").status != 200 and time.monotonic() < deadline:
                time.sleep(0.2)
            self.call(r, "GET", "/readyz", expect=200)
        for plan_id in ids:
            plan = self.wait_plan(replicas[1], plan_id, timeout=180)
            self.assertEqual(plan["status"], "succeeded", plan.get("error"))
        rows = self.rows()
        self.assertEqual(len(rows), 6, "no accepted plan lost, none added by the refused POSTs")
        self.assertEqual({v[0] for v in rows.values()}, {"succeeded"})


class CrossReplicaTest(ReplicaCase):
    def test_events_followed_on_one_replica_for_a_plan_running_on_another_end_right(self):
        a = self.replica("a")
        b = self.replica("b")
        scene_id = self.upload(a)
        # b is the only replica with a free worker: a is busy with a plan of its own.
        busy = self.submit(a, scene_id, medium(400))
        first = self.owner(busy)
        runner, watcher = (b, a) if first == "a" else (a, b)
        plan_id = self.submit(watcher, scene_id, medium(120))
        self.assertEqual(self.owner(plan_id), runner.name)
        conn, stream = watcher.http.open_stream("/v1/plans/%s/events" % plan_id, timeout=30)
        try:
            self.assertEqual(stream.status, 200)
            events, closed = read_sse(stream, time.monotonic() + 120)
        finally:
            conn.close()
        self.assertTrue(closed, "the stream ends after its end event")
        self.assertGreaterEqual(len(events), 2)
        self.assertEqual([e["event"] for e in events[:-1]], ["progress"] * (len(events) - 1))
        self.assertEqual(events[-1]["event"], "end")
        end = json.loads(events[-1]["data"])
        self.assertEqual(end, {"id": plan_id, "status": "succeeded"})
        evaluations = [json.loads(e["data"])["evaluations"] for e in events[:-1]]
        self.assertEqual(evaluations, sorted(evaluations), "progress only moves forward")
        self.assertEqual(self.get(watcher, plan_id)["status"], "succeeded")
        self.call(watcher, "DELETE", "/v1/plans/{id}", id=busy, expect=202)

    def test_delete_on_one_replica_cancels_a_plan_running_on_another_within_a_second(self):
        a = self.replica("a")
        b = self.replica("b")
        scene_id = self.upload(a)
        plan_id = self.submit(a, scene_id, medium(2000))
        owner = self.owner(plan_id)
        runner, other = (a, b) if owner == "a" else (b, a)
        self.wait_plan(runner, plan_id, ("running",), pred=lambda p: p["progress"]["evaluations"] > 0)
        t0 = time.monotonic()
        _, doc = self.call(other, "DELETE", "/v1/plans/{id}", id=plan_id, expect=202)
        self.assertIn(doc["status"], ("running", "cancelled"))
        done = self.wait_plan(other, plan_id, ("cancelled",), timeout=10)
        self.assertLess(time.monotonic() - t0, 1.5, "the cancel reached the running replica within a second")
        self.assertIsNotNone(done["result"], "cancelled with its best so far")
        self.assertEqual(self.rows()[plan_id], ("cancelled", 1, ""))
        # Finished: a second DELETE on the runner removes it everywhere.
        self.call(runner, "DELETE", "/v1/plans/{id}", id=plan_id, expect=204)
        self.call(other, "GET", "/v1/plans/{id}", id=plan_id, expect=404)


if __name__ == "__main__":
    unittest.main(verbosity=2)
