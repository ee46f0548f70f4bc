#!/usr/bin/env python3
"""The layering rules, checked on every #include of the tree.

clients -> server -> api -> core, one way. Above core, the core is reached
only through its public headers (<mirsplan/...>); the core's private headers
("narrow_phase/gjk.h", ...) are for the core's own targets and its unit
tests. The core knows no JSON, HTTP, logging or threads of its own (the
thread pool is its own target; a mutex that guards what the caller's runner
runs in parallel is fine). Public headers show no private dependency (libccd, qhull,
NLopt): a user of the package needs only what its headers name.
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
CORE_PRIVATE = ("geometry/", "narrow_phase/", "engines/", "cost/", "optimizers/", "planner/",
                "synthetic/", "thread_pool/", "import/")
# Headers allowed in a public header: the standard library, Eigen, our own
# public ones, and nlohmann-json in the api's documents.
PUBLIC_OK = re.compile(r"^(mirsplan/[a-z_/]+\.h|Eigen/\w+|nlohmann/json\.hpp|[a-z_]+)$")
CORE_FORBIDDEN = re.compile(r"^(nlohmann/|httplib|spdlog/|sqlite3|mirsplan/api/|thread$|future$|"
                            r"iostream$)")


def sources(folder):
    for base, _, names in os.walk(os.path.join(ROOT, folder)):
        for name in names:
            if name.endswith((".h", ".cpp")):
                path = os.path.join(base, name)
                yield os.path.relpath(path, ROOT), open(path, encoding="utf-8").read()


def main():
    problems = []

    def check(path, ok, why):
        if not ok:
            problems.append(f"{path}: {why}")

    for layer in ("api", "server", "clients"):
        for path, text in sources(layer):
            for kind, name in INCLUDE.findall(text):
                check(path, not name.startswith("core/"), f'reaches into core by path: "{name}"')
                check(path, not name.startswith(CORE_PRIVATE), f"includes a core private header: {name}")
                check(path, not (layer == "api" and name.startswith(("server/", "clients/"))),
                      f"api includes a layer above it: {name}")
                check(path, not (layer == "server" and name.startswith("clients/")),
                      f"server includes a client: {name}")
    for path, text in sources("core"):
        own_threads = path.startswith(("core/thread_pool/", "core/include/mirsplan/thread_pool.h"))
        for kind, name in INCLUDE.findall(text):
            if kind == "<" and not own_threads:
                check(path, not CORE_FORBIDDEN.match(name), f"the core must not use <{name}>")
            check(path, not name.startswith(("api/", "server/", "clients/")),
                  f"core includes a layer above it: {name}")
    for folder in ("core/include", "api/include"):
        for path, text in sources(folder):
            for kind, name in INCLUDE.findall(text):
                check(path, kind == "<" and PUBLIC_OK.match(name) is not None,
                      f"a public header includes {kind}{name}: only <mirsplan/...>, the standard "
                      "library, Eigen and nlohmann-json may appear in one")
    for problem in problems:
        print(problem)
    print(f"layering: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
