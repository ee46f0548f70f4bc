"""The scene cache's bound (issue 13, item 2), measured on the real server.

Uploads N scenes of P points each one after another to one mirsplan-server
with --scene-cache-mb C, sampling its resident memory (VmRSS) after each
upload and its peak (VmHWM) at the end; plans on the first scene before the
others evict it and again after, when it is rebuilt from the store. Checks:
the peak stays under C plus the stated overhead, the cache evicted, and the
two plans' results are byte for byte the same (but for elapsed_ms, the one
wall-clock field).

The overhead: the process itself (BASE_MIB) and the build in flight (an upload,
or a rebuild after an eviction), which holds its body or stored document, the
parsed points, qhull's working memory, the hulls under construction and the
new scene while the old ones are still cached: at most BUILDS times one built
scene's size (measured: 4.6 for twenty 1,000,000-point scenes, 2.9 for
twelve 200,000-point ones).

As a script (the README's measurement; about 2 minutes idle on 2 cores):
    /usr/bin/python3 tests/integration/scene_cache.py [--scenes 20] [--points 100000]
        [--cache-mb 256]
--points is per organ (10 organs, so 100000 makes a 1,000,000-point scene).
test_server.SceneCacheTest runs the same check on smaller scenes.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from mirsplan_http import Http, ServerProcess, metric_sum, parse_metrics, server_binary  # noqa: E402

MIB = 1 << 20
BASE_MIB = 40
BUILDS = 5


def cli_binary():
    """The CLI beside the server's build (or $MIRSPLAN_CLI)."""
    path = os.environ.get("MIRSPLAN_CLI")
    if path:
        return os.path.abspath(path)
    build = os.path.dirname(os.path.dirname(server_binary()))
    return os.path.join(build, "clients", "cli", "mirsplan")


def generate(folder, seed, points):
    """A scene-gen scene (10 organs of `points` each) and its plan request."""
    scene = os.path.join(folder, "scene-%d.json" % seed)
    request = os.path.join(folder, "request-%d.json" % seed)
    subprocess.run(
        [cli_binary(), "scene-gen", "--seed", str(seed), "--points", str(points), "--scene-out", scene,
         "--request-out", request],
        check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(scene, "rb") as f:
        body = f.read()
    with open(request) as f:
        plan_request = json.load(f)
    os.unlink(scene)
    os.unlink(request)
    return body, plan_request


def memory_kib(pid, field):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise AssertionError("no %s in /proc/%d/status" % (field, pid))


def cache_metrics(http):
    _, samples = parse_metrics(http.request("GET", "/metrics").body.decode())
    return {name: metric_sum(samples, "mirsplan_scene_cache_" + name + suffix)
            for name, suffix in (("bytes", ""), ("limit_bytes", ""), ("scenes", ""), ("hits", "_total"),
                                 ("rebuilds", "_total"), ("evictions", "_total"))}


def plan_result(http, scene_id, request):
    body = dict(request, scene_id=scene_id)
    resp = http.request("POST", "/v1/plans?wait=120", body=json.dumps(body).encode())
    if resp.status != 200:
        raise AssertionError("plan on %s: %d %s" % (scene_id, resp.status, resp.body[:300]))
    plan = resp.json()
    if plan["status"] != "succeeded":
        raise AssertionError("plan on %s ended %s" % (scene_id, plan["status"]))
    result = plan["result"]
    result.pop("elapsed_ms")
    return json.dumps(result, sort_keys=True)


def run(http, pid, scenes, points, report=print):
    """Uploads `scenes` scenes; returns the figures the checks need."""
    folder = tempfile.mkdtemp(prefix="scene-cache-")
    ids, upload_seconds, rss_after = [], [], []
    first_request = None
    try:
        rss_start = memory_kib(pid, "VmRSS")
        for k in range(scenes):
            body, request = generate(folder, k + 1, points)
            started = time.monotonic()
            resp = http.request("POST", "/v1/scenes", body=body)
            upload_seconds.append(time.monotonic() - started)
            if resp.status != 201:
                raise AssertionError("upload %d: %d %s" % (k + 1, resp.status, resp.body[:300]))
            ids.append(resp.json()["id"])
            del body
            if k == 0:
                first_request = request
                started = time.monotonic()
                before = plan_result(http, ids[0], first_request)
                plan_before_s = time.monotonic() - started
            rss_after.append(memory_kib(pid, "VmRSS"))
            m = cache_metrics(http)
            report("upload %2d: %5.1f s, RSS %6.1f MiB, cache %6.1f MiB in %d scenes, %d evictions"
                   % (k + 1, upload_seconds[-1], rss_after[-1] / 1024, m["bytes"] / MIB, m["scenes"],
                      m["evictions"]))
        started = time.monotonic()
        after = plan_result(http, ids[0], first_request)
        plan_after_s = time.monotonic() - started
        m = cache_metrics(http)
        figures = {
            "rss_start_mib": rss_start / 1024,
            "rss_end_mib": memory_kib(pid, "VmRSS") / 1024,
            "rss_peak_mib": memory_kib(pid, "VmHWM") / 1024,
            "rss_after_mib": [r / 1024 for r in rss_after],
            "limit_mib": m["limit_bytes"] / MIB,
            "cache_mib": m["bytes"] / MIB,
            "scene_mib": m["bytes"] / max(m["scenes"], 1) / MIB,
            "evictions": m["evictions"],
            "rebuilds": m["rebuilds"],
            "same_plan": before == after,
            "plan_before_s": plan_before_s,
            "plan_after_s": plan_after_s,
            "upload_median_s": sorted(upload_seconds)[len(upload_seconds) // 2],
        }
        report("plan on the first scene: %.2f s before, %.2f s after its eviction (rebuilt); "
               "results %s" % (plan_before_s, plan_after_s,
                               "byte-identical" if figures["same_plan"] else "DIFFERENT"))
        report("RSS: %.1f MiB at start, %.1f at the end, peak %.1f; cache limit %.0f MiB, so the "
               "overhead past it is %.1f MiB; one built scene %.1f MiB; %d evictions, %d rebuilds"
               % (figures["rss_start_mib"], figures["rss_end_mib"], figures["rss_peak_mib"],
                  figures["limit_mib"], figures["rss_peak_mib"] - figures["limit_mib"],
                  figures["scene_mib"], figures["evictions"], figures["rebuilds"]))
        return figures
    finally:
        for name in os.listdir(folder):
            os.unlink(os.path.join(folder, name))
        os.rmdir(folder)


def check(figures):
    """The claims, as (ok, message) pairs."""
    overhead_mib = BASE_MIB + BUILDS * figures["scene_mib"]
    return [
        (figures["same_plan"], "the first scene's plan is byte-identical after its eviction"),
        (figures["evictions"] > 0, "the cache evicted scenes"),
        (figures["rebuilds"] >= 1, "the first scene was rebuilt from the store"),
        (figures["cache_mib"] <= figures["limit_mib"], "the cache holds no more than its limit"),
        (figures["rss_peak_mib"] <= figures["limit_mib"] + overhead_mib,
         "peak RSS %.1f MiB <= limit %.0f + overhead %.0f MiB (%d + %d x %.1f)"
         % (figures["rss_peak_mib"], figures["limit_mib"], overhead_mib, BASE_MIB, BUILDS,
            figures["scene_mib"])),
    ]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenes", type=int, default=20)
    parser.add_argument("--points", type=int, default=100000, help="points per organ (10 organs)")
    parser.add_argument("--cache-mb", type=int, default=256)
    parser.add_argument("--workers", default="2")
    args = parser.parse_args()
    folder = tempfile.mkdtemp(prefix="scene-cache-server-")
    server = ServerProcess(
        server_binary(),
        ["--port", "0", "--data-dir", os.path.join(folder, "data"), "--workers", args.workers,
         "--scene-cache-mb", str(args.cache_mb)],
        os.path.join(folder, "server.log"))
    with open("/proc/cpuinfo") as f:
        model = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), "?")
    print("machine: %d cores, %s; %d scenes of %d points (10 organs), --scene-cache-mb %d, "
          "--workers %s" % (os.cpu_count(), model, args.scenes, 10 * args.points, args.cache_mb,
                            args.workers))
    try:
        base = server.start()
        figures = run(Http(base, timeout=600), server.proc.pid, args.scenes, args.points)
    finally:
        server.stop()
        subprocess.run(["rm", "-rf", folder], check=False)
    failed = 0
    for ok, message in check(figures):
        print(("ok      " if ok else "FAILED  ") + message)
        failed += not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
