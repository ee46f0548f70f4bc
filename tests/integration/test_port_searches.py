"""/v1/port-searches against the real server (issue 14): submit and wait, the
answer reproducing each port's plan through /v1/plans, SSE to the end,
cancel keeping the ports planned so far, lists apart from plans, and 422s
with pointers. Run as test_server.py is (its README line)."""

import os
import signal
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from mirsplan_http import metric_sum  # noqa: E402
from mirsplan_http import strict_json  # noqa: E402
from mirsplan_http import Http  # noqa: E402
from test_server import (  # noqa: E402
    CONTRACT,
    FINISHED,
    ServerTestCase,
    abdomen_scene_path,
    cholecystectomy,
    read_bytes,
    read_sse,
    tiny_request,
    tiny_scene,
)

EVENTS = "/v1/port-searches/{id}/events"


def tiny_search():
    """Five candidates above the two cubes of tiny_scene, aiming into the wall
    cube (the default box reaches z = 20): two are planned; one's start is at
    z = 35 (box), one is 395 mm away (length), one's normal is at 90 degrees
    to its way in (angle)."""
    base = tiny_request()
    return {
        "goal": base["goal"],
        "candidates": {
            "points": [[25, 5, 40], [5, 5, 40], [25, 5, 60], [25, 5, 400], [25, 5, 21]],
            "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1], [0, 0, 1], [1, 0, 0]],
        },
        "start_depth": 25,
        "max_length": 300,
        "top": 3,
        "degree": base["degree"],
        "steps": base["steps"],
        "optimizer": base["optimizer"],
    }


def budget_search(points=16):
    """Like slow_search, but each plan stops at its evaluation budget (about
    0.25 s on the abdomen): deterministic, so a re-run gives the same answer."""
    search = slow_search()
    search["candidates"]["points"] = search["candidates"]["points"][:points]
    search["optimizer"] = {"max_evaluations": 2000}
    return search


def slow_search(plan_ms=300):
    """Forty candidates around the cholecystectomy's entry point, each plan
    running for `plan_ms` (a time limit and an evaluation budget it never
    reaches): about 6 s on two workers, so a client sees it run."""
    request = cholecystectomy()
    ex, ey, ez = request["entry_point"]
    points = [[ex + 8 * i, ey + 8 * j, ez] for i in range(-2, 3) for j in range(-4, 4)]
    return {
        "goal": request["goal"],
        "candidates": {"points": points},
        "start_depth": 15,
        "max_length": 400,
        "prune": False,
        "degree": 5,
        "steps": 100,
        "optimizer": {"method": "nelder-mead", "max_evaluations": 10000000, "restarts": 1000,
                      "tolerance": 1e-12, "time_limit_ms": plan_ms},
    }


class PortSearchCalls:
    """Submitting, reading and waiting for port searches (self.call and self.http from ServerTestCase)."""

    def submit_search(self, scene_id, request, wait=None, expect=(200, 202)):
        body = dict(request, scene_id=scene_id)
        if expect in (200, 202, (200, 202)):
            self.assertEqual(CONTRACT.schema_errors(CONTRACT.component_schema("PortSearchCreateRequest"), body), [])
        query = {"wait": wait} if wait is not None else None
        resp, search = self.call("POST", "/v1/port-searches", query=query, body=body, expect=expect)
        if resp.status in (200, 202):
            self.assertEqual(resp.header("Location"), "/v1/port-searches/" + search["id"])
            self.assertEqual(search["scene_id"], scene_id)
            self.addCleanup(self.cancel_search_quietly, search["id"])
        return resp, search

    def cancel_search_quietly(self, search_id):
        """Cleanup: a search a test left running must not hold a worker for the next tests."""
        try:
            resp = self.http.request("GET", "/v1/port-searches/" + search_id)
            if resp.status == 200 and resp.json()["status"] not in FINISHED:
                self.http.request("DELETE", "/v1/port-searches/" + search_id)
                deadline = time.monotonic() + 15
                while time.monotonic() < deadline:
                    resp = self.http.request("GET", "/v1/port-searches/" + search_id)
                    if resp.status != 200 or resp.json()["status"] in FINISHED:
                        break
                    time.sleep(0.05)
        except Exception:  # the server is gone (restart tests): nothing to clean
            pass

    def get_search(self, search_id, expect=200):
        return self.call("GET", "/v1/port-searches/{id}", id=search_id, expect=expect)[1]

    def wait_search(self, search_id, pred, timeout=60.0):
        deadline = time.monotonic() + timeout
        search = None
        while time.monotonic() < deadline:
            search = self.get_search(search_id)
            if pred(search):
                return search
            time.sleep(0.05)
        self.fail("port search %s: condition not met within %.0f s; last %s"
                  % (search_id, timeout, search and {k: search[k] for k in ("status", "progress")}))

    def get_search_text(self, search_id):
        resp = self.http.request("GET", "/v1/port-searches/" + search_id)
        self.assertEqual(resp.status, 200, repr(resp))
        return resp.body


class PortSearchTest(PortSearchCalls, ServerTestCase):
    """One server, 2 workers, the tiny scene and the real abdomen."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        resp = cls.http.request("POST", "/v1/scenes", body=tiny_scene("port-search-cubes"))
        if resp.status != 201:
            raise AssertionError("uploading the tiny scene: %r" % resp)
        cls.tiny_id = resp.json()["id"]
        with open(abdomen_scene_path(), "rb") as f:
            resp = cls.http.request("POST", "/v1/scenes", body=f.read())
        if resp.status != 201:
            raise AssertionError("uploading the real abdomen: %r" % resp)
        cls.abdomen_id = resp.json()["id"]

    # ------------------------------------------------------------------

    def test_a_search_ranks_the_ports_and_each_is_the_plan_of_its_request(self):
        _, samples = self.metrics()
        before_evals = metric_sum(samples, "mirsplan_cost_evaluations_total")
        resp, search = self.submit_search(self.tiny_id, tiny_search(), wait=30)
        self.assertEqual(resp.status, 200, search)
        # The replica's metric counts the search's plans, the ranked ones at least.
        _, samples = self.metrics()
        self.assertGreaterEqual(metric_sum(samples, "mirsplan_cost_evaluations_total") - before_evals,
                                sum(port["evaluations"] for port in search["result"]["ports"]))
        self.assertEqual(search["status"], "succeeded")
        self.assertEqual(search["attempts"], 1)
        result = search["result"]
        self.assertEqual(result["counts"]["candidates"], 5)
        self.assertEqual(result["counts"]["rejected"], {"angle": 1, "length": 1, "too_close": 0, "box": 1})
        outcomes = [c["outcome"] for c in result["candidates"]]
        self.assertEqual(outcomes[2:], ["box", "length", "angle"])
        self.assertEqual(result["counts"]["planned"] + result["counts"]["pruned"], 2)
        progress = search["progress"]
        self.assertEqual((progress["candidates_done"], progress["candidates_total"]), (5, 5))
        self.assertEqual(progress["best_cost"], result["ports"][0]["objective"])
        # The stored request lists the candidates as run: the normals as given (unit).
        self.assertEqual(search["request"]["candidates"], tiny_search()["candidates"])
        self.assertEqual(search["request"]["top"], 3)
        # Each port's plan_request, submitted as a plan, gives its plan bit for bit.
        self.assertGreaterEqual(len(result["ports"]), 1)
        for port in result["ports"]:
            _, plan = self.call("POST", "/v1/plans", query={"wait": 30},
                                body=dict(port["plan_request"], scene_id=self.tiny_id), expect=200)
            self.assertEqual(plan["status"], "succeeded")
            self.assertEqual(plan["result"]["control_points"], port["control_points"])
            self.assertEqual(plan["result"]["cost"], port["cost"])
            self.assertEqual(plan["request"], port["plan_request"])
        # The same request again: the same answer (determinism), timings aside.
        _, again = self.submit_search(self.tiny_id, tiny_search(), wait=30)
        strip = lambda r: {k: v for k, v in r.items() if k != "elapsed_ms"}  # noqa: E731
        self.assertEqual(strip(again["result"]), strip(result))

    def test_lists_hold_port_searches_apart_from_plans(self):
        _, search = self.submit_search(self.tiny_id, tiny_search(), wait=30)
        _, page = self.call("GET", "/v1/port-searches", query={"scene_id": self.tiny_id}, expect=200)
        ids = [item["id"] for item in page["items"]]
        self.assertIn(search["id"], ids)
        self.assertTrue(all(i.startswith("ps_") for i in ids), ids)
        self.assertTrue(all("result" not in item for item in page["items"]))
        item = next(i for i in page["items"] if i["id"] == search["id"])
        self.assertEqual(item["request"]["candidates"], {"count": 5})
        self.assertEqual({k: v for k, v in item["request"].items() if k != "candidates"},
                         {k: v for k, v in search["request"].items() if k != "candidates"})
        _, plans = self.call("GET", "/v1/plans", query={"scene_id": self.tiny_id}, expect=200)
        self.assertNotIn(search["id"], [item["id"] for item in plans["items"]])
        _, done = self.call("GET", "/v1/port-searches", query={"status": "succeeded", "limit": 200}, expect=200)
        self.assertIn(search["id"], [item["id"] for item in done["items"]])
        # A port search is not a plan, nor the other way round.
        self.call("GET", "/v1/plans/{id}", id="pl_" + search["id"][3:], expect=404)
        # Finished: DELETE removes it, then it is gone.
        self.call("DELETE", "/v1/port-searches/{id}", id=search["id"], expect=204)
        self.get_search(search["id"], expect=404)

    def test_events_follow_a_search_to_its_end(self):
        _, search = self.submit_search(self.abdomen_id, slow_search(plan_ms=100))
        conn, resp = self.http.open_stream("/v1/port-searches/%s/events" % search["id"])
        try:
            self.assertEqual(resp.status, 200)
            events, closed = read_sse(resp, time.monotonic() + 60)
        finally:
            conn.close()
        self.assertTrue(closed)
        names = [e["event"] for e in events]
        self.assertEqual(names.count("end"), 1, names)
        self.assertEqual(names[-1], "end")
        self.assertEqual(CONTRACT.check_event("end", events[-1]["data"], EVENTS),
                         {"id": search["id"], "status": "succeeded"})
        progress = [CONTRACT.check_event("progress", e["data"], EVENTS) for e in events[:-1]]
        self.assertGreaterEqual(len(progress), 2, names)
        done = [p["candidates_done"] for p in progress]
        self.assertEqual(done, sorted(done), "candidates_done never goes back")
        running = [p for p in progress if p["status"] == "running" and p["candidates_total"] > 0]
        self.assertTrue(running, progress)
        self.assertEqual({p["candidates_total"] for p in running}, {40})
        final = self.get_search(search["id"])
        self.assertEqual(final["status"], "succeeded")
        self.assertEqual(final["progress"]["candidates_done"], 40)
        self.assertEqual(final["result"]["counts"]["candidates"], 40)

    def test_cancel_keeps_the_ports_planned_so_far(self):
        _, search = self.submit_search(self.abdomen_id, slow_search(plan_ms=300))
        # After the first batch of plans: a best port exists, most candidates wait.
        self.wait_search(search["id"], lambda s: s["status"] == "running" and s["progress"]["best_cost"] is not None,
                         timeout=30)
        resp, doc = self.call("DELETE", "/v1/port-searches/{id}", id=search["id"], expect=202)
        self.assertEqual(doc["id"], search["id"])
        final = self.wait_search(search["id"], lambda s: s["status"] in FINISHED, timeout=15)
        self.assertEqual(final["status"], "cancelled")
        self.assertIsNone(final["error"])
        result = final["result"]
        self.assertEqual(result["status"], "cancelled")
        counts = result["counts"]
        self.assertGreater(counts["cancelled"], 0)
        self.assertGreater(counts["planned"], 0)
        self.assertEqual(counts["planned"] + counts["pruned"] + counts["cancelled"] + sum(counts["rejected"].values()),
                         40)
        self.assertGreaterEqual(len(result["ports"]), 1)
        planned = {i for i, c in enumerate(result["candidates"]) if c["outcome"] == "planned"}
        self.assertTrue({p["candidate"] for p in result["ports"]} <= planned)
        self.assertEqual(final["progress"]["candidates_done"], 40 - counts["cancelled"])
        # The stream of a cancelled search ends at once, cancelled.
        conn, resp = self.http.open_stream("/v1/port-searches/%s/events" % search["id"])
        try:
            events, closed = read_sse(resp, time.monotonic() + 10)
        finally:
            conn.close()
        self.assertEqual([e["event"] for e in events], ["end"])
        self.assertEqual(strict_json(events[0]["data"])["status"], "cancelled")

    def test_a_queued_search_cancels_at_once(self):
        # Two slow searches take both workers; the third waits in the queue.
        first = [self.submit_search(self.abdomen_id, slow_search(plan_ms=300))[1] for _ in range(2)]
        for s in first:
            self.wait_search(s["id"], lambda x: x["status"] == "running", timeout=30)
        _, queued = self.submit_search(self.tiny_id, tiny_search())
        self.assertEqual(queued["status"], "queued")
        _, doc = self.call("DELETE", "/v1/port-searches/{id}", id=queued["id"], expect=202)
        self.assertEqual(doc["status"], "cancelled")
        self.assertIsNone(doc["result"])
        self.assertEqual(doc["progress"]["candidates_done"], 0)
        for s in first:
            self.call("DELETE", "/v1/port-searches/{id}", id=s["id"], expect=(202, 204))

    def test_bad_requests_are_422_with_pointers_and_store_nothing(self):
        _, before = self.call("GET", "/v1/port-searches", query={"limit": 200}, expect=200)
        cases = [
            ({}, "/goal"),
            ({"candidates": {"points": [[0, 0, 0]], "surface": {"vertices": [], "triangles": []}}}, "/candidates"),
            ({"top": 0}, "/top"),
            ({"max_angle": 200}, "/max_angle"),
            ({"start_depth": -1}, "/start_depth"),
            ({"candidates": {"points": [[0, 0, 0]], "normals": [[0, 0, 0]]}}, "/candidates/normals/0"),
            ({"optimizer": {"initial": {"control_points": [[0, 0, 0]]}}}, "/optimizer/initial"),
            ({"entry_point": [0, 0, 0]}, "/entry_point"),
        ]
        for change, pointer in cases:
            request = tiny_search()
            if change == {}:
                del request["goal"]
            request.update(change)
            resp, doc = self.call("POST", "/v1/port-searches", body=dict(request, scene_id=self.tiny_id), expect=422)
            self.assert_problem(resp, doc, 422, "validation", pointer)
        resp, doc = self.call("POST", "/v1/port-searches", body=dict(tiny_search(), scene_id="sc_" + "0" * 32),
                              expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/scene_id")
        resp, doc = self.call("POST", "/v1/port-searches", body=tiny_search(), expect=422)
        self.assert_problem(resp, doc, 422, "validation", "/scene_id")
        _, after = self.call("GET", "/v1/port-searches", query={"limit": 200}, expect=200)
        self.assertEqual([i["id"] for i in after["items"]], [i["id"] for i in before["items"]])

    def test_deleting_its_scene_cancels_a_running_search(self):
        with open(abdomen_scene_path(), "rb") as f:
            resp = self.http.request("POST", "/v1/scenes", body=f.read())
        scene_id = resp.json()["id"]
        _, search = self.submit_search(scene_id, slow_search(plan_ms=300))
        self.wait_search(search["id"], lambda s: s["status"] == "running", timeout=30)
        self.call("DELETE", "/v1/scenes/{id}", id=scene_id, expect=204)
        final = self.wait_search(search["id"], lambda s: s["status"] in FINISHED, timeout=15)
        self.assertEqual(final["status"], "cancelled")
        self.assertGreater(final["result"]["counts"]["cancelled"], 0)



class PortSearchRestartTest(PortSearchCalls, ServerTestCase):
    """Port searches persist as plans do: byte for byte after a restart, and a
    search cut off by SIGKILL runs again to the answer it would have given."""

    OWN_SERVER = True
    START = False

    def test_a_restart_keeps_finished_searches_and_reruns_a_killed_one(self):
        data = tempfile.mkdtemp(prefix="data-", dir=self.tmp)
        args = ("--workers", "1", "--lease-seconds", "3")
        server = self.start_server(*args, data_dir=data)
        self.http = Http(server.base_url)
        tiny = self.http.request("POST", "/v1/scenes", body=tiny_scene("kept")).json()
        abdomen = self.http.request("POST", "/v1/scenes", body=read_bytes(abdomen_scene_path())).json()
        _, done = self.submit_search(tiny["id"], tiny_search(), wait=30)
        self.assertEqual(done["status"], "succeeded")
        before = self.get_search_text(done["id"])
        _, killed = self.submit_search(abdomen["id"], budget_search())
        self.wait_search(killed["id"], lambda s: s["status"] == "running" and s["progress"]["candidates_done"] > 0,
                         timeout=30)
        server.proc.send_signal(signal.SIGKILL)
        server.proc.wait(10)
        server.kill()

        server = self.start_server(*args, data_dir=data)
        self.http = Http(server.base_url)
        self.assertEqual(self.get_search_text(done["id"]), before)
        again = self.wait_search(killed["id"], lambda s: s["status"] in FINISHED, timeout=90)
        self.assertEqual(again["status"], "succeeded", again.get("error"))
        self.assertEqual(again["attempts"], 2)
        self.assertEqual(again["progress"]["candidates_done"], 16)
        # The re-run answers as a search never interrupted does.
        _, fresh = self.submit_search(abdomen["id"], budget_search(), wait=60)
        self.assertEqual(fresh["status"], "succeeded")
        strip = lambda r: {k: v for k, v in r.items() if k != "elapsed_ms"}  # noqa: E731
        self.assertEqual(strip(again["result"]), strip(fresh["result"]))
        self.assertEqual(server.stop(), 0)



class PortSearchTimeCapTest(PortSearchCalls, ServerTestCase):
    """--max-plan-seconds bounds a whole port search as it bounds one plan."""

    # One worker: a batch's 8 plans run one after another (4.8 s), so only a
    # cap enforced in the middle of a batch ends the search near 1 s.
    SERVER_ARGS = ("--max-plan-seconds", "1", "--workers", "1")
    OWN_SERVER = True

    def test_a_search_past_the_cap_fails_with_the_ports_so_far(self):
        with open(abdomen_scene_path(), "rb") as f:
            scene_id = self.http.request("POST", "/v1/scenes", body=f.read()).json()["id"]
        _, search = self.submit_search(scene_id, slow_search(plan_ms=600))
        final = self.wait_search(search["id"], lambda s: s["status"] in FINISHED, timeout=30)
        self.assertLess(final["result"]["elapsed_ms"], 3500, "stopped within the first batch, near the 1 s cap")
        self.assertEqual(final["status"], "failed")
        self.assertEqual(final["error"]["reason"], "time_limit")
        self.assertIn("--max-plan-seconds", final["error"]["message"])
        result = final["result"]
        self.assertEqual(result["status"], "cancelled")
        self.assertGreater(result["counts"]["planned"], 0)
        self.assertGreater(result["counts"]["cancelled"], 0)
        self.assertGreaterEqual(len(result["ports"]), 1)


if __name__ == "__main__":
    unittest.main()
