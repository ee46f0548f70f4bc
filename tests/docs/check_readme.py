#!/usr/bin/python3
"""Keeps README.md and docs/ true.

Every fenced code block of README.md is marked, on the line right before its
opening fence, with what makes it true:

  <!-- check: run [python=PATH] -->  run here, in order, in a scratch copy of
                                     the checkout (sh/bash blocks with bash -e,
                                     python blocks with PATH, default python3)
  <!-- check: serve -->              started in the background as a server
                                     (MIRSPLAN_PORT=0, a free port); the later
                                     blocks run with its address put in for
                                     127.0.0.1:8080, and it must stop cleanly
                                     on SIGTERM at the end
  <!-- check: file PATH TEST -->     equal to PATH byte for byte, and PATH is
                                     run by the CTest test TEST
  <!-- check: setup -->              the set-up commands, too slow to run here:
                                     each line is `bash SCRIPT`, and SCRIPT is
                                     what .ci/run runs or starts with the build
                                     that tests/run.sh runs first

A block fenced as ```text is output, not a command, and needs no mark. Any
other block without a mark fails the check, and so does an indented code block.

Without --build (the CTest test `docs`) it checks the marks, the `file` and
`setup` blocks, that every relative link and #anchor in README.md and
docs/*.md resolves, and that docs/routes.md is what api/openapi.yaml gives.
With --build BUILD (the CTest test `readme_commands`) it also runs the `run`
and `serve` blocks against that build. --write-routes rewrites docs/routes.md.

  /usr/bin/python3 tests/docs/check_readme.py [--build build] [--write-routes]
"""

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unicodedata
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
DEFAULT_ADDRESS = "127.0.0.1:8080"
FENCE = re.compile(r"^(```+|~~~+)\s*([\w+-]*)\s*$")
MARK = re.compile(r"^<!--\s*check:\s*(.*?)\s*-->\s*$")
OUTPUT_LANGUAGES = {"text", "output"}
SHELL_LANGUAGES = {"sh", "bash", "shell"}


class Block:
    def __init__(self, line, language, text, mark):
        self.line, self.language, self.text, self.mark = line, language, text, mark

    def where(self):
        return "README.md:%d (```%s)" % (self.line, self.language)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def fenced_blocks(text):
    """The fenced blocks of a Markdown text, each with the mark above it."""
    lines, blocks, i = text.split("\n"), [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        fence, start = m.group(1), i
        j = i + 1
        while j < len(lines) and not lines[j].startswith(fence[0] * len(fence)):
            j += 1
        if j == len(lines):
            raise SystemExit("README.md:%d: a code fence that is never closed" % (start + 1))
        mark = MARK.match(lines[start - 1]) if start > 0 else None
        body = "\n".join(lines[start + 1:j]) + "\n"
        blocks.append(Block(start + 1, m.group(2).lower(), body, mark.group(1) if mark else None))
        i = j + 1
    return blocks


def outside_fences(text):
    """(line number, line) of the lines outside fenced blocks."""
    inside = None
    for n, line in enumerate(text.split("\n"), 1):
        m = FENCE.match(line)
        if inside is None and m:
            inside = m.group(1)
        elif inside is not None and line.startswith(inside[0] * len(inside)):
            inside = None
        elif inside is None:
            yield n, line


def indented_code(text):
    """Lines that start an indented code block (4 spaces after a blank line)."""
    previous = ""
    for n, line in outside_fences(text):
        if line.startswith("    ") and line.strip() and not previous.strip():
            yield n
        previous = line


# Links and anchors -----------------------------------------------------------

LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML_ANCHOR = re.compile(r"<a\s+(?:id|name)=\"([^\"]+)\"")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def slug(heading):
    """GitHub's anchor of a heading: its text, lower case, punctuation dropped,
    spaces as hyphens."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links: their text
    text = re.sub(r"<[^>]+>", "", text).replace("`", "").replace("*", "")
    kept = []
    for ch in text.lower():
        cat = unicodedata.category(ch)
        if ch in " -_" or cat[0] in "LMN":
            kept.append("-" if ch == " " else ch)
    return "".join(kept)


def anchors(path, cache={}):
    if path not in cache:
        found, seen = set(), {}
        for _, line in outside_fences(read(path)):
            found.update(HTML_ANCHOR.findall(line))
            m = HEADING.match(line)
            if m:
                base = slug(m.group(2))
                n = seen.get(base, 0)
                seen[base] = n + 1
                found.add(base if n == 0 else "%s-%d" % (base, n))
        cache[path] = found
    return cache[path]


def check_links(paths):
    errors = []
    for path in paths:
        name = os.path.relpath(path, REPO)
        for n, line in outside_fences(read(path)):
            for target in LINK.findall(re.sub(r"`[^`]*`", "", line)):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                    continue  # http:, https:, mailto:
                file_part, _, fragment = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
                if not os.path.exists(resolved):
                    errors.append("%s:%d: link to %s: no such file" % (name, n, target))
                elif fragment and resolved.endswith(".md") and fragment not in anchors(resolved):
                    errors.append("%s:%d: link to %s: %s has no heading or anchor #%s"
                                  % (name, n, target, os.path.relpath(resolved, REPO), fragment))
    return errors


# docs/routes.md from api/openapi.yaml ----------------------------------------

ROUTES_PAGE = "docs/routes.md"
OPENAPI = "api/openapi.yaml"
METHODS = ("get", "post", "put", "patch", "delete", "options")


def routes_page():
    import yaml  # Debian's python3-yaml, as the HTTP tests use

    contract = yaml.safe_load(read(os.path.join(REPO, OPENAPI)))

    def resolve(node):  # a local $ref ('#/components/...') to what it names
        while isinstance(node, dict) and "$ref" in node:
            target = contract
            for key in node["$ref"].lstrip("#/").split("/"):
                target = target[key]
            node = target
        return node

    rows = []
    for path, item in contract["paths"].items():
        for method in METHODS:
            if method in item:
                op = item[method]
                parameters = [resolve(p) for p in item.get("parameters", []) + op.get("parameters", [])]
                query = "&".join("%s=" % p["name"] for p in parameters if p.get("in") == "query")
                answers = ", ".join(sorted(code for code in op.get("responses", {}) if code != "default"))
                rows.append("| `%s %s%s` | %s | %s |" % (method.upper(), path, "?" + query if query else "",
                                                       op.get("summary", "").strip(), answers))
    return "\n".join([
        "# Routes",
        "",
        "<!-- Generated from api/openapi.yaml by tests/docs/check_readme.py --write-routes:",
        "     edit the contract, not this page. The `docs` test fails when they differ. -->",
        "",
        "Every route of `mirsplan-server`'s API, as [api/openapi.yaml](../api/openapi.yaml)",
        "defines it (the server also serves that file at `/openapi.yaml`): its summary and the",
        "statuses it answers with besides a problem document for the unexpected. The contract",
        "has each route's parameters, bodies and answers in full; [http.md](http.md) says what",
        "all routes share (errors, auth, shutdown, connections), and which paths are served",
        "outside the contract (the web UI, `OPTIONS`).",
        "",
        "| route | summary | answers |",
        "|---|---|---|",
    ] + rows) + "\n"


# The set-up, file and run blocks ----------------------------------------------

def add_test_call(name):
    """The text of `add_test(NAME name ...)` in tests/CMakeLists.txt."""
    text = read(os.path.join(REPO, "tests", "CMakeLists.txt"))
    m = re.search(r"add_test\(\s*NAME\s+%s\s" % re.escape(name), text)
    if not m:
        return None
    depth, i = 0, m.start() + len("add_test")
    while True:
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        i += 1
        if depth == 0:
            return text[m.start():i]


def check_file_block(block, words):
    if len(words) != 3:
        return ["%s: the mark 'file' takes a path and a CTest test name" % block.where()]
    _, path, test = words
    full = os.path.join(REPO, path)
    if not os.path.isfile(full):
        return ["%s: %s does not exist" % (block.where(), path)]
    if read(full) != block.text:
        return ["%s: differs from %s (the block must be the file, byte for byte)" % (block.where(), path)]
    call = add_test_call(test)
    if call is None:
        return ["%s: tests/CMakeLists.txt has no test %s" % (block.where(), test)]
    # The files the test runs: those its add_test names, and what they mention.
    named = [os.path.join(REPO, "tests", p) for p in re.findall(r"\$\{CMAKE_CURRENT_SOURCE_DIR\}/(\S+?)[\s)]", call)]
    named += [os.path.join(REPO, p) for p in re.findall(r"\$\{PROJECT_SOURCE_DIR\}/(\S+?)[\s)]", call)]
    if os.path.abspath(full) in map(os.path.abspath, named):
        return []
    base = os.path.basename(path)
    for script in named:
        if os.path.isfile(script) and base in read(script):
            return []
    return ["%s: test %s neither runs %s nor names it in what it runs" % (block.where(), test, path)]


def check_setup_block(block):
    errors = []
    ci = read(os.path.join(REPO, ".ci", "run"))
    first_stage = re.search(r"^stage \w+ (bash \S+)$", read(os.path.join(REPO, "tests", "run.sh")), re.M)
    for line in block.text.splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        m = re.fullmatch(r"bash (\S+)", line.strip())
        if not m:
            errors.append("%s: a set-up line must be `bash SCRIPT`: %s" % (block.where(), line))
            continue
        script = os.path.join(REPO, m.group(1))
        if not os.path.isfile(script):
            errors.append("%s: %s does not exist" % (block.where(), m.group(1)))
        elif re.search(r"^%s$" % re.escape(line.strip()), ci, re.M):
            continue
        elif not first_stage or not re.search(r"^%s$" % re.escape(first_stage.group(1)), read(script), re.M):
            errors.append("%s: %s is not what .ci/run runs, and does not run %s as tests/run.sh does first"
                          % (block.where(), m.group(1), first_stage.group(1) if first_stage else "its build"))
    return errors


def static_checks(blocks, readme):
    errors = []
    for n in indented_code(readme):
        errors.append("README.md:%d: an indented code block; fence it and mark it (see tests/docs/check_readme.py)" % n)
    for block in blocks:
        words = block.mark.split() if block.mark else []
        kind = words[0] if words else None
        if kind is None:
            if block.language not in OUTPUT_LANGUAGES:
                errors.append("%s: no <!-- check: ... --> mark above it, and not ```text" % block.where())
        elif kind == "file":
            errors += check_file_block(block, words)
        elif kind == "setup":
            errors += check_setup_block(block)
        elif kind == "run":
            if block.language not in SHELL_LANGUAGES and block.language != "python":
                errors.append("%s: can run sh, bash and python blocks only" % block.where())
        elif kind == "serve":
            if block.language not in SHELL_LANGUAGES:
                errors.append("%s: a server is started from a sh block" % block.where())
        else:
            errors.append("%s: unknown mark %r" % (block.where(), block.mark))
    docs = sorted(os.path.join(REPO, "docs", f) for f in os.listdir(os.path.join(REPO, "docs")) if f.endswith(".md"))
    errors += check_links([os.path.join(REPO, "README.md")] + docs)
    page = os.path.join(REPO, ROUTES_PAGE)
    if not os.path.isfile(page) or read(page) != routes_page():
        errors.append("%s is not what %s gives: run /usr/bin/python3 tests/docs/check_readme.py --write-routes"
                      % (ROUTES_PAGE, OPENAPI))
    return errors


def scratch_checkout(work, build):
    """A folder that looks like the checkout built in BUILD: links to the
    checkout's top-level entries, build/ linked to BUILD, and clients/python
    copied (pip builds in the folder it installs from)."""
    root = os.path.join(work, "checkout")
    os.mkdir(root)
    for entry in os.listdir(REPO):
        if entry.startswith(".") or entry in ("build", "clients"):
            continue
        os.symlink(os.path.join(REPO, entry), os.path.join(root, entry))
    os.symlink(os.path.abspath(build), os.path.join(root, "build"))
    os.mkdir(os.path.join(root, "clients"))
    for entry in os.listdir(os.path.join(REPO, "clients")):
        source = os.path.join(REPO, "clients", entry)
        if entry == "python":
            shutil.copytree(source, os.path.join(root, "clients", entry),
                            ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
        else:
            os.symlink(source, os.path.join(root, "clients", entry))
    return root


def run_blocks(blocks, build):
    work = tempfile.mkdtemp(prefix="mirsplan-readme.")
    server, address, failures = None, DEFAULT_ADDRESS, []
    # As on a fresh Debian bookworm: Debian's python3 and the rest of /usr/bin
    # before anything a developer put earlier on PATH (pyenv, say).
    path = "/usr/sbin:/usr/bin:/sbin:/bin:" + os.environ.get("PATH", "")
    env = dict(os.environ, PATH=path, PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_CACHE_DIR="1")
    try:
        root = scratch_checkout(work, build)
        for n, block in enumerate(blocks):
            kind = (block.mark or "").split()
            if not kind or kind[0] not in ("run", "serve"):
                continue
            text = block.text.replace(DEFAULT_ADDRESS, address)
            print("== %s: %s" % (block.where(), kind[0]), flush=True)
            if kind[0] == "serve":
                if server:
                    failures.append("%s: a second server" % block.where())
                    continue
                server = subprocess.Popen(["bash", "-c", text], cwd=root, stdout=subprocess.PIPE, text=True,
                                          env=dict(env, MIRSPLAN_PORT="0"), start_new_session=True)
                address = wait_listening(server, block)
                continue
            if block.language == "python":
                script = os.path.join(work, "block-%d.py" % block.line)
                with open(script, "w") as f:
                    f.write(text)
                options = dict(w.split("=", 1) for w in kind[1:])
                command = [options.get("python", "/usr/bin/python3"), script]
            else:
                command = ["bash", "-euo", "pipefail", "-c", text]
            result = subprocess.run(command, cwd=root, env=env, timeout=600)
            if result.returncode != 0:
                failures.append("%s: exited %d" % (block.where(), result.returncode))
                break
    finally:
        if server:
            os.killpg(server.pid, signal.SIGTERM)
            try:
                code = server.wait(timeout=30)
                if code != 0:
                    failures.append("the README's server exited %d on SIGTERM" % code)
            except subprocess.TimeoutExpired:
                os.killpg(server.pid, signal.SIGKILL)
                failures.append("the README's server did not stop within 30 s of SIGTERM")
        shutil.rmtree(work, ignore_errors=True)
    return failures


def wait_listening(server, block):
    """The address from the server's 'listening on http://HOST:PORT' line, once
    /readyz answers 200."""
    line = server.stdout.readline()
    m = re.search(r"listening on https?://(\S+)", line)
    if not m:
        raise SystemExit("%s: the server printed %r, not where it listens" % (block.where(), line))
    address = m.group(1).rstrip("/")
    # Whatever else it prints goes on being read, so that a full pipe never
    # stops it.
    threading.Thread(target=lambda: sys.stdout.writelines(server.stdout), daemon=True).start()
    for _ in range(100):
        try:
            with urllib.request.urlopen("http://%s/readyz" % address, timeout=2) as answer:
                if answer.status == 200:
                    return address
        except OSError:
            time.sleep(0.1)
    raise SystemExit("%s: the server at %s never became ready" % (block.where(), address))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", help="run the README's blocks against this build folder")
    parser.add_argument("--write-routes", action="store_true", help="rewrite %s from %s" % (ROUTES_PAGE, OPENAPI))
    args = parser.parse_args()
    if args.write_routes:
        with open(os.path.join(REPO, ROUTES_PAGE), "w", encoding="utf-8") as f:
            f.write(routes_page())
        print("wrote", ROUTES_PAGE)
    readme = read(os.path.join(REPO, "README.md"))
    blocks = fenced_blocks(readme)
    errors = static_checks(blocks, readme)
    if not errors and args.build:
        errors = run_blocks(blocks, args.build)
    for e in errors:
        print("FAIL", e)
    marked = sum(1 for b in blocks if b.mark)
    print("%d of %d README blocks marked; %s" % (marked, len(blocks), "FAILED" if errors else "all true"))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
