#!/usr/bin/env python3
"""The layering rules, checked on every #include of the tree.

clients -> server -> api -> core, one way. Above core, the core is reached
only through its public headers (<mirsplan/...>); the core's private headers
("narrow_phase/gjk.h", ...) are for the core's own targets and its unit
tests, and likewise the api's ("json/json_reader.h", ...) for the api's. The
private folders are read from the tree (every folder of core/ and api/ but
include/), so a new one is covered the day it appears. Every quoted include
must name exactly one file: beside the includer, from the root
("server/http/auth.h"), or a private header of the includer's layer.
The core knows no JSON, HTTP, logging or threads of its own (the thread
pool is its own target; a mutex that guards what the caller's runner runs in
parallel is fine). Public headers show no private dependency (libccd, qhull,
NLopt): a user of the package needs only what its headers name. Unit tests
mirror the source tree: tests/<layer>/<folder>/test_*.cpp for <layer>/<folder>/.
"""
import functools
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
LAYERS = ("core", "api", "server", "clients")  # each may include only those before it
# Headers allowed in a public header: the standard library, Eigen, our own
# public ones, and nlohmann-json in the api's documents.
PUBLIC_OK = re.compile(r"^(mirsplan/[a-z_/]+\.h|Eigen/\w+|nlohmann/json\.hpp|[a-z_]+)$")
CORE_FORBIDDEN = re.compile(r"^(nlohmann/|httplib|spdlog/|sqlite3|mirsplan/api/|thread$|future$|"
                            r"iostream$)")
# Unit-test folders and the source folders they mirror.
TEST_MIRRORS = {"tests/core": "core", "tests/api": "api", "tests/server": "server",
                "tests/clients": "clients"}


@functools.lru_cache(maxsize=None)
def folders(layer):
    """The private folders of a layer: every folder in it but include/."""
    top = os.path.join(ROOT, layer)
    return tuple(sorted(d for d in os.listdir(top)
                        if os.path.isdir(os.path.join(top, d)) and d != "include"))


def sources(folder):
    for base, dirs, names in os.walk(os.path.join(ROOT, folder)):
        dirs[:] = [d for d in dirs if d != "node_modules"]
        for name in names:
            if name.endswith((".h", ".cpp")):
                path = os.path.join(base, name)
                yield os.path.relpath(path, ROOT), open(path, encoding="utf-8").read()


def private_header(layer, name):
    """True when the quoted include names a private header of core or api."""
    return (name.split("/")[0] in folders(layer)
            and os.path.isfile(os.path.join(ROOT, layer, name)))


def candidates(path, name):
    """The files a quoted include could mean, as the build's include paths allow."""
    layer = path.split("/")[0]
    places = [os.path.dirname(path), ""]
    if layer in ("core", "api"):
        places.append(layer)
    found = {os.path.normpath(os.path.join(p, name)) for p in places
             if os.path.isfile(os.path.join(ROOT, p, name))}
    return found


def main():
    problems = []

    def check(path, ok, why):
        if not ok:
            problems.append(f"{path}: {why}")

    generated = {"mirsplan/version.h"}  # configured into the build tree
    for layer in LAYERS:
        below = LAYERS[:LAYERS.index(layer)]
        above = LAYERS[LAYERS.index(layer) + 1:]
        for path, text in sources(layer):
            for kind, name in INCLUDE.findall(text):
                for other in above:
                    check(path, not name.startswith(other + "/"),
                          f"{layer} includes a layer above it: {name}")
                if kind == '"' and name not in generated:
                    found = candidates(path, name)
                    check(path, len(found) == 1,
                          f'"{name}" names {len(found)} files ({", ".join(sorted(found)) or "none"})')
                for lower in ("core", "api"):
                    if lower in below:
                        check(path, not name.startswith(lower + "/"),
                              f'reaches into {lower} by path: "{name}"')
                        check(path, kind == "<" or not private_header(lower, name)
                              or any(c.startswith(layer + "/") for c in candidates(path, name)),
                              f"includes a {lower} private header: {name}")
                check(path, not (layer != "clients" and name.endswith("pd_baseline.h")),
                      "the benchmark baseline is the CLI's")
    for path, text in sources("core"):
        own_threads = path.startswith(("core/thread_pool/", "core/include/mirsplan/thread_pool.h"))
        for kind, name in INCLUDE.findall(text):
            if kind == "<" and not own_threads:
                check(path, not CORE_FORBIDDEN.match(name), f"the core must not use <{name}>")
    for folder in ("core/include", "api/include"):
        for path, text in sources(folder):
            for kind, name in INCLUDE.findall(text):
                check(path, kind == "<" and PUBLIC_OK.match(name) is not None,
                      f"a public header includes {kind}{name}: only <mirsplan/...>, the standard "
                      "library, Eigen and nlohmann-json may appear in one")
    for tests, source in TEST_MIRRORS.items():
        for base, dirs, names in os.walk(os.path.join(ROOT, tests)):
            rel = os.path.relpath(base, os.path.join(ROOT, tests))
            mirrored = os.path.normpath(os.path.join(ROOT, source, rel))
            where = os.path.relpath(base, ROOT)
            check(where, os.path.isdir(mirrored),
                  f"tests a folder that does not exist: {os.path.relpath(mirrored, ROOT)}")
            for name in names:
                check(f"{where}/{name}", name.startswith("test_") and name.endswith(".cpp"),
                      "a unit test file is named test_<what it tests>.cpp")
    for problem in problems:
        print(problem)
    print(f"layering: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
