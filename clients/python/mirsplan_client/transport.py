"""One HTTP exchange with the server, on urllib.request.

Everything below the Client's methods lives here: the URL, the bearer
token, the body's encoding, the timeout, and the translation of every way
a call can fail into the typed errors of `errors`. urllib (not a third-party
library) so that the package runs in 3D Slicer's Python as it is; it also
brings https and the usual proxy variables for free.
"""

import http.client
import json
import platform
import socket
import time
import uuid
import urllib.error
import urllib.parse
import urllib.request
from typing import Any, Dict, Iterator, Mapping, NamedTuple, Optional, Tuple

from .errors import ConnectionFailedError, RequestTimeoutError, ResponseError, error_for_status
from .version import __version__

USER_AGENT = "mirsplan-client-python/%s (Python %s)" % (__version__, platform.python_version())


class Reply(NamedTuple):
    status: int
    headers: Mapping[str, str]
    body: bytes


def encode_json(doc: Any) -> bytes:
    """Strict JSON: NaN and Infinity are refused here rather than by the server."""

    def plain(value: Any) -> Any:
        # numpy arrays and scalars (as 3D Slicer hands out points) know how to
        # become lists and floats.
        if hasattr(value, "tolist"):
            return value.tolist()
        raise TypeError("%s is not JSON serializable" % type(value).__name__)

    try:
        return json.dumps(doc, allow_nan=False, default=plain, separators=(",", ":")).encode("utf-8")
    except ValueError as e:
        raise ValueError("the request body is not valid JSON (%s); NaN and Infinity are not allowed" % e)


def encode_multipart(fields: Mapping[str, bytes], files: Mapping[str, bytes]) -> Tuple[bytes, str]:
    """multipart/form-data, as curl -F sends it: one part per field (no
    filename), then one part named "file" per file, whose filename is the
    file's key. Returns the body and its Content-Type."""
    for path in files:
        if any(c in path for c in '"\r\n'):
            raise ValueError("a file name for upload cannot hold a quote or a line break: %r" % path)
    contents = list(fields.values()) + list(files.values())
    boundary = "mirsplan-" + uuid.uuid4().hex
    while any(boundary.encode("ascii") in content for content in contents):
        boundary = "mirsplan-" + uuid.uuid4().hex
    out = []

    def part(disposition: str, content: bytes) -> None:
        out.append(("--%s\r\nContent-Disposition: form-data; %s\r\n" % (boundary, disposition)).encode("utf-8"))
        out.append(b"Content-Type: application/octet-stream\r\n\r\n" + bytes(content) + b"\r\n")

    for name, content in fields.items():
        part('name="%s"' % name, content)
    for path, content in files.items():
        part('name="file"; filename="%s"' % path, content)
    out.append(("--%s--\r\n" % boundary).encode("ascii"))
    return b"".join(out), "multipart/form-data; boundary=" + boundary


def decode_json(body: bytes, what: str) -> Any:
    """Strict JSON, as the server writes it; anything else is a ResponseError."""

    def reject(name: str) -> Any:
        raise ValueError("%s is not JSON" % name)

    try:
        return json.loads(body.decode("utf-8"), parse_constant=reject)
    except ValueError as e:
        raise ResponseError("%s: the answer is not JSON (%s): %r" % (what, e, body[:200]))


class Transport:
    def __init__(self, base_url: str, token: Optional[str], timeout: float) -> None:
        parsed = urllib.parse.urlsplit(base_url)
        if parsed.scheme not in ("http", "https") or not parsed.netloc:
            raise ValueError("base_url must be http://HOST[:PORT][/PREFIX] or https://..., got %r" % base_url)
        self.base_url = base_url.rstrip("/")
        self.token = token or None
        self.timeout = float(timeout)
        self._opener = urllib.request.build_opener()

    def url(self, path: str, query: Optional[Dict[str, Any]] = None) -> str:
        pairs = {k: v for k, v in (query or {}).items() if v is not None}
        return self.base_url + path + ("?" + urllib.parse.urlencode(pairs) if pairs else "")

    def _request(self, method: str, url: str, body: Optional[bytes], accept: str,
                 content_type: str) -> urllib.request.Request:
        headers = {"Accept": accept, "User-Agent": USER_AGENT}
        if body is not None:
            headers["Content-Type"] = content_type
        if self.token:
            headers["Authorization"] = "Bearer " + self.token
        return urllib.request.Request(url, data=body, method=method, headers=headers)

    def open(self, method: str, url: str, body: Optional[bytes], timeout: float, accept: str,
             content_type: str = "application/json") -> Any:
        """The open response (status < 400), for reading; raises the typed error otherwise."""
        request = self._request(method, url, body, accept, content_type)
        try:
            return self._opener.open(request, timeout=timeout)
        except urllib.error.HTTPError as e:
            try:
                data = read_all(e, method, url, timeout)
            finally:
                e.close()
            raise error_for_status(e.code, e.headers, data, method, url, str(e.reason or "")) from None
        except urllib.error.URLError as e:
            raise failure(e.reason, method, url, timeout) from None
        except (OSError, http.client.HTTPException) as e:
            raise failure(e, method, url, timeout) from None

    def send(self, method: str, path: str, query: Optional[Dict[str, Any]] = None, body: Any = None,
             timeout: Optional[float] = None, content_type: str = "application/json",
             accept: str = "application/json") -> Reply:
        """A whole exchange: the status, headers and body of a successful answer."""
        seconds = self.timeout if timeout is None else float(timeout)
        url = self.url(path, query)
        data = body if body is None or isinstance(body, (bytes, bytearray)) else encode_json(body)
        with self.open(method, url, data, seconds, accept, content_type) as response:
            return Reply(response.status, response.headers, read_all(response, method, url, seconds))

    def send_json(self, method: str, path: str, query: Optional[Dict[str, Any]] = None, body: Any = None,
                  timeout: Optional[float] = None, content_type: str = "application/json") -> Any:
        """The answer's JSON document (None for an empty answer such as 204)."""
        reply = self.send(method, path, query, body, timeout, content_type)
        if not reply.body:
            return None
        return decode_json(reply.body, "%s %s" % (method, self.url(path, query)))


    def stream_lines(self, path: str, deadline: Optional[float], late: str) -> Iterator[bytes]:
        """The lines of a streamed answer (text/event-stream) as they arrive.

        `deadline` (time.monotonic()) ends the reading with a
        RequestTimeoutError whose message is `late`. The socket's own timeout
        (the client's) still catches a server that falls silent: the server
        sends a keep-alive comment every second or so.
        """
        url = self.url(path)
        seconds = self.timeout
        if deadline is not None:
            # A socket timeout then happens only past the deadline.
            seconds = max(0.001, min(seconds, deadline - time.monotonic() + 1.0))
        response = self.open("GET", url, None, seconds, "text/event-stream")
        try:
            while True:
                if deadline is not None and time.monotonic() >= deadline:
                    raise RequestTimeoutError(late)
                try:
                    line = response.readline()
                except (OSError, http.client.HTTPException) as e:
                    error = failure(e, "GET", url, seconds)
                    if isinstance(error, RequestTimeoutError) and deadline is not None \
                            and time.monotonic() >= deadline:
                        error = RequestTimeoutError(late)
                    raise error from None
                if not line:
                    return
                yield line
        finally:
            response.close()


def read_all(response: Any, method: str, url: str, timeout: float) -> bytes:
    try:
        return response.read()
    except (OSError, http.client.HTTPException) as e:
        raise failure(e, method, url, timeout) from None


def failure(reason: Any, method: str, url: str, timeout: float) -> Exception:
    """The typed error for a call that got no complete answer."""
    if isinstance(reason, socket.timeout):
        return RequestTimeoutError("%s %s: no answer within %g s" % (method, url, timeout), seconds=timeout)
    return ConnectionFailedError("%s %s: %s" % (method, url, reason or "connection failed"))
