"""Server-sent events (text/event-stream) as the plan events route sends them.

The parsing follows the HTML standard's rules (fields `event` and `data`,
comments, a blank line ends an event) so that a proxy's reformatting, such
as CRLF line ends or split `data:` lines, does not break it. The data of
every mirsplan event is one JSON object, decoded here.
"""

import json
from typing import Any, Dict, Iterable, Iterator, List, NamedTuple, Optional

from .errors import ResponseError


class Event(NamedTuple):
    """One event: `name` is `progress` (data: evaluations, best_cost, restarts,
    elapsed_ms, status) or `end` (data: id, status), the stream's last."""

    name: str
    data: Dict[str, Any]


def parse_events(lines: Iterable[bytes]) -> Iterator[Event]:
    """The events of a stream given as its lines (bytes, with or without line ends)."""
    name = None  # type: Optional[str]
    data = []  # type: List[str]
    for raw in lines:
        line = raw.decode("utf-8").rstrip("\r\n")
        if line == "":
            if data:
                yield _event(name or "message", "\n".join(data))
            name, data = None, []
            continue
        if line.startswith(":"):
            continue  # a comment: the server's keep-alive
        field, _, value = line.partition(":")
        if value.startswith(" "):
            value = value[1:]
        if field == "event":
            name = value
        elif field == "data":
            data.append(value)
    # An event cut off by the end of the stream is dropped, as the standard says.


def _event(name: str, text: str) -> Event:
    try:
        data = json.loads(text)
    except ValueError as e:
        raise ResponseError("the %s event's data is not JSON (%s): %r" % (name, e, text[:200]))
    if not isinstance(data, dict):
        raise ResponseError("the %s event's data is not a JSON object: %r" % (name, text[:200]))
    return Event(name, data)
