"""The Client: one method per thing a user does with mirsplan-server.

Documents go in and come out as plain dicts, exactly the JSON of
api/openapi.yaml, so the server's documentation is this client's too and a
new field needs no client release.
"""

import os
import re
import threading
import time
import urllib.parse
from typing import Any, Callable, Dict, Iterator, Mapping, Optional

from .errors import RequestTimeoutError, ResponseError
from .events import Event, parse_events
from .transport import Transport, decode_json, encode_json, encode_multipart

Document = Dict[str, Any]
EventCallback = Callable[[Event], None]

FINISHED = ("succeeded", "failed", "cancelled")

# The server caps ?wait= at its --max-wait-seconds (60 by default); asking for
# more gains nothing, and a longer plan is followed on its event stream.
MAX_WAIT_SECONDS = 60.0


class _JobKind:
    """The two kinds of job on the server's queue: where they live, and their name in messages."""

    def __init__(self, path: str, noun: str) -> None:
        self.path = path
        self.noun = noun


PLANS = _JobKind("/v1/plans", "plan")
PORT_SEARCHES = _JobKind("/v1/port-searches", "port search")


def _segment(value: str) -> str:
    return urllib.parse.quote(str(value), safe="")


def _attachment_name(headers: Mapping[str, str], fallback: str) -> str:
    """The file name of Content-Disposition, without any folder in it."""
    match = re.search(r'filename="([^"]+)"', headers.get("Content-Disposition") or "")
    name = os.path.basename(match.group(1)) if match else ""
    return name if name not in ("", ".", "..") else fallback


def _write_atomically(path: str, data: bytes) -> None:
    """Through a temporary file beside it (created as open() creates files,
    under the umask) and a rename."""
    temporary = "%s.tmp.%d.%d" % (path, os.getpid(), threading.get_ident())
    try:
        with open(temporary, "xb") as f:
            f.write(data)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


class Client:
    """A connection-less handle on one mirsplan-server.

    `token` is sent as `Authorization: Bearer <token>` (for a server started
    with --auth-token-file). `timeout` is how long one call waits for the
    server by default, in seconds; every method takes its own `timeout` too.
    The client keeps no connection open, so one instance may be shared by
    threads.
    """

    def __init__(self, base_url: str, token: Optional[str] = None, timeout: float = 30.0) -> None:
        self._http = Transport(base_url, token, timeout)

    @property
    def base_url(self) -> str:
        return self._http.base_url

    @property
    def timeout(self) -> float:
        return self._http.timeout

    # ------------------------------------------------------------- scenes

    def upload_scene(self, scene: Any, timeout: Optional[float] = None) -> Document:
        """Uploads a scene document (a dict, or the bytes of a scene file) and
        returns its summary; `summary["id"]` names it in later calls. The
        server builds the hulls here, once, so plans on it start at once."""
        return self._http.send_json("POST", "/v1/scenes", body=scene, timeout=timeout)

    def import_scene(self, manifest: Document, files: Mapping[str, bytes], timeout: Optional[float] = None) -> Document:
        """Imports organ meshes and CT labelmaps as a scene (the server's
        `mirsplan scene-import`): `manifest` is an import manifest (a dict),
        `files` the bytes of every file it names, keyed by the path it names
        them by. Returns the scene's summary, as upload_scene does, with the
        import report (parts, excess, coverage per organ) under `import`.
        The server decomposes the organs before it answers: seconds for a
        dozen organs, so give `timeout` room."""
        body, content_type = encode_multipart({"manifest": encode_json(manifest)}, files)
        return self._http.send_json("POST", "/v1/scenes:import", body=body, timeout=timeout,
                                    content_type=content_type)

    def get_scene(self, scene_id: str, include_points: bool = False, timeout: Optional[float] = None) -> Document:
        """The scene's summary; with `include_points` also its whole document
        under `document` (large: every point of every part)."""
        query = {"include": "points"} if include_points else None
        return self._http.send_json("GET", "/v1/scenes/" + _segment(scene_id), query=query, timeout=timeout)

    def list_scenes(self, limit: Optional[int] = None, page_token: Optional[str] = None,
                    timeout: Optional[float] = None) -> Document:
        """One page `{"items": [summary, ...], "next_page_token"}`, newest first."""
        query = {"limit": limit, "page_token": page_token}
        return self._http.send_json("GET", "/v1/scenes", query=query, timeout=timeout)

    def iter_scenes(self, limit: Optional[int] = None, timeout: Optional[float] = None) -> Iterator[Document]:
        """Every scene summary, newest first, fetching the pages as needed."""
        return self._pages(lambda token: self.list_scenes(limit, token, timeout))

    def delete_scene(self, scene_id: str, timeout: Optional[float] = None) -> None:
        """Deletes the scene; its queued and running plans end `cancelled`."""
        self._http.send("DELETE", "/v1/scenes/" + _segment(scene_id), timeout=timeout)

    def evaluate(self, scene_id: str, request: Document, timeout: Optional[float] = None) -> Document:
        """The cost (and, unless `"trace": false`, the trace) of a given
        trajectory on the scene, computed at once with no optimisation."""
        path = "/v1/scenes/%s/evaluate" % _segment(scene_id)
        return self._http.send_json("POST", path, body=request, timeout=timeout)

    # -------------------------------------------------------------- plans

    def submit_plan(self, scene_id: str, request: Document, wait: Optional[float] = None,
                    timeout: Optional[float] = None) -> Document:
        """Queues a plan of `request` (a plan request without `scene_id`) on
        the scene and returns the plan: `queued` or later. With `wait`
        (seconds) the server holds the answer until the plan ends or the
        wait runs out; the call's timeout then counts from the end of the
        wait, so a long wait is not cut short by the socket."""
        return self._submit(PLANS, scene_id, request, wait, timeout)

    def plan(self, scene_id: str, request: Document, on_event: Optional[EventCallback] = None,
             timeout: Optional[float] = None) -> Document:
        """Plans and returns the finished plan (status `succeeded`, `failed`
        or `cancelled`; the result is `plan["result"]`).

        Without `on_event` the plan is submitted with `?wait=`, one round
        trip for a plan that ends within the server's wait cap. With it, the
        plan's event stream is followed and `on_event(event)` is called for
        every `progress` event, in order, and last for the `end` event.
        `timeout` bounds the whole call (None: as long as the plan runs);
        when it passes, RequestTimeoutError carries `plan_id`, and the plan
        goes on on the server.
        """
        return self._run(PLANS, scene_id, request, on_event, timeout)

    def events(self, plan_id: str, timeout: Optional[float] = None) -> Iterator[Event]:
        """The plan's server-sent events as they come: `progress` events while
        it is queued or running, then one `end`. A plan that has already
        ended gives just the `end` event. `timeout` bounds the whole stream."""
        return self._events(PLANS, plan_id, timeout)

    def follow(self, plan_id: str, on_event: Optional[EventCallback] = None,
               timeout: Optional[float] = None) -> Event:
        """Follows the plan's events until it ends and returns the `end` event
        (its data: `id`, `status`); `on_event` sees every event on the way."""
        return self._follow(PLANS, plan_id, on_event, timeout)

    def get_plan(self, plan_id: str, timeout: Optional[float] = None) -> Document:
        """The plan: status, request as run, progress, times, result or error."""
        return self._http.send_json("GET", PLANS.path + "/" + _segment(plan_id), timeout=timeout)

    def list_plans(self, scene_id: Optional[str] = None, status: Optional[str] = None,
                   limit: Optional[int] = None, page_token: Optional[str] = None,
                   timeout: Optional[float] = None) -> Document:
        """One page `{"items": [plan without result, ...], "next_page_token"}`,
        newest first, optionally only one scene's or one status's plans."""
        return self._list(PLANS, scene_id, status, limit, page_token, timeout)

    def iter_plans(self, scene_id: Optional[str] = None, status: Optional[str] = None,
                   limit: Optional[int] = None, timeout: Optional[float] = None) -> Iterator[Document]:
        """Every plan (without its result), newest first, page by page."""
        return self._pages(lambda token: self.list_plans(scene_id, status, limit, token, timeout))

    def delete_plan(self, plan_id: str, timeout: Optional[float] = None) -> Optional[Document]:
        """The server's DELETE: a queued or running plan is told to stop and
        returned (status as it stands now); a finished plan is removed for
        good and None is returned."""
        return self._delete(PLANS, plan_id, timeout)

    def cancel_plan(self, plan_id: str, timeout: Optional[float] = None) -> Optional[Document]:
        """Cancels a queued or running plan and returns it once it has
        stopped: `cancelled`, with its best-so-far result (None if it had not
        started). A running plan stops within one cost evaluation. Beware:
        a plan that had already ended is removed instead (DELETE's meaning
        on the server), and None is returned."""
        return self._cancel(PLANS, plan_id, timeout)

    def export_plan(self, plan_id: str, format: str, path: Optional[str] = None,
                    timeout: Optional[float] = None) -> bytes:
        """A finished plan as a file, the bytes `mirsplan export` writes:
        `format` is "slicer" (a 3D Slicer markups file, .mrk.json: the tip
        path as a curve, the entry point as a point; slicer.util.loadMarkups
        opens it), "stl" (the probe's swept volume, binary STL) or "csv" (the
        trace: u, the tip, each organ's depth). Returns the file's bytes; with
        `path` also writes them there, through a temporary file (a failed call
        leaves nothing half-written), or into `path` under the server's file
        name (pl_....mrk.json, .stl, .csv) when it is a folder. A plan without
        a result raises ConflictError (the message names its state), a format
        the server does not know BadRequestError."""
        reply = self._http.send("GET", PLANS.path + "/" + _segment(plan_id) + "/export",
                                query={"format": format}, timeout=timeout, accept="*/*")
        if path is not None:
            if os.path.isdir(path):
                path = os.path.join(path, _attachment_name(reply.headers, plan_id))
            _write_atomically(path, reply.body)
        return reply.body

    # ------------------------------------------------------ port searches

    def submit_port_search(self, scene_id: str, request: Document, wait: Optional[float] = None,
                           timeout: Optional[float] = None) -> Document:
        """Queues a port search (the `mirsplan ports` request without
        `scene_id`) on the scene's queue of jobs, as submit_plan does."""
        return self._submit(PORT_SEARCHES, scene_id, request, wait, timeout)

    def port_search(self, scene_id: str, request: Document, on_event: Optional[EventCallback] = None,
                    timeout: Optional[float] = None) -> Document:
        """Runs a port search and returns it finished: `result["ports"]` are
        the ranked ports, each with the `plan_request` that reproduces its
        plan, `result["candidates"]` every candidate's outcome. `on_event`
        and `timeout` as for plan(); progress events count candidates."""
        return self._run(PORT_SEARCHES, scene_id, request, on_event, timeout)

    def port_search_events(self, search_id: str, timeout: Optional[float] = None) -> Iterator[Event]:
        """The port search's server-sent events, as events() for a plan."""
        return self._events(PORT_SEARCHES, search_id, timeout)

    def get_port_search(self, search_id: str, timeout: Optional[float] = None) -> Document:
        """The port search: status, request as run, progress, times, result or error."""
        return self._http.send_json("GET", PORT_SEARCHES.path + "/" + _segment(search_id), timeout=timeout)

    def list_port_searches(self, scene_id: Optional[str] = None, status: Optional[str] = None,
                           limit: Optional[int] = None, page_token: Optional[str] = None,
                           timeout: Optional[float] = None) -> Document:
        """One page of port searches (without results), newest first."""
        return self._list(PORT_SEARCHES, scene_id, status, limit, page_token, timeout)

    def delete_port_search(self, search_id: str, timeout: Optional[float] = None) -> Optional[Document]:
        """DELETE, as delete_plan(): stops a queued or running search, removes a finished one."""
        return self._delete(PORT_SEARCHES, search_id, timeout)

    def cancel_port_search(self, search_id: str, timeout: Optional[float] = None) -> Optional[Document]:
        """Cancels a queued or running search and returns it once stopped:
        `cancelled`, its result keeping the ports planned so far."""
        return self._cancel(PORT_SEARCHES, search_id, timeout)

    # --------------------------------------------------------------- jobs

    def _submit(self, kind: "_JobKind", scene_id: str, request: Document, wait: Optional[float],
                timeout: Optional[float]) -> Document:
        body = dict(request, scene_id=scene_id)
        query = None
        seconds = self.timeout if timeout is None else float(timeout)
        if wait is not None:
            query = {"wait": "%.3f" % max(0.0, float(wait))}
            seconds += max(0.0, float(wait))
        return self._http.send_json("POST", kind.path, query=query, body=body, timeout=seconds)

    def _run(self, kind: "_JobKind", scene_id: str, request: Document, on_event: Optional[EventCallback],
             timeout: Optional[float]) -> Document:
        deadline = None if timeout is None else time.monotonic() + timeout
        if on_event is None:
            wait = MAX_WAIT_SECONDS if timeout is None else min(MAX_WAIT_SECONDS, max(0.0, timeout))
            job = self._submit(kind, scene_id, request, wait, None)
            if job.get("status") in FINISHED:
                return job
        else:
            job = self._submit(kind, scene_id, request, None, None)
        left = None if deadline is None else max(0.0, deadline - time.monotonic())
        try:
            self._follow(kind, job["id"], on_event, left)
        except RequestTimeoutError:
            if deadline is None or time.monotonic() < deadline:
                raise  # the server fell silent: not the caller's deadline
            raise RequestTimeoutError("%s %s did not end within %g s; it goes on running on the server"
                                      % (kind.noun, job["id"], timeout), seconds=timeout, plan_id=job["id"]) from None
        return self._http.send_json("GET", kind.path + "/" + _segment(job["id"]))

    def _events(self, kind: "_JobKind", job_id: str, timeout: Optional[float]) -> Iterator[Event]:
        deadline = None if timeout is None else time.monotonic() + timeout
        late = "%s %s did not end within %g s; it goes on running on the server" % (kind.noun, job_id, timeout or 0)
        lines = self._http.stream_lines("%s/%s/events" % (kind.path, _segment(job_id)), deadline, late)
        try:
            for event in parse_events(lines):
                yield event
        except RequestTimeoutError as e:
            raise RequestTimeoutError(str(e), seconds=e.seconds or timeout, plan_id=job_id) from None

    def _follow(self, kind: "_JobKind", job_id: str, on_event: Optional[EventCallback],
                timeout: Optional[float]) -> Event:
        for event in self._events(kind, job_id, timeout):
            if on_event is not None:
                on_event(event)
            if event.name == "end":
                return event
        raise ResponseError("the event stream of %s %s closed before its end event" % (kind.noun, job_id))

    def _list(self, kind: "_JobKind", scene_id: Optional[str], status: Optional[str], limit: Optional[int],
              page_token: Optional[str], timeout: Optional[float]) -> Document:
        query = {"scene_id": scene_id, "status": status, "limit": limit, "page_token": page_token}
        return self._http.send_json("GET", kind.path, query=query, timeout=timeout)

    def _delete(self, kind: "_JobKind", job_id: str, timeout: Optional[float]) -> Optional[Document]:
        path = kind.path + "/" + _segment(job_id)
        reply = self._http.send("DELETE", path, timeout=timeout)
        if reply.status == 204:
            return None
        return decode_json(reply.body, "DELETE " + self._http.url(path))

    def _cancel(self, kind: "_JobKind", job_id: str, timeout: Optional[float]) -> Optional[Document]:
        job = self._delete(kind, job_id, timeout)
        if job is None:
            return None
        if job.get("status") not in FINISHED:
            self._follow(kind, job_id, None, timeout)
        return self._http.send_json("GET", kind.path + "/" + _segment(job_id), timeout=timeout)

    # ------------------------------------------------------------ helpers

    @staticmethod
    def _pages(fetch: Callable[[Optional[str]], Document]) -> Iterator[Document]:
        token = None  # type: Optional[str]
        while True:
            page = fetch(token)
            for item in page["items"]:
                yield item
            token = page.get("next_page_token")
            if token is None:
                return
