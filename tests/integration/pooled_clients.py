"""Pooled clients reuse their kept-alive connections after idle pauses (issue 26).

A client that keeps a connection in its pool and sends on it just as the
server closes it for being idle gets a reset; the server therefore keeps
idle connections longer than clients keep theirs (--keep-alive-seconds,
default 120). This drives the real server, on its defaults, with 200 tries
spread over pauses of 0 to 70 s: Node's fetch and Node's http.Agent
(pooled_clients.mjs) and Python's http.client, each slot one kept connection
that POSTs the example scene (647 kB), idles, and POSTs it again. Every try
must be answered, and the Agent's and http.client's on the connection they
kept (a client that quietly redials would hide a server that closed it).

Not part of the discovered integration suite (its name has no test_
prefix): its own CTest test, since it takes about 90 s of idling.
"""

import http.client
import json
import os
import random
import subprocess
import sys
import tempfile
import threading
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from mirsplan_http import EXAMPLE_SCENE, Http, ServerProcess, server_binary  # noqa: E402

TRIES = 200
LONGEST_PAUSE = 70.0
# Slots (kept connections at once) per client; 56 in all stay under the
# server's 64 HTTP threads, so that no idle one is closed to make room.
SLOTS = {"fetch": 14, "agent": 14, "http.client": 28}


def pauses():
    """200 pauses over 0-70 s: half evenly spaced, half log-spaced from 50 ms
    (where most client pools idle out) to 70 s."""
    even = [LONGEST_PAUSE * i / 99 for i in range(TRIES // 2)]
    spread = [0.05 * (LONGEST_PAUSE / 0.05) ** (j / 99) for j in range(TRIES // 2)]
    return sorted(even + spread)


def deal(values, slots, seed):
    """Longest first onto the slot with the least idling so far, then each
    slot's order shuffled: every slot idles about as long in all."""
    loads = [[0.0, []] for _ in range(slots)]
    for v in sorted(values, reverse=True):
        slot = min(loads, key=lambda load: load[0])
        slot[0] += v
        slot[1].append(v)
    rng = random.Random(seed)
    for _, mine in loads:
        rng.shuffle(mine)
    return [mine for _, mine in loads]


def python_slot(port, scene, slot_pauses, report):
    """One http.client connection, kept: POST and DELETE, then each pause and again."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)

    def once():
        conn.request("POST", "/v1/scenes", body=scene, headers={"Content-Type": "application/json"})
        resp = conn.getresponse()
        body = resp.read()
        if resp.status != 201:
            return resp.status, body[:300].decode("utf-8", "replace")
        conn.request("DELETE", "/v1/scenes/" + json.loads(body)["id"])
        done = conn.getresponse()
        done.read()
        return 201, None if done.status == 204 else "DELETE answered %d" % done.status

    try:
        status, error = once()
    except Exception as e:  # noqa: BLE001 - reported as the try's failure
        status, error = None, repr(e)
    if error:
        report({"client": "http.client", "pause": None, "ok": False, "status": status, "error": error})
    for pause in slot_pauses:
        kept = conn.sock
        time.sleep(pause)
        try:
            status, error = once()
        except Exception as e:  # noqa: BLE001
            status, error = None, repr(e)
        reused = kept is not None and conn.sock is kept
        report({"client": "http.client", "pause": pause, "ok": error is None and status == 201,
                "status": status, "reused": reused, "error": error})
    conn.close()


class PooledClientsTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="mirsplan-pooled-")
        self.server = ServerProcess(server_binary(),
                                    ["--port", "0", "--data-dir", os.path.join(self.tmp, "data"),
                                     "--no-web", "--workers", "1"],
                                    os.path.join(self.tmp, "server.log"))
        self.server.start()
        self.addCleanup(self.stop_server)

    def stop_server(self):
        self.assertEqual(self.server.stop(), 0, self.server.log_tail())

    def metric(self, line_prefix):
        body = Http(self.server.base_url).request("GET", "/metrics").body.decode()
        for line in body.splitlines():
            if line.startswith(line_prefix + " "):
                return float(line.split()[-1])
        raise AssertionError("no %s in /metrics" % line_prefix)

    def test_200_tries_after_idle_pauses_of_0_to_70_s_all_answered_on_their_kept_connection(self):
        port = Http(self.server.base_url).port
        all_pauses = pauses()
        by_client = {"fetch": all_pauses[0::4], "agent": all_pauses[1::4],
                     "http.client": all_pauses[2::4] + all_pauses[3::4]}
        plan = {"url": self.server.base_url, "scene": EXAMPLE_SCENE,
                "fetch": deal(by_client["fetch"], SLOTS["fetch"], 1),
                "agent": deal(by_client["agent"], SLOTS["agent"], 2)}
        plan_path = os.path.join(self.tmp, "plan.json")
        with open(plan_path, "w") as f:
            json.dump(plan, f)
        with open(EXAMPLE_SCENE, "rb") as f:
            scene = f.read()

        results, lock = [], threading.Lock()

        def report(line):
            with lock:
                results.append(line)

        start = time.monotonic()
        node = subprocess.Popen(["node", os.path.join(HERE, "pooled_clients.mjs"), plan_path],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        threads = [threading.Thread(target=python_slot, args=(port, scene, mine, report))
                   for mine in deal(by_client["http.client"], SLOTS["http.client"], 3)]
        for t in threads:
            t.start()
        out, err = node.communicate(timeout=600)
        for t in threads:
            t.join(600)
        self.assertEqual(node.returncode, 0, err.decode("utf-8", "replace"))
        results += [json.loads(line) for line in out.decode().splitlines() if line.strip()]
        elapsed = time.monotonic() - start

        tries = [r for r in results if r["pause"] is not None]
        failed = [r for r in results if not r["ok"]]
        redialled = [r for r in tries if r["client"] != "fetch" and not r.get("reused")]
        print("pooled clients: %d tries in %.0f s (pauses %.2f-%.1f s), %d failed, %d not on their kept connection"
              % (len(tries), elapsed, min(r["pause"] for r in tries), max(r["pause"] for r in tries),
                 len(failed), len(redialled)))
        self.assertEqual(failed, [], "tries that failed")
        self.assertEqual(len(tries), TRIES)
        self.assertEqual(sorted(r["pause"] for r in tries), all_pauses)
        self.assertEqual(redialled, [], "tries that did not go on the connection their client kept")
        # The slots stay under the server's threads: no idle connection was
        # closed for room, so each one idled as long as its pause.
        self.assertEqual(self.metric('mirsplan_http_idle_connections_closed_total{reason="room"}'), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
