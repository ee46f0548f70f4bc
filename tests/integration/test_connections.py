"""Kept-alive connections (issue 26): how long an idle one stays, the room a
new connection gets when every HTTP thread is taken, and SIGTERM closing
idle connections at once. The long test with pooled clients over pauses of
0-70 s is pooled_clients.py (its own CTest test).
"""

import http.client
import os
import re
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import test_server as base  # noqa: E402
from mirsplan_http import REPO_ROOT, Http, metric_sum, server_binary  # noqa: E402

HTTP_THREADS = 64  # the server's (ServerConfig::http_threads)


def port_of(server):
    return Http(server.base_url).port


def kept(test, server, path="/healthz"):
    """A connection that has had one answer and is kept open (idle)."""
    conn = http.client.HTTPConnection("127.0.0.1", port_of(server), timeout=10)
    test.addCleanup(conn.close)
    conn.request("GET", path)
    resp = conn.getresponse()
    resp.read()
    assert resp.status == 200, resp.status
    return conn


def closed_by_server(sock, timeout=2.0):
    """Whether the server ends the connection (EOF or reset) within `timeout`."""
    sock.settimeout(timeout)
    try:
        return sock.recv(1) == b""
    except ConnectionResetError:
        return True
    except socket.timeout:
        return False


def exchange(server, request, timeout=5.0):
    """Sends raw bytes on a fresh connection and reads to the server's close:
    (head, body, seconds to the close)."""
    sock = socket.create_connection(("127.0.0.1", port_of(server)), timeout=timeout)
    start = time.monotonic()
    sock.sendall(request)
    data = b""
    while True:
        chunk = sock.recv(65536)
        if not chunk:
            break
        data += chunk
    sock.close()
    head, _, body = data.partition(b"\r\n\r\n")
    return head.decode("latin-1"), body, time.monotonic() - start


def raw_get(server, path, close=False):
    """GET on a fresh connection (asking to close it after the answer, or not)."""
    ask = "Connection: close\r\n" if close else ""
    return exchange(server, ("GET %s HTTP/1.1\r\nHost: test\r\n%s\r\n" % (path, ask)).encode())


def header(head, name):
    values = [line.split(":", 1)[1].strip() for line in head.split("\r\n")[1:]
              if line.split(":", 1)[0].strip().lower() == name.lower()]
    return values


class ConnectionsTest(base.ServerTestCase):
    OWN_SERVER = True
    START = False

    def connection_metrics(self, conn):
        conn.request("GET", "/metrics")
        resp = conn.getresponse()
        _, samples = base.parse_metrics(resp.read().decode())
        return samples

    def test_an_idle_connection_is_kept_as_long_as_keep_alive_seconds_says(self):
        server = self.start_server("--keep-alive-seconds", "3")
        conn = kept(self, server)
        conn.request("GET", "/healthz")
        resp = conn.getresponse()
        resp.read()
        self.assertEqual(resp.getheader("Keep-Alive"), "timeout=3, max=1000")
        sock = conn.sock
        self.assertFalse(closed_by_server(sock, timeout=2.0), "closed before its 3 s")
        self.assertTrue(closed_by_server(sock, timeout=3.0), "still open well after its 3 s")
        # The default outlives the pools of common clients and proxies.
        server = self.start_server()
        conn = kept(self, server)
        conn.request("GET", "/healthz")
        resp = conn.getresponse()
        resp.read()
        self.assertEqual(resp.getheader("Keep-Alive"), "timeout=120, max=1000")

    def test_keep_alive_seconds_out_of_range_is_refused_naming_the_flag_or_variable(self):
        for args, env, named in ((["--keep-alive-seconds", "0"], {}, "--keep-alive-seconds"),
                                 (["--keep-alive-seconds", "2.5"], {}, "--keep-alive-seconds"),
                                 ([], {"MIRSPLAN_KEEP_ALIVE_SECONDS": "3601"}, "MIRSPLAN_KEEP_ALIVE_SECONDS")):
            with self.subTest(args=args, env=env):
                proc = subprocess.run([server_binary(), "--port", "0", "--data-dir", ":memory:"] + args,
                                      capture_output=True, timeout=20, env=dict(os.environ, **env))
                self.assertEqual(proc.returncode, 2, proc.stderr)
                self.assertIn(named.encode(), proc.stderr)
                self.assertNotIn(b"listening on", proc.stdout)

    def test_sigterm_ends_a_server_holding_50_idle_connections_within_a_second(self):
        server = self.start_server()
        used = [kept(self, server) for _ in range(40)]
        # Connections that never sent a request are idle too.
        fresh = [socket.create_connection(("127.0.0.1", port_of(server))) for _ in range(10)]
        for sock in fresh:
            self.addCleanup(sock.close)
        probe = kept(self, server)
        # A client has its answer a moment before the server marks its connection idle.
        deadline = time.monotonic() + 5
        while metric_sum(self.connection_metrics(probe), "mirsplan_http_connections", state="idle") != 50:
            self.assertLess(time.monotonic(), deadline, "not 50 idle connections")
            time.sleep(0.05)
        probe.close()
        start = time.monotonic()
        server.proc.send_signal(signal.SIGTERM)
        rc = server.proc.wait(10)
        elapsed = time.monotonic() - start
        self.assertEqual(rc, 0, server.log_tail())
        self.assertLess(elapsed, 1.0, "SIGTERM took %.2f s with 50 idle connections" % elapsed)
        for sock in [c.sock for c in used] + fresh:
            self.assertTrue(closed_by_server(sock, timeout=1.0))

    def test_a_connection_that_finds_every_thread_taken_gets_the_one_idle_longest(self):
        server = self.start_server()
        first = kept(self, server, "/metrics")
        self.assertEqual(metric_sum(self.connection_metrics(first), "mirsplan_http_threads"), HTTP_THREADS)
        idle = [first]
        for _ in range(HTTP_THREADS - 1):
            time.sleep(0.01)  # apart in idle time by more than the kernel's clock tick
            idle.append(kept(self, server))
        # Every thread holds an idle connection; a new one is answered at once
        # (it would otherwise wait out their 120 s), and the oldest made room.
        head, body, seconds = raw_get(server, "/healthz", close=True)
        self.assertTrue(head.startswith("HTTP/1.1 200"), head)
        self.assertLess(seconds, 2.0)
        self.assertTrue(closed_by_server(first.sock, timeout=1.0), "the connection idle longest was not closed")
        for conn in idle[1:]:
            self.assertFalse(closed_by_server(conn.sock, timeout=0.01))
        # The others are still kept, and answer on the same connection.
        last = idle[-1]
        sock = last.sock
        samples = self.connection_metrics(last)
        self.assertIs(last.sock, sock)
        self.assertEqual(metric_sum(samples, "mirsplan_http_idle_connections_closed_total", reason="room"), 1)
        self.assertEqual(metric_sum(samples, "mirsplan_http_idle_connections_closed_total", reason="shutdown"), 0)

    def test_after_sigterm_idle_connections_close_at_once_and_answers_say_connection_close(self):
        server = self.start_server("--shutdown-grace-seconds", "5", "--workers", "1")
        self.http = Http(server.base_url)
        scene = self.upload(base.read_bytes(base.abdomen_scene_path()))
        _, plan = self.submit(scene["id"], base.long_request(), cleanup=False)
        self.wait_running(plan["id"])
        idle = kept(self, server)
        start = time.monotonic()
        server.proc.send_signal(signal.SIGTERM)
        self.assertTrue(closed_by_server(idle.sock, timeout=1.0))
        self.assertLess(time.monotonic() - start, 1.0)
        # The running plan holds the server in its grace period: it still
        # answers, each answer ending its connection.
        self.assertIsNone(server.proc.poll())
        head, body, seconds = raw_get(server, "/v1/plans/" + plan["id"])
        self.assertTrue(head.startswith("HTTP/1.1 200"), head)
        self.assertEqual(header(head, "Connection"), ["close"])
        self.assertEqual(header(head, "Keep-Alive"), [])
        self.assertIn(plan["id"].encode(), body)
        self.assertLess(seconds, 2.0)
        self.assertEqual(server.proc.wait(15), 0, server.log_tail())

    def test_an_answer_that_ends_its_connection_does_not_also_offer_to_keep_it(self):
        server = self.start_server("--max-body-bytes", "2000")
        head, _, _ = exchange(server, b"POST /v1/scenes HTTP/1.1\r\nHost: test\r\nContent-Type: application/json\r\n"
                                      b"Content-Length: 5000\r\n\r\n" + b" " * 5000)
        self.assertTrue(head.startswith("HTTP/1.1 413"), head)
        self.assertEqual(header(head, "Connection"), ["close"])
        self.assertEqual(header(head, "Keep-Alive"), [])


    def test_haproxy_config_lets_the_sender_close_idle_connections_first(self):
        # docker/haproxy.cfg against the server's defaults: clients' idle
        # connections to haproxy last as long as a replica keeps its own;
        # haproxy's idle connections to a replica are purged long before the
        # replica would close them, and never need its threads for room.
        help_text = subprocess.run([server_binary(), "--help"], capture_output=True, timeout=20).stdout.decode()
        keep_alive = int(re.search(r"--keep-alive-seconds.*?\n\s+.*?default (\d+)", help_text).group(1))
        with open(os.path.join(REPO_ROOT, "docker", "haproxy.cfg")) as f:
            lines = [line.split("#")[0].strip() for line in f]
        config = [line for line in lines if line]
        self.assertIn("timeout http-keep-alive %ds" % keep_alive, config)
        self.assertFalse([line for line in config if "http-server-close" in line or "httpclose" in line])
        servers = [line for line in config if line.startswith("default-server")]
        self.assertEqual(len(servers), 1)
        words = servers[0].split()
        value = lambda name: words[words.index(name) + 1]  # noqa: E731
        self.assertLess(int(value("pool-purge-delay").rstrip("s")) * 2, keep_alive)
        self.assertLess(int(value("maxconn")) + int(value("pool-max-conn")), HTTP_THREADS)


if __name__ == "__main__":
    import unittest

    unittest.main(verbosity=2)
