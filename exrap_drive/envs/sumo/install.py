"""The SUMO installation and the display sumo-gui needs (read by network, validate, netgen and
delivery; it imports none of them, so the checks in validate need not import network)."""

from __future__ import annotations

import os
from pathlib import Path

from exrap_drive.errors import NetworkError


def sumo_home() -> str:
    """The SUMO installation with bin/ and tools/ (eclipse-sumo's, unless SUMO_HOME has them).

    Importing libsumo sets SUMO_HOME to the sumo-data package, which has data/ but no
    tools/, so the variable alone cannot be trusted.
    """
    home = os.environ.get("SUMO_HOME")
    if home and (Path(home) / "tools" / "randomTrips.py").is_file():
        return home
    try:
        import sumo
    except ImportError as exc:
        raise NetworkError("SUMO is not installed: pip install eclipse-sumo libsumo sumolib") from exc
    return sumo.SUMO_HOME


def check_display(what: str) -> None:
    """sumo-gui needs its binary and a display that answers: InputError at once (for `--gui`
    and a scenario's `[traffic] gui = true` alike), not after TraCI's 75 s of retries."""
    binary = Path(sumo_home()) / "bin" / "sumo-gui"
    if not binary.is_file():
        raise NetworkError(f"{what} needs sumo-gui, which is not at {binary}")
    display = os.environ.get("DISPLAY", "")
    if not display:
        if os.environ.get("WAYLAND_DISPLAY"):
            return
        raise NetworkError(f"{what} needs a display, and DISPLAY is not set; run without it (headless libsumo)")
    if not _display_answers(display):
        raise NetworkError(f"{what}: the X display {display!r} does not answer; run without it (headless libsumo)")


def _display_answers(display: str, timeout_s: float = 1.0) -> bool:
    import re
    import socket

    m = re.fullmatch(r"(?:(.*?)/)?([^:]*):(\d+)(?:\.\d+)?", display)
    if not m:
        return False
    host, number = m.group(2), int(m.group(3))
    targets = []
    if host in ("", "unix"):
        path = f"/tmp/.X11-unix/X{number}"
        targets += [(socket.AF_UNIX, path), (socket.AF_UNIX, "\0" + path)]
    else:
        targets.append((socket.AF_INET, (host, 6000 + number)))
    for family, addr in targets:
        try:
            with socket.socket(family, socket.SOCK_STREAM) as sock:
                sock.settimeout(timeout_s)
                sock.connect(addr)
                return True
        except OSError:
            continue
    return False
