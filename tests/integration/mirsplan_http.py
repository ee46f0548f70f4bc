"""Helpers for the HTTP integration tests of mirsplan-server.

Standard library only, plus Debian's python3-yaml and python3-jsonschema (4.10):
starting and stopping the real server, a small HTTP client on http.client,
a server-sent-events reader, a Prometheus text parser, and the OpenAPI
contract (api/openapi.yaml) as JSON Schema validators.
"""

import http.client
import json
import os
import re
import signal
import subprocess
import threading
import time
import urllib.parse

import yaml
from jsonschema import Draft202012Validator, RefResolver

HERE = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(HERE))
OPENAPI_PATH = os.path.join(REPO_ROOT, "api", "openapi.yaml")
EXAMPLE_SCENE = os.path.join(REPO_ROOT, "clients", "examples", "synthetic-abdomen.scene.json")
EXAMPLE_REQUEST = os.path.join(REPO_ROOT, "clients", "examples", "synthetic-abdomen.request.json")
CURL_DIR = os.path.join(REPO_ROOT, "clients", "curl")


def shared_dir():
    return os.environ.get("MIRSPLAN_SHARED_DIR") or os.path.join(REPO_ROOT, "..", "shared")


def abdomen_dir():
    return os.path.join(shared_dir(), "anatomy", "hubmap-vh-male")


def server_binary():
    """The server from $MIRSPLAN_SERVER, else the usual build directories."""
    path = os.environ.get("MIRSPLAN_SERVER")
    if path:
        return os.path.abspath(path)
    for build in ("build", "build-it"):
        candidate = os.path.join(REPO_ROOT, build, "server", "mirsplan-server")
        if os.access(candidate, os.X_OK):
            return candidate
    return os.path.join(REPO_ROOT, "build", "server", "mirsplan-server")


def strict_json(data):
    """Parses JSON the way the wire format means it: NaN/Infinity are not JSON."""
    if isinstance(data, bytes):
        data = data.decode("utf-8")

    def reject(name):
        raise ValueError("not JSON: " + name)

    return json.loads(data, parse_constant=reject)


def dumps(doc):
    return json.dumps(doc, separators=(",", ":"), allow_nan=False).encode("utf-8")


# --------------------------------------------------------------------- server


class ServerProcess:
    """The real mirsplan-server on a free loopback port.

    stdout is drained by a thread (the first `listening on` line gives the
    URL); stderr (the logs) goes to a file beside the data dir.
    """

    LISTENING = re.compile(r"mirsplan-server listening on (https?://[^\s]+)")

    def __init__(self, binary, args, log_path, cwd=None, env=None):
        self.binary = binary
        self.args = list(args)
        self.log_path = log_path
        self.cwd = cwd
        self.env = env
        self.proc = None
        self.base_url = None
        self.stdout_lines = []

    def start(self, timeout=30.0):
        if not os.access(self.binary, os.X_OK):
            raise AssertionError(
                "mirsplan-server not found at %s (set MIRSPLAN_SERVER to the built binary)" % self.binary
            )
        self._log = open(self.log_path, "ab")
        self.proc = subprocess.Popen(
            [self.binary] + self.args,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=self._log,
            cwd=self.cwd,
            env=self.env,
        )
        found = threading.Event()

        def drain():
            for raw in self.proc.stdout:
                line = raw.decode("utf-8", "replace").rstrip("\n")
                self.stdout_lines.append(line)
                m = self.LISTENING.search(line)
                if m and not found.is_set():
                    self.base_url = m.group(1).rstrip("/")
                    found.set()
            found.set()

        self._thread = threading.Thread(target=drain, daemon=True)
        self._thread.start()
        if not found.wait(timeout) or self.base_url is None:
            code = self.proc.poll()
            self.kill()
            raise AssertionError(
                "mirsplan-server %s did not print 'listening on http://HOST:PORT' within %.0f s "
                "(exit code %s); stdout: %r; log tail:\n%s"
                % (" ".join(self.args), timeout, code, self.stdout_lines, self.log_tail())
            )
        return self.base_url

    def log_tail(self, lines=30):
        try:
            with open(self.log_path, "rb") as f:
                return b"\n".join(f.read().splitlines()[-lines:]).decode("utf-8", "replace")
        except OSError:
            return ""

    def stop(self, timeout=30.0):
        """SIGTERM, then the exit code (None if it had to be killed)."""
        if self.proc is None or self.proc.poll() is not None:
            return self._finish()
        self.proc.send_signal(signal.SIGTERM)
        try:
            self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            self._finish()
            return None
        return self._finish()

    def kill(self):
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        return self._finish()

    def _finish(self):
        if self.proc is None:
            return None
        if getattr(self, "_thread", None) is not None:
            self._thread.join(5)
            if not self._thread.is_alive():
                self.proc.stdout.close()
        if getattr(self, "_log", None) is not None and not self._log.closed:
            self._log.close()
        return self.proc.returncode


# ----------------------------------------------------------------------- http


class Response:
    def __init__(self, status, headers, body, elapsed):
        self.status = status
        self.headers = headers  # list of (name, value)
        self.body = body
        self.elapsed = elapsed

    def header(self, name, default=None):
        name = name.lower()
        for k, v in self.headers:
            if k.lower() == name:
                return v
        return default

    def header_all(self, name):
        name = name.lower()
        return [v for k, v in self.headers if k.lower() == name]

    @property
    def media_type(self):
        value = self.header("Content-Type", "")
        return value.split(";")[0].strip().lower()

    def json(self):
        return strict_json(self.body)

    def __repr__(self):
        text = self.body[:600].decode("utf-8", "replace")
        return "<HTTP %d %s: %s>" % (self.status, self.header("Content-Type"), text)


class Http:
    """One connection per request; a response always comes back or the call raises."""

    def __init__(self, base_url, token=None, timeout=90.0):
        parsed = urllib.parse.urlsplit(base_url)
        self.base_url = base_url.rstrip("/")
        self.host = parsed.hostname
        self.port = parsed.port or 80
        self.token = token
        self.timeout = timeout

    def request(self, method, path, body=None, headers=None, content_type="application/json", auth=True,
                timeout=None):
        hdrs = {}
        if self.token and auth:
            hdrs["Authorization"] = "Bearer " + self.token
        if body is not None and not isinstance(body, (bytes, bytearray)):
            body = dumps(body)
        if body is not None and content_type is not None:
            hdrs["Content-Type"] = content_type
        if headers:
            hdrs.update(headers)
        hdrs = {k: v for k, v in hdrs.items() if v is not None}
        conn = http.client.HTTPConnection(self.host, self.port, timeout=timeout or self.timeout)
        start = time.monotonic()
        try:
            sent_error = None
            try:
                conn.putrequest(method, path, skip_accept_encoding=True)
                for k, v in hdrs.items():
                    conn.putheader(k, v)
                if body is not None:
                    conn.putheader("Content-Length", str(len(body)))
                elif method in ("POST", "PUT", "PATCH"):
                    conn.putheader("Content-Length", "0")
                conn.endheaders()
                if body:
                    view = memoryview(body)
                    for i in range(0, len(view), 1 << 16):
                        conn.sock.sendall(view[i : i + (1 << 16)])
            except (BrokenPipeError, ConnectionResetError) as e:
                # The server may answer (413, 400) and close before it has read
                # the whole body; its answer is still in our receive buffer.
                sent_error = e
            try:
                resp = conn.getresponse()
                data = resp.read()
            except (ConnectionResetError, http.client.RemoteDisconnected, BrokenPipeError) as e:
                raise AssertionError(
                    "%s %s: no HTTP response (%s%s)"
                    % (method, path, e, "; sending failed first: %s" % sent_error if sent_error else "")
                )
            return Response(resp.status, resp.getheaders(), data, time.monotonic() - start)
        finally:
            conn.close()

    def request_chunked(self, method, path, body, chunk_size=65536, content_type="application/json"):
        """A request whose body is sent with Transfer-Encoding: chunked (no Content-Length)."""
        hdrs = {"Content-Type": content_type}
        if self.token:
            hdrs["Authorization"] = "Bearer " + self.token
        chunks = (body[i : i + chunk_size] for i in range(0, len(body), chunk_size))
        conn = http.client.HTTPConnection(self.host, self.port, timeout=self.timeout)
        start = time.monotonic()
        try:
            try:
                conn.request(method, path, body=chunks, headers=hdrs, encode_chunked=True)
            except (BrokenPipeError, ConnectionResetError):
                pass  # answered early; read the answer below
            resp = conn.getresponse()
            return Response(resp.status, resp.getheaders(), resp.read(), time.monotonic() - start)
        finally:
            conn.close()

    def keep_alive(self):
        """A persistent connection: returns send(method, path, body=None) -> Response, and close()."""
        conn = http.client.HTTPConnection(self.host, self.port, timeout=self.timeout)

        def send(method, path, body=None):
            hdrs = {"Authorization": "Bearer " + self.token} if self.token else {}
            if body is not None:
                hdrs["Content-Type"] = "application/json"
            conn.request(method, path, body=body, headers=hdrs)
            resp = conn.getresponse()
            return Response(resp.status, resp.getheaders(), resp.read(), 0.0)

        return send, conn.close

    def open_stream(self, path, headers=None, timeout=15.0):
        """GET with a streamed body; returns (connection, http.client.HTTPResponse)."""
        hdrs = {"Accept": "text/event-stream"}
        if self.token:
            hdrs["Authorization"] = "Bearer " + self.token
        if headers:
            hdrs.update(headers)
        conn = http.client.HTTPConnection(self.host, self.port, timeout=timeout)
        conn.request("GET", path, headers=hdrs)
        return conn, conn.getresponse()


def read_sse(resp, deadline):
    """Reads events until the server closes the stream or the deadline passes.

    Returns (events, closed): events are dicts {event, data (raw str), at
    (monotonic time)}; closed is False when the deadline ended the reading.
    """
    events = []
    event, data = None, []
    while True:
        if time.monotonic() > deadline:
            return events, False
        try:
            raw = resp.readline()
        except TimeoutError:
            return events, False
        except OSError as e:  # socket.timeout is TimeoutError on 3.10+
            if "timed out" in str(e):
                return events, False
            raise
        if not raw:
            if data or event:
                events.append({"event": event or "message", "data": "\n".join(data), "at": time.monotonic()})
            return events, True
        line = raw.decode("utf-8").rstrip("\r\n")
        if line == "":
            if data or event:
                events.append({"event": event or "message", "data": "\n".join(data), "at": time.monotonic()})
            event, data = None, []
        elif line.startswith(":"):
            continue
        else:
            field, _, value = line.partition(":")
            if value.startswith(" "):
                value = value[1:]
            if field == "event":
                event = value
            elif field == "data":
                data.append(value)


# -------------------------------------------------------------------- metrics

SAMPLE = re.compile(r'^([a-zA-Z_:][a-zA-Z0-9_:]*)(\{(.*)\})?\s+(\S+)(\s+\d+)?$')
LABEL = re.compile(r'\s*([a-zA-Z_][a-zA-Z0-9_]*)="((?:[^"\\]|\\.)*)"\s*(,|$)')


def parse_metrics(text):
    """Prometheus text 0.0.4 -> (types {family: type}, samples [(name, labels, value)])."""
    types, samples = {}, []
    for line in text.splitlines():
        if not line.strip():
            continue
        if line.startswith("#"):
            parts = line.split(None, 3)
            if len(parts) >= 4 and parts[1] == "TYPE":
                types[parts[2]] = parts[3].strip()
            continue
        m = SAMPLE.match(line)
        if not m:
            raise AssertionError("not a Prometheus sample line: %r" % line)
        labels = {}
        body = m.group(3) or ""
        pos = 0
        while pos < len(body):
            lm = LABEL.match(body, pos)
            if not lm:
                raise AssertionError("bad labels in %r" % line)
            labels[lm.group(1)] = lm.group(2)
            pos = lm.end()
        value = m.group(4)
        samples.append((m.group(1), labels, float(value)))
    return types, samples


def metric_sum(samples, name, **labels):
    return sum(v for n, l, v in samples if n == name and all(l.get(k) == x for k, x in labels.items()))


# ------------------------------------------------------------------- contract


class Contract:
    """api/openapi.yaml as validators: every response is checked against the
    schema that the document gives for its route, method and status."""

    JSON_TYPES = ("application/json", "application/problem+json")

    def __init__(self, path=OPENAPI_PATH):
        with open(path, "rb") as f:
            self.raw = f.read()
        self.doc = yaml.safe_load(self.raw)
        self.resolver = RefResolver(base_uri="", referrer=self.doc)
        self._validators = {}

    def validator(self, schema):
        key = json.dumps(schema, sort_keys=True)
        if key not in self._validators:
            self._validators[key] = Draft202012Validator(schema, resolver=self.resolver)
        return self._validators[key]

    def deref(self, node):
        while isinstance(node, dict) and "$ref" in node:
            ref = node["$ref"]
            assert ref.startswith("#/"), ref
            node = self.doc
            for part in ref[2:].split("/"):
                node = node[part.replace("~1", "/").replace("~0", "~")]
        return node

    def schema_errors(self, schema, instance):
        errors = sorted(self.validator(schema).iter_errors(instance), key=lambda e: list(e.absolute_path))
        out = []
        for e in errors:
            leaves = [e]
            # Show the innermost causes of allOf/oneOf failures.
            while leaves and leaves[0].context:
                leaves = sorted(leaves[0].context, key=lambda c: len(list(c.absolute_path)), reverse=True)[:3]
            for leaf in leaves:
                where = "/" + "/".join(str(p) for p in leaf.absolute_path)
                out.append("%s: %s" % (where, leaf.message[:300]))
        return out

    def component_schema(self, name):
        return {"$ref": "#/components/schemas/" + name}

    def operation(self, route, method):
        path_item = self.doc["paths"].get(route)
        if path_item is None:
            raise AssertionError("openapi.yaml has no path %s" % route)
        op = path_item.get(method.lower())
        if op is None:
            raise AssertionError("openapi.yaml has no %s %s" % (method, route))
        return op

    def response_spec(self, route, method, status):
        op = self.operation(route, method)
        spec = op["responses"].get(str(status))
        if spec is None:
            raise AssertionError("openapi.yaml does not declare status %d for %s %s" % (status, method, route))
        return self.deref(spec)

    def check_response(self, resp, spec, what):
        """Validates headers and body of resp against a response object; returns the parsed body."""
        problems = []
        rid = resp.header("X-Request-Id")
        if rid is None or not re.fullmatch(r"[A-Za-z0-9._-]{1,128}", rid):
            problems.append("X-Request-Id header missing or invalid: %r" % rid)
        for name, header in (spec.get("headers") or {}).items():
            header = self.deref(header)
            value = resp.header(name)
            if value is None:
                if header.get("required"):
                    problems.append("required header %s missing" % name)
                continue
            schema = header.get("schema")
            if schema:
                for err in self.schema_errors(schema, value):
                    problems.append("header %s %r: %s" % (name, value, err))
        content = spec.get("content")
        doc = None
        if not content:
            if resp.body:
                problems.append("expected no body, got %d bytes: %r" % (len(resp.body), resp.body[:200]))
        else:
            media = resp.media_type
            if media not in content:
                problems.append("Content-Type %r is not one of %s" % (resp.header("Content-Type"), sorted(content)))
            elif media in self.JSON_TYPES:
                try:
                    doc = resp.json()
                except ValueError as e:
                    problems.append("body is not strict JSON (%s): %r" % (e, resp.body[:300]))
                else:
                    schema = content[media].get("schema")
                    if schema is not None:
                        problems.extend(self.schema_errors(schema, doc))
                    if media == "application/problem+json" and isinstance(doc, dict):
                        if doc.get("status") != resp.status:
                            problems.append("problem status %r != HTTP status %d" % (doc.get("status"), resp.status))
                        if rid is not None and doc.get("request_id") != rid:
                            problems.append("problem request_id %r != X-Request-Id %r" % (doc.get("request_id"), rid))
        if problems:
            raise AssertionError(
                "%s: response does not follow api/openapi.yaml:\n  %s\n  got %r"
                % (what, "\n  ".join(problems), resp)
            )
        return doc

    def check(self, resp, route, method):
        spec = self.response_spec(route, method, resp.status)
        return self.check_response(resp, spec, "%s %s -> %d" % (method, route, resp.status))

    def check_component_response(self, resp, name, what):
        return self.check_response(resp, self.doc["components"]["responses"][name], what)

    def check_event(self, name, data, route="/v1/plans/{id}/events"):
        """An SSE event's data against its schema (x-sse-events of the events route)."""
        media = self.response_spec(route, "GET", 200)["content"]["text/event-stream"]
        schema = media["x-sse-events"].get(name)
        if schema is None:
            raise AssertionError("unknown SSE event %r" % name)
        doc = strict_json(data)
        errors = self.schema_errors(schema, doc)
        if errors:
            raise AssertionError("SSE %s event %r does not follow openapi.yaml:\n  %s" % (name, data, "\n  ".join(errors)))
        return doc
