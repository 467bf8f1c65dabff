"""Writing files so that a planted link is never followed and a failure never leaves a
half-written file behind: small files go to a fresh temporary file in the same folder and are
renamed over the target; a log opened for streaming is created anew (O_EXCL, O_NOFOLLOW), so
what is opened is always the file just created, never the target of a link at that name.

Every OSError becomes an OutputError that names the file, in one line.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import BinaryIO

from exrap_drive.errors import OutputError

_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_CLOEXEC = getattr(os, "O_CLOEXEC", 0)


def _umask() -> int:
    old = os.umask(0o022)
    os.umask(old)
    return old


_MODE = 0o666 & ~_umask()
TMP_SUFFIX = ".exrap-tmp"  # marks this tool's temporary files (`--force` removes these, and no other)


def failed(path: str | Path, exc: OSError) -> OutputError:
    """One line for a failed write: the file and the system's reason."""
    return OutputError(f"cannot write {path}: {exc.strerror or exc}")


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write `data` to `path` through a temporary file in the same folder and a rename.

    A link at `path` is replaced by the new file (its target is left alone), and a failure
    (disk full) leaves the previous file whole and no temporary file behind.
    """
    path = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=TMP_SUFFIX)
    except OSError as exc:
        raise failed(path, exc) from exc
    try:
        with os.fdopen(fd, "wb") as fh:
            os.fchmod(fh.fileno(), _MODE)
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise failed(path, exc) from exc


def atomic_write_text(path: str | Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


@contextlib.contextmanager
def atomic_path(path: str | Path, suffix: str = ""):
    """A fresh temporary path in `path`'s folder for a library that writes a file by name (an
    image, a film), renamed over `path` when the block ends, removed if it fails: the library
    never writes through a link at `path`, and a failure leaves no half-written file."""
    path = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=TMP_SUFFIX + suffix)
        os.close(fd)
    except OSError as exc:
        raise failed(path, exc) from exc
    try:
        yield Path(tmp)
        os.chmod(tmp, _MODE)
        os.replace(tmp, path)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise failed(path, exc) from exc
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def create_new(path: str | Path) -> BinaryIO:
    """Open `path` for writing as a file created now: a file or link already at that name is
    removed first (the link itself, never its target)."""
    path = Path(path)
    try:
        if path.is_symlink() or path.is_file():
            path.unlink()
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | _NOFOLLOW | _CLOEXEC, _MODE)
    except OSError as exc:
        raise failed(path, exc) from exc
    return os.fdopen(fd, "wb")


def open_append(path: str | Path):
    """Open an existing regular file of ours for appending text, refusing a link."""
    path = Path(path)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_APPEND | _NOFOLLOW | _CLOEXEC)
    except OSError as exc:
        raise failed(path, exc) from exc
    return os.fdopen(fd, "a", newline="", encoding="utf-8")


def real_folder(path: str | Path) -> Path:
    """Make `path` a folder (not a link to one) and return it."""
    path = Path(path)
    if path.is_symlink():
        raise OutputError(f"{path} is a symbolic link; refusing to write through it")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise failed(path, exc) from exc
    if not path.is_dir():
        raise OutputError(f"{path} is not a folder")
    return path
