"""The errors a call can raise, one class per way it can go wrong.

Callers catch by meaning (`except NotFoundError`), not by status code, and
an error from the server keeps its problem document (RFC 9457) exactly as
sent, so nothing the server said is lost on the way to the caller.
"""

import json
from typing import Any, Dict, List, Optional

PROBLEM_PREFIX = "urn:mirsplan:problem:"


class MirsplanError(Exception):
    """Base of every error this package raises."""


class ApiError(MirsplanError):
    """The server answered with an error status (4xx or 5xx).

    `problem` is the problem document as sent (None when the body was not
    one, e.g. a proxy's HTML page); the other attributes are read from it.
    `errors` lists `{"pointer", "message"}` exactly as sent (validation and
    malformed JSON only), `pointers` just the pointers, in the same order.
    """

    def __init__(
        self,
        status: int,
        problem: Optional[Dict[str, Any]],
        method: str,
        url: str,
        retry_after: Optional[float] = None,
        body: bytes = b"",
        reason: str = "",
    ) -> None:
        self.status = status
        self.problem = problem
        self.method = method
        self.url = url
        self.retry_after = retry_after
        doc = problem or {}
        self.type = str(doc.get("type", ""))  # type: str
        self.title = str(doc.get("title", reason))  # type: str
        self.detail = str(doc.get("detail", ""))  # type: str
        self.request_id = doc.get("request_id")  # type: Optional[str]
        errors = doc.get("errors")
        self.errors = list(errors) if isinstance(errors, list) else []  # type: List[Dict[str, Any]]
        if problem is None and body:
            # Not a problem document: show the start of what came instead.
            self.detail = body[:300].decode("utf-8", "replace")
        super().__init__(self._message())

    @property
    def kind(self) -> str:
        """The problem kind, e.g. `validation` for `urn:mirsplan:problem:validation`."""
        if self.type.startswith(PROBLEM_PREFIX):
            return self.type[len(PROBLEM_PREFIX):]
        return self.type

    @property
    def pointers(self) -> List[str]:
        return [str(e.get("pointer")) for e in self.errors if isinstance(e, dict)]

    def _message(self) -> str:
        head = "%s %s: %d" % (self.method, self.url, self.status)
        if self.title:
            head += " " + self.title
        if self.detail:
            head += ": " + self.detail
        lines = [head]
        for e in self.errors:
            if isinstance(e, dict):
                lines.append("  %s: %s" % (e.get("pointer") or "(document)", e.get("message")))
        if self.request_id:
            lines.append("  (request id %s)" % self.request_id)
        return "\n".join(lines)


class BadRequestError(ApiError):
    """400: malformed JSON or a bad query parameter."""


class UnauthorizedError(ApiError):
    """401: the server needs a bearer token and got none or a wrong one."""


class NotFoundError(ApiError):
    """404: no such scene or plan (or path)."""


class ConflictError(ApiError):
    """409: the resource is not in a state for this call (a plan without a
    result to export, a scene deleted meanwhile); the detail says which."""


class PayloadTooLargeError(ApiError):
    """413: the body is over the server's --max-body-bytes."""


class ValidationError(ApiError):
    """422: valid JSON that is not a valid document; `errors` says where."""


class QueueFullError(ApiError):
    """429: the job queue is full; retry after `retry_after` seconds."""


class ServerError(ApiError):
    """5xx: the server could not do what it would normally do."""


class UnavailableError(ServerError):
    """503: shutting down, or too many waiting calls and streams (`retry_after`)."""


class TransportError(MirsplanError):
    """No complete answer arrived; the request may or may not have been done."""


class ConnectionFailedError(TransportError):
    """The server could not be reached, or it dropped the connection."""


class RequestTimeoutError(TransportError):
    """A call took longer than its timeout.

    `plan_id` is set when the plan itself outlived the wait: it goes on
    running on the server, so the caller can follow, fetch or cancel it.
    """

    def __init__(self, message: str, seconds: Optional[float] = None, plan_id: Optional[str] = None) -> None:
        super().__init__(message)
        self.seconds = seconds
        self.plan_id = plan_id


class ResponseError(MirsplanError):
    """The server answered, but not in a form this client understands."""


_BY_STATUS = {
    400: BadRequestError,
    401: UnauthorizedError,
    404: NotFoundError,
    409: ConflictError,
    413: PayloadTooLargeError,
    422: ValidationError,
    429: QueueFullError,
    503: UnavailableError,
}


def error_for_status(
    status: int, headers: Any, body: bytes, method: str, url: str, reason: str = ""
) -> ApiError:
    """The typed error for an error answer (headers: anything with .get();
    reason: the HTTP reason phrase, the title when the body is no problem)."""
    problem = None  # type: Optional[Dict[str, Any]]
    try:
        doc = json.loads(body.decode("utf-8")) if body else None
        if isinstance(doc, dict):
            problem = doc
    except ValueError:
        problem = None
    retry_after = None  # type: Optional[float]
    value = headers.get("Retry-After") if headers is not None else None
    if value is not None:
        try:
            retry_after = float(value)
        except ValueError:
            retry_after = None
    cls = _BY_STATUS.get(status)
    if cls is None:
        cls = ServerError if status >= 500 else ApiError
    return cls(status, problem, method, url, retry_after=retry_after, body=body, reason=reason)
