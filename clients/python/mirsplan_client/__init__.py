"""A client for mirsplan-server, on Python's standard library only.

Install it with `pip install clients/python` (in 3D Slicer:
slicer.util.pip_install), or add clients/python to sys.path, or copy the
package: it needs nothing beyond the standard library, so it runs as it is in
3D Slicer's Python, in a notebook, in a pipeline. See docs/python.md.

    from mirsplan_client import Client, ValidationError
    client = Client("http://127.0.0.1:8080")
    scene = client.upload_scene(scene_document)
    plan = client.plan(scene["id"], request, on_event=print)
    print(plan["result"]["cost"])
"""

from .client import FINISHED, Client
from .errors import (
    ApiError,
    BadRequestError,
    ConflictError,
    ConnectionFailedError,
    MirsplanError,
    NotFoundError,
    PayloadTooLargeError,
    QueueFullError,
    RequestTimeoutError,
    ResponseError,
    ServerError,
    TransportError,
    UnauthorizedError,
    UnavailableError,
    ValidationError,
)
from .events import Event
from .version import __version__

__all__ = [
    "ApiError",
    "BadRequestError",
    "Client",
    "ConflictError",
    "ConnectionFailedError",
    "Event",
    "FINISHED",
    "MirsplanError",
    "NotFoundError",
    "PayloadTooLargeError",
    "QueueFullError",
    "RequestTimeoutError",
    "ResponseError",
    "ServerError",
    "TransportError",
    "UnauthorizedError",
    "UnavailableError",
    "ValidationError",
]
