"""Signals that stop a run, without tearing a record in half.

A SIGINT or SIGTERM handler raises KeyboardInterrupt at whatever bytecode the main thread is
running. Raised inside the MCAP writer (half a chunk written), it leaves a torn chunk in a
log that is then finished behind it: a complete file with a damaged record. So the writer
runs its file writes `shielded()`, and a handler calls `interrupt()`: it raises at once, or,
inside a shielded section, as that section ends (when it ends without an error of its own).
"""

from __future__ import annotations

import threading

_STATE = threading.local()  # a handler runs in the main thread: it reads the main thread's state


class shielded:  # noqa: N801 (used as a context manager: `with shielded():`)
    """A section a signal does not interrupt: its KeyboardInterrupt waits for the section's end."""

    def __enter__(self) -> None:
        _STATE.depth = getattr(_STATE, "depth", 0) + 1

    def __exit__(self, exc_type, exc, tb) -> None:
        _STATE.depth -= 1
        if _STATE.depth == 0 and getattr(_STATE, "pending", False):
            _STATE.pending = False
            if exc_type is None:
                raise KeyboardInterrupt


def interrupt() -> None:
    """Called by a signal handler: KeyboardInterrupt now, or at the end of the shielded section."""
    if getattr(_STATE, "depth", 0):
        _STATE.pending = True
        return
    raise KeyboardInterrupt


def reset() -> None:
    _STATE.depth, _STATE.pending = 0, False
