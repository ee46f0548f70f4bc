#!/usr/bin/python3
"""Throughput and queue latency of mirsplan-server replicas on one PostgreSQL.

Side by side in one run, for the same batch of small plans:
  * plans/s with 1, 2 and 3 replicas on one PostgreSQL database and with one
    SQLite server, every server `--workers 1`;
  * the claim transaction's round trip (mirsplan_database_seconds) and the
    pickup latency of an idle replica (started_at - created_at, and from the
    client: POST returned -> GET shows `running`);
  * the store's cost per plan: round trips and their time (server metrics),
    the servers' and the PostgreSQL cluster's CPU time (/proc), and from that
    what more replicas would add on a machine with more cores.

It starts everything itself: a throwaway PostgreSQL cluster (pg_cluster.py),
a fresh database per configuration, servers on --port 0; and stops it all,
on failure too. Rounds are interleaved across the configurations, so that a
change in the machine's background load hits all of them alike.

    /usr/bin/python3 tests/replicas/bench_replicas.py [--plans 200] [--rounds 5]
        [--server PATH]   (default: $MIRSPLAN_SERVER, else build/server/mirsplan-server)

Needs Debian's postgresql, python3-yaml and python3-jsonschema (mirsplan_http).
A benchmark, not a test: it asserts nothing about timings.
"""

import argparse
import datetime
import json
import math
import os
import shutil
import signal
import statistics
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO_ROOT, "tests", "integration"))

from pg_cluster import PgCluster  # noqa: E402
from mirsplan_http import (  # noqa: E402
    EXAMPLE_REQUEST,
    EXAMPLE_SCENE,
    Http,
    ServerProcess,
    parse_metrics,
    server_binary,
)

CLK_TCK = os.sysconf("SC_CLK_TCK")
# Operations the benchmark itself causes (its wait loop lists plans, each
# /metrics scrape counts plans): left out of the per-plan store cost.
OWN_OPERATIONS = ("list_jobs", "job_counts")
# The ones a worker waits for in its cycle (claim, heartbeats, the end); the
# rest (queue check, insert, the answer's read) are on the POST's path.
WORKER_OPERATIONS = ("claim", "update_job")


# ------------------------------------------------------------------ machine


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def proc_stat(pid):
    """(comm, ppid, utime+stime, cutime+cstime) in seconds, or None if it is gone."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            text = f.read()
    except OSError:
        return None
    comm = text[text.index("(") + 1 : text.rindex(")")]
    fields = text[text.rindex(")") + 2 :].split()
    # fields[0] is field 3 (state): ppid is field 4, utime..cstime fields 14-17.
    return comm, int(fields[1]), (int(fields[11]) + int(fields[12])) / CLK_TCK, \
        (int(fields[13]) + int(fields[14])) / CLK_TCK


def all_pids():
    return [int(p) for p in os.listdir("/proc") if p.isdigit()]


def busy_processes(seconds=1.0, threshold=0.05):
    """Processes other than this one using more than `threshold` of a core over `seconds`."""
    before = {pid: proc_stat(pid) for pid in all_pids()}
    time.sleep(seconds)
    out = []
    for pid in all_pids():
        now, then = proc_stat(pid), before.get(pid)
        if now is None or then is None or pid == os.getpid():
            continue
        share = (now[2] - then[2]) / seconds
        if share > threshold:
            out.append((share, pid, now[0]))
    return sorted(out, reverse=True)


def cpu_busy_seconds():
    """Busy CPU time of the whole machine (all cores) from /proc/stat."""
    with open("/proc/stat") as f:
        fields = [int(x) for x in f.readline().split()[1:]]
    idle = fields[3] + fields[4]  # idle, iowait
    return (sum(fields[:8]) - idle) / CLK_TCK


def load_text():
    return "load average %.2f %.2f %.2f" % os.getloadavg()


class OtherLoad:
    """How much of a core everything else used since it was made: the machine's
    busy time (/proc/stat) less the servers', PostgreSQL's and this process's."""

    def __init__(self, configs, pg_cpu):
        self.configs, self.pg_cpu = configs, pg_cpu
        self.start = self._sample()

    def _sample(self):
        ours = sum(sum((proc_stat(pid) or (0, 0, 0.0, 0.0))[2] for pid in c.pids()) for c in self.configs)
        return time.monotonic(), cpu_busy_seconds(), ours + self.pg_cpu.seconds() + sum(os.times()[:2])

    def cores(self):
        now = self._sample()
        return max(0.0, (now[1] - self.start[1]) - (now[2] - self.start[2])) / (now[0] - self.start[0])


class PgCpu:
    """CPU time of a PostgreSQL cluster: the postmaster, its live children, and
    (via the postmaster's cutime/cstime) the children that exited and were reaped."""

    def __init__(self, cluster):
        with open(os.path.join(cluster.data, "postmaster.pid")) as f:
            self.postmaster = int(f.readline())

    def seconds(self):
        own = proc_stat(self.postmaster)
        if own is None:
            return 0.0
        total = own[2] + own[3]
        for pid in all_pids():
            st = proc_stat(pid)
            if st is not None and st[1] == self.postmaster:
                total += st[2]
        return total


# ------------------------------------------------------------------ helpers


def parse_time(text):
    return datetime.datetime.strptime(text.replace("Z", "+0000"), "%Y-%m-%dT%H:%M:%S.%f%z").timestamp()


def percentile(values, q):
    """Nearest rank: the smallest value with at least q of the values at or below it."""
    ordered = sorted(values)
    return ordered[max(0, math.ceil(q * len(ordered)) - 1)]


def ms(seconds):
    return "%.1f" % (seconds * 1000.0)


class DbStats:
    """mirsplan_database_seconds per operation, summed over replicas; subtractable."""

    def __init__(self, ops=None, attempts=0.0):
        self.ops = ops or {}  # op -> {"sum", "count", "buckets": {le: cumulative}}
        self.attempts = attempts

    @staticmethod
    def scrape(http):
        resp = http.request("GET", "/metrics")
        if resp.status != 200:
            raise RuntimeError("GET /metrics -> %r" % resp)
        _, samples = parse_metrics(resp.body.decode("utf-8"))
        ops, attempts = {}, 0.0
        for name, labels, value in samples:
            if name == "mirsplan_plan_attempts_total":
                attempts += value
            if not name.startswith("mirsplan_database_seconds_"):
                continue
            op = ops.setdefault(labels.get("operation"), {"sum": 0.0, "count": 0.0, "buckets": {}})
            if name.endswith("_bucket"):
                le = float("inf") if labels["le"] == "+Inf" else float(labels["le"])
                op["buckets"][le] = op["buckets"].get(le, 0.0) + value
            elif name.endswith("_sum"):
                op["sum"] += value
            elif name.endswith("_count"):
                op["count"] += value
        return DbStats(ops, attempts)

    def __add__(self, other):
        out = DbStats({}, self.attempts + other.attempts)
        for src in (self, other):
            for op, h in src.ops.items():
                o = out.ops.setdefault(op, {"sum": 0.0, "count": 0.0, "buckets": {}})
                o["sum"] += h["sum"]
                o["count"] += h["count"]
                for le, c in h["buckets"].items():
                    o["buckets"][le] = o["buckets"].get(le, 0.0) + c
        return out

    def __sub__(self, other):
        neg = DbStats({op: {"sum": -h["sum"], "count": -h["count"],
                            "buckets": {le: -c for le, c in h["buckets"].items()}}
                       for op, h in other.ops.items()}, -other.attempts)
        return self + neg

    def quantile_bound(self, op, q):
        """The upper bound of the bucket holding the q-quantile (a bound, not a value)."""
        h = self.ops.get(op)
        if not h or h["count"] <= 0:
            return None
        for le in sorted(h["buckets"]):
            if h["buckets"][le] >= q * h["count"]:
                return le
        return float("inf")


def bound_text(le):
    if le is None:
        return "n/a"
    if le == float("inf"):
        return "> 30 s"
    return "<= %g ms" % (le * 1000.0)


# ------------------------------------------------------------------ servers


class Configuration:
    """One store and its replicas (each `--workers 1`), with the numbers collected for it."""

    def __init__(self, name, binary, store_args, replicas, workdir, queue_limit):
        self.name = name
        self.binary = binary
        self.store_args = store_args
        self.count = replicas
        self.workdir = workdir
        self.queue_limit = queue_limit
        self.servers = []
        self.https = []
        self.scene_id = None
        self.pg_cpu = None  # PgCpu when on PostgreSQL
        self.rates = []
        self.client_rates = []
        self.db = DbStats()
        self.server_cpu = 0.0
        self.database_cpu = 0.0
        self.client_cpu = 0.0  # this process's, while it submits and waits
        self.batch_seconds = 0.0
        self.plans_done = 0
        self.statuses = {}
        self.plan_elapsed_ms = []

    def start(self):
        for i in range(self.count):
            name = "%s-r%d" % (self.name.split()[0], i + 1)
            server = ServerProcess(
                self.binary,
                ["--port", "0", "--workers", "1", "--no-web", "--queue-limit", str(self.queue_limit),
                 "--log-format", "json", "--replica-name", name] + self.store_args,
                os.path.join(self.workdir, name + ".log"),
                cwd=self.workdir,
            )
            self.servers.append(server)
            self.https.append(Http(server.start()))
        with open(EXAMPLE_SCENE, "rb") as f:
            resp = self.https[0].request("POST", "/v1/scenes", f.read())
        if resp.status != 201:
            raise RuntimeError("%s: POST /v1/scenes -> %r" % (self.name, resp))
        self.scene_id = resp.json()["id"]

    def stop(self):
        for server in self.servers:
            try:
                if server.stop(timeout=15) is None:
                    print("note: %s did not stop on SIGTERM, killed" % " ".join(server.args), file=sys.stderr)
            except Exception as e:  # keep stopping the others
                print("note: stopping a server: %s" % e, file=sys.stderr)
                server.kill()

    def log_tails(self):
        return "\n".join("--- %s\n%s" % (s.log_path, s.log_tail(15)) for s in self.servers)

    def pids(self):
        return [s.proc.pid for s in self.servers]

    def snapshot(self):
        """(store metrics, servers' CPU s, database CPU s), the metrics scraped first."""
        db = DbStats()
        for http in self.https:
            db = db + DbStats.scrape(http)
        cpu = sum((proc_stat(pid) or (0, 0, 0.0, 0.0))[2] for pid in self.pids())
        return db, cpu, (self.pg_cpu.seconds() if self.pg_cpu else 0.0)


def request_body(template, scene_id, index):
    doc = json.loads(json.dumps(template))
    doc["scene_id"] = scene_id
    doc["optimizer"]["seed"] = index + 1  # one batch, the same in every configuration
    return json.dumps(doc, separators=(",", ":")).encode("utf-8")


def submit_batch(config, template, plans, threads):
    """POSTs `plans` plans round-robin across the replicas from `threads` threads;
    returns their ids once every one has ended."""
    ids = [None] * plans
    next_index = [0]
    lock = threading.Lock()
    errors = []

    def submitter():
        conns = [http.keep_alive() for http in config.https]
        try:
            while True:
                with lock:
                    i = next_index[0]
                    next_index[0] += 1
                if i >= plans or errors:
                    return
                send = conns[i % config.count][0]
                resp = send("POST", "/v1/plans", request_body(template, config.scene_id, i))
                if resp.status != 202:
                    raise RuntimeError("POST /v1/plans -> %r" % resp)
                ids[i] = resp.json()["id"]
        except Exception as e:
            errors.append(e)
        finally:
            for _, close in conns:
                close()

    workers = [threading.Thread(target=submitter) for _ in range(threads)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    if errors:
        raise errors[0]
    # Wait with a cheap indexed list on one replica: the queue is shared.
    deadline = time.monotonic() + 60 + plans
    for status in ("queued", "running"):
        while True:
            resp = config.https[0].request("GET", "/v1/plans?status=%s&limit=1" % status)
            if resp.status != 200:
                raise RuntimeError("GET /v1/plans -> %r" % resp)
            if not resp.json()["items"]:
                break
            if time.monotonic() > deadline:
                raise RuntimeError("%s: plans still %s after %d s" % (config.name, status, 60 + plans))
            time.sleep(0.1)
    return ids


def run_round(config, template, plans, threads):
    db0, cpu0, pg0 = config.snapshot()
    started, client0 = time.monotonic(), sum(os.times()[:2])
    ids = submit_batch(config, template, plans, threads)
    client_seconds = time.monotonic() - started
    config.client_cpu += sum(os.times()[:2]) - client0
    db1, cpu1, pg1 = config.snapshot()
    config.db = config.db + (db1 - db0)
    config.server_cpu += cpu1 - cpu0
    config.database_cpu += pg1 - pg0
    config.plans_done += plans
    docs = []
    for i, pid in enumerate(ids):
        resp = config.https[i % config.count].request("GET", "/v1/plans/" + pid)
        if resp.status != 200:
            raise RuntimeError("GET /v1/plans/%s -> %r" % (pid, resp))
        docs.append(resp.json())
    for d in docs:
        config.statuses[d["status"]] = config.statuses.get(d["status"], 0) + 1
        if d.get("progress", {}).get("elapsed_ms") is not None:
            config.plan_elapsed_ms.append(d["progress"]["elapsed_ms"])
    first = min(parse_time(d["created_at"]) for d in docs)
    last = max(parse_time(d["finished_at"]) for d in docs if d.get("finished_at"))
    config.batch_seconds += max(last - first, 1e-3)
    config.rates.append(plans / max(last - first, 1e-3))
    config.client_rates.append(plans / client_seconds)


def measure_pickups(config, template, count):
    """One plan at a time onto idle replicas (round-robin): the server's
    started_at - created_at, and the client's POST returned -> GET shows it running."""
    conns = [http.keep_alive() for http in config.https]
    server_ms, client_s, get_rtts = [], [], []
    already_running = 0
    db0, _, _ = config.snapshot()
    try:
        for k in range(count):
            send = conns[k % config.count][0]
            resp = send("POST", "/v1/plans", request_body(template, config.scene_id, 10000 + k))
            posted = time.monotonic()
            if resp.status != 202:
                raise RuntimeError("POST /v1/plans -> %r" % resp)
            doc = resp.json()
            if doc["status"] != "queued":
                already_running += 1
                client_s.append(0.0)
            else:
                # As fast as one keep-alive connection goes: the resolution is one GET.
                while doc["status"] == "queued":
                    t = time.monotonic()
                    doc = send("GET", "/v1/plans/" + doc["id"]).json()
                    get_rtts.append(time.monotonic() - t)
                client_s.append(time.monotonic() - posted)
            deadline = time.monotonic() + 60
            while doc["status"] in ("queued", "running"):
                if time.monotonic() > deadline:
                    raise RuntimeError("%s: plan %s did not end" % (config.name, doc["id"]))
                time.sleep(0.005)
                doc = send("GET", "/v1/plans/" + doc["id"]).json()
            server_ms.append((parse_time(doc["started_at"]) - parse_time(doc["created_at"])) * 1000.0)
            time.sleep(0.03)  # every dispatcher back in its wait before the next one
    finally:
        for _, close in conns:
            close()
    db1, _, _ = config.snapshot()
    return {"server_ms": server_ms, "client_s": client_s, "get_rtts": get_rtts,
            "already_running": already_running, "db": db1 - db0}


# ------------------------------------------------------------------ report


def per_plan_cost(config, only=None):
    ops = {op: h for op, h in config.db.ops.items()
           if op not in OWN_OPERATIONS and h["count"] > 0 and (only is None or op in only)}
    n = config.plans_done
    trips = sum(h["count"] for h in ops.values()) / n
    seconds = sum(h["sum"] for h in ops.values()) / n
    breakdown = ", ".join("%s %.2f x %.2f ms" % (op, h["count"] / n, h["sum"] / h["count"] * 1000)
                          for op, h in sorted(ops.items(), key=lambda kv: -kv[1]["sum"]))
    return trips, seconds, breakdown


def claim_line(label, db):
    h = db.ops.get("claim")
    if not h or h["count"] <= 0:
        return "  %s: no claims recorded" % label
    return ("  %s: %d claims, mean %s ms; p50 %s, p99 %s (bucket upper bounds)"
            % (label, h["count"], ms(h["sum"] / h["count"]),
               bound_text(db.quantile_bound("claim", 0.5)), bound_text(db.quantile_bound("claim", 0.99))))


def latency_line(label, values_ms):
    return "%s p50 %.1f ms, p99 %.1f ms, max %.1f ms (n=%d)" % (
        label, percentile(values_ms, 0.5), percentile(values_ms, 0.99), max(values_ms), len(values_ms))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plans", type=int, default=200, help="plans per round (default 200)")
    parser.add_argument("--rounds", type=int, default=5, help="rounds per configuration (default 5)")
    parser.add_argument("--server", default=os.environ.get("MIRSPLAN_SERVER") or server_binary(),
                        help="the mirsplan-server binary (default $MIRSPLAN_SERVER or the build's)")
    parser.add_argument("--pickups", type=int, default=100, help="single submissions for the pickup latency")
    parser.add_argument("--client-threads", type=int, default=4, help="submitting threads (default 4)")
    parser.add_argument("--steps", type=int, default=20, help="the plan request's steps (default 20)")
    parser.add_argument("--max-evaluations", type=int, default=50,
                        help="the plan request's optimizer.max_evaluations (default 50)")
    args = parser.parse_args()
    binary = os.path.abspath(args.server)
    if not os.access(binary, os.X_OK):
        sys.exit("no executable mirsplan-server at %s (--server PATH)" % binary)

    # SIGTERM (e.g. from a CI timeout) unwinds like Ctrl-C, so the finally below cleans up.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))

    with open(EXAMPLE_REQUEST) as f:
        template = json.load(f)
    template["steps"] = args.steps
    template["optimizer"]["max_evaluations"] = args.max_evaluations
    template["optimizer"]["restarts"] = 1

    cores = os.cpu_count()
    print("mirsplan replicas benchmark: %s" % binary)
    print("machine: %d cores (nproc), %s; %s" % (cores, cpu_model(), load_text()))
    hogs = busy_processes()
    if hogs:
        print("busy before the start (over 1 s): " +
              ", ".join("%s[%d] %.0f%%" % (comm, pid, share * 100) for share, pid, comm in hogs))
        if sum(s for s, _, _ in hogs) > 0.25:
            print("WARNING: other processes use %.0f%% of a core: the numbers below share the machine"
                  % (sum(s for s, _, _ in hogs) * 100))
    else:
        print("busy before the start: nothing above 5% of a core")
    print("batch: %d plans a round, %d rounds per configuration (interleaved), %d client threads; plan: "
          "synthetic abdomen, steps %d, optimizer.max_evaluations %d, restarts 1, seed 1..%d"
          % (args.plans, args.rounds, args.client_threads, args.steps, args.max_evaluations, args.plans))
    print("every server runs --workers 1, so that %d replicas (one planning thread each) share the "
          "%d cores fairly; PostgreSQL 15 (fsync=off, as pg_cluster.py sets it) gets a fresh database "
          "per configuration; SQLite is on disk in a fresh --data-dir" % (3, cores))
    sys.stdout.flush()

    workdir = tempfile.mkdtemp(prefix="mirsplan-bench-")
    cluster = None
    configs = []
    ok = False
    try:
        cluster = PgCluster()
        cluster.start()
        pg_cpu = PgCpu(cluster)
        queue_limit = max(64, args.plans + 16)
        for n in (1, 2, 3):
            url = cluster.url(cluster.create_database())
            c = Configuration("PostgreSQL %d replica%s" % (n, "s" if n > 1 else ""), binary,
                              ["--database", url], n, workdir, queue_limit)
            c.pg_cpu = pg_cpu
            configs.append(c)
        sqlite_dir = os.path.join(workdir, "sqlite-data")
        configs.append(Configuration("SQLite 1 server", binary, ["--data-dir", sqlite_dir], 1, workdir,
                                     queue_limit))
        for c in configs:
            c.start()

        # Warm-up (untimed): connections, caches, the scene loaded on every replica.
        for c in configs:
            submit_batch(c, template, 4 * c.count, args.client_threads)
        share = OtherLoad(configs, pg_cpu)
        for r in range(args.rounds):
            for c in configs:
                run_round(c, template, args.plans, args.client_threads)
            print("round %d/%d: %s" % (r + 1, args.rounds,
                                       ", ".join("%s %.1f/s" % (c.name, c.rates[-1]) for c in configs)))
            sys.stdout.flush()
        others_rounds = share.cores()

        share = OtherLoad(configs, pg_cpu)
        pickups = {}
        for c in configs:
            pickups[c.name] = measure_pickups(c, template, args.pickups)
        others_pickups = share.cores()
        vacuums = {}
        for c in configs[:3]:
            database = c.store_args[1].rsplit("/", 1)[1]
            rows = cluster.psql("SELECT COALESCE(SUM(autovacuum_count + autoanalyze_count), 0) "
                                "FROM pg_stat_user_tables WHERE relname = 'plans'", database)
            vacuums[c.name] = int(rows[0][0]) if rows else 0
        ok = True
    except (KeyboardInterrupt, SystemExit):
        print("\ninterrupted; stopping the servers and PostgreSQL", file=sys.stderr)
        raise
    except BaseException:
        print("\nbenchmark failed; server log tails:", file=sys.stderr)
        for c in configs:
            print(c.log_tails(), file=sys.stderr)
        if cluster is not None:
            print("--- postgres.log\n" + cluster.log_tail(), file=sys.stderr)
        raise
    finally:
        for c in configs:
            c.stop()
        if cluster is not None:
            cluster.remove()
        shutil.rmtree(workdir, ignore_errors=True)

    # ---------------------------------------------------------------- throughput
    base = statistics.median(configs[0].rates)
    print()
    print("Throughput: time from the first plan's created_at to the last finished_at (ms timestamps)")
    print("%-24s %6s %14s %12s %10s %16s" % ("configuration", "rounds", "median plans/s", "worst", "ratio*",
                                              "client plans/s"))
    for c in configs:
        med = statistics.median(c.rates)
        print("%-24s %6d %14.1f %12.1f %9.2fx %16.1f" % (c.name, len(c.rates), med, min(c.rates), med / base,
                                                          statistics.median(c.client_rates)))
    print("* median / median of PostgreSQL 1 replica. client plans/s: from the first POST to the wait "
          "loop seeing the queue empty (polls every 100 ms).")
    for c in configs:
        bad = {k: v for k, v in c.statuses.items() if k != "succeeded"}
        if bad or c.db.attempts != c.plans_done:
            print("note %s: statuses %s, attempts %d for %d plans" % (c.name, c.statuses, c.db.attempts,
                                                                     c.plans_done))
    print("other processes during the rounds: %.0f%% of a core on average (busy CPU in /proc/stat less "
          "the servers', PostgreSQL's and this client's)" % (100 * others_rounds))
    sqlite = configs[-1]
    sqlite_cpu = sqlite.server_cpu / sqlite.plans_done
    print("per-plan CPU on the SQLite server: %s ms (process utime+stime over the rounds / plans, HTTP "
          "included); the planner's own elapsed_ms: median %.1f ms; the client's CPU: %s ms per plan"
          % (ms(sqlite_cpu), statistics.median(sqlite.plan_elapsed_ms), ms(sqlite.client_cpu / sqlite.plans_done)))

    # ---------------------------------------------------------------- latency
    print()
    print("Claim transaction round trip (mirsplan_database_seconds{operation=\"claim\"}, all replicas; "
          "empty claims included):")
    for c in configs:
        print(c.name + ":")
        print(claim_line("under load (batch rounds)", c.db))
        print(claim_line("idle (pickup runs)", pickups[c.name]["db"]))
    print()
    print("Pickup latency of an idle replica, %d single submissions (round-robin; each ends before the next; "
          "other processes meanwhile: %.0f%% of a core):" % (args.pickups, 100 * others_pickups))
    for c in configs:
        p = pickups[c.name]
        print(c.name + ":")
        print("  " + latency_line("server started_at - created_at:", p["server_ms"]))
        slow = sorted(p["server_ms"], reverse=True)[:3]
        print("    slowest three: %s ms" % ", ".join("%.0f" % v for v in slow))
        rtt = "%.2f ms" % (statistics.mean(p["get_rtts"]) * 1000) if p["get_rtts"] else "n/a"
        print("  " + latency_line("client POST returned -> GET running:", [s * 1000 for s in p["client_s"]])
              + "; resolution one GET, mean %s; %d already running in the POST's answer (counted 0)"
              % (rtt, p["already_running"]))

    # ---------------------------------------------------------------- store cost
    print()
    print("Store cost per plan over the batch rounds (server metrics; %s left out: the benchmark's own; "
          "a round trip is one operation, though a PostgreSQL claim is 4 statements: BEGIN, SELECT ... FOR "
          "UPDATE SKIP LOCKED, UPDATE with its pg_notify, COMMIT):" % "/".join(OWN_OPERATIONS))
    for c in configs:
        trips, seconds, breakdown = per_plan_cost(c)
        statements = ""
        if c.pg_cpu:
            claims = c.db.ops.get("claim", {"count": 0})["count"] / c.plans_done
            statements = " (%.2f statements)" % (trips + 3 * claims)
        line = "%s: %.2f round trips%s, %s ms in the store per plan; servers' CPU %s ms/plan" % (
            c.name, trips, statements, ms(seconds), ms(c.server_cpu / c.plans_done))
        if c.pg_cpu:
            line += "; PostgreSQL CPU %s ms/plan" % ms(c.database_cpu / c.plans_done)
        print(line)
        print("  (count per plan x mean) " + breakdown)
        if c.name in vacuums:
            print("  autovacuum/autoanalyze runs on plans during the whole run: %d" % vacuums[c.name])

    # ---------------------------------------------------------------- projection
    one, three = configs[0], configs[2]
    r1 = statistics.median(one.rates)
    r3 = statistics.median(three.rates)
    db_cpu = max(three.database_cpu / three.plans_done, 1e-6)
    rep_cpu = three.server_cpu / three.plans_done
    _, worker_store_s, _ = per_plan_cost(one, WORKER_OPERATIONS)
    planner_s = statistics.median(one.plan_elapsed_ms) / 1000.0
    bound = 1.0 / db_cpu
    print()
    print("What a fourth replica would add (a machine with a free core per replica and one for PostgreSQL):")
    print("  one replica's worker cycle per plan: 1 / %.1f plans/s = %s ms = planner %s ms (median elapsed_ms)"
          " + claim and end/heartbeat writes %s ms + %s ms other"
          % (r1, ms(1 / r1), ms(planner_s), ms(worker_store_s), ms(1 / r1 - planner_s - worker_store_s)))
    print("  PostgreSQL CPU per plan (3 replicas): %s ms -> one database core bounds the queue at "
          "1 / %s ms = %.0f plans/s" % (ms(db_cpu), ms(db_cpu), bound))
    print("  4 replicas ~ min(4 x %.1f, %.0f) = %.1f plans/s, i.e. the fourth adds ~%.1f plans/s; "
          "replicas before the database core is the limit: %.0f / %.1f = %.1f"
          % (r1, bound, min(4 * r1, bound), min(4 * r1, bound) - min(3 * r1, bound), bound, r1, bound / r1))
    client_cpu = three.client_cpu / three.plans_done
    need = rep_cpu + db_cpu + client_cpu
    print("  cross-check on this machine (3 replicas): CPU per plan = servers %s + PostgreSQL %s + client %s "
          "= %s ms, so %d cores give ~%d / %s ms = %.0f plans/s when saturated (measured: median %.1f, "
          "all rounds %.1f)" % (ms(rep_cpu), ms(db_cpu), ms(client_cpu), ms(need), cores, cores, ms(need),
                                cores / need, r3, three.plans_done / three.batch_seconds))
    print("finished: " + load_text())
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
