"""Service calls from a test node that survive Fast DDS's service-discovery race.

`wait_for_service` turns true once the client has matched the server's request reader and
response writer. The server may not yet have matched the client's response reader: rmw_fastrtps
then waits 100 ms for it and drops the response. On two loaded cores that happens (CI, stop 18:
`list_parameters` never answered). So a new client waits a little longer before its first call,
and a read-only call (list, describe, get) is sent again when no answer comes.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

# Long enough for the server's side of discovery to catch up on a loaded machine.
SETTLE_S = 1.0
# A lost response is re-requested after this long; a loaded server answers well within it.
RESEND_S = 5.0


def ready_client(node: Any, executor: Any, srv_type: Any, name: str, timeout: float = 60.0) -> Any:
    """A client of `name` whose server has had time to match its response reader."""
    client = node.create_client(srv_type, name)
    assert client.wait_for_service(timeout_sec=timeout), f'{name}: no such service within {timeout} s'
    settle(executor)
    return client


def settle(executor: Any) -> None:
    """Spin SETTLE_S after a client saw its service ready, before the first request."""
    until = time.monotonic() + SETTLE_S
    while time.monotonic() < until:
        executor.spin_once(timeout_sec=0.05)


def call_idempotent(executor: Any, client: Any, request: Any, timeout: float = 60.0,
                    alive: Callable[[], None] | None = None) -> Any:
    """The response to a read-only request, sent again every RESEND_S until answered.

    `alive` is called while waiting (to assert the server process still runs)."""
    deadline = time.monotonic() + timeout
    while True:
        future = client.call_async(request)
        resend = time.monotonic() + RESEND_S
        while not future.done() and time.monotonic() < min(resend, deadline):
            if alive is not None:
                alive()
            executor.spin_once(timeout_sec=0.05)
        if future.done():
            return future.result()
        client.remove_pending_request(future)
        assert time.monotonic() < deadline, f'{client.srv_name}: no answer within {timeout} s'
