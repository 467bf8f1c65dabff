"""Output folders: one run at a time, and never over another run's results.

A run takes an exclusive lock on its folder (`.exrap-lock`, flock: released when the process
ends, however it ends; the file is removed when the run ends normally) and records what it is
in `.exrap-run.json`: the command, the scenario
(its absolute path and a hash of its resolved content) and everything that changes the results
(agents, schedules, seeds, steps, scales, reasoner). A folder is written into when it is empty,
when it holds the same run (a rerun gives the same files: episodes are deterministic), or on
request: `--resume` continues a run of the same scenario and steps, `--force` removes the files
a run writes and starts over. Anything else is refused with exit 2, before anything is written.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
from pathlib import Path
from typing import Any

from exrap_drive.errors import InputError, OutputError
from exrap_drive.safeio import TMP_SUFFIX, atomic_write_text, failed

LOCK = ".exrap-lock"
MANIFEST = ".exrap-run.json"
OWN = {LOCK, MANIFEST}
# What `--force` removes: the files runs and sweeps write, nothing else (temporary files by
# safeio's suffix only: a user's `.draft.tmp` is not ours). In logs/ and films/ only when they
# are folders of this folder: a link planted at either name is removed itself, never followed.
OUTPUT_GLOBS = ("*.mcap", "summary.json", "results.csv", "table.md", "report.html", "sr_ps_scale*.png",
                "exploration.png", f".*{TMP_SUFFIX}*")
SUBFOLDER_GLOBS = {"logs": ("*.mcap", f".*{TMP_SUFFIX}*"), "films": ("*.gif", f".*{TMP_SUFFIX}*")}
SYSTEM_ROOTS = ("/proc", "/sys", "/dev")


def check_out_path(out: str | Path | None, flag: str = "--out") -> Path | None:
    """Refuse what can never be an output folder (checked before any work): an empty name,
    an existing file, a folder under /proc, /sys or /dev."""
    if out is None:
        return None
    if str(out).strip() == "":
        raise InputError(f"{flag} must name a folder, got an empty string")
    p = Path(out)
    if p.exists() and not p.is_dir():
        raise InputError(f"{flag} {p} exists and is not a folder")
    resolved = str(p.resolve())
    if any(resolved == r or resolved.startswith(r + "/") for r in SYSTEM_ROOTS):
        raise InputError(f"{flag} {p} is under a system folder ({resolved}); choose a folder of your own")
    return p


def scenario_identity(scenario) -> dict[str, Any]:
    """The scenario as it bears on results: its absolute path and a hash of its content."""
    data = {k: v for k, v in scenario.resolved().items() if k != "path"}
    blob = json.dumps(data, sort_keys=True, default=str).encode()
    path = str(Path(scenario.path).resolve()) if scenario.path else None
    return {"scenario": path, "scenario_sha256": hashlib.sha256(blob).hexdigest()[:16]}


def _lock_holder(fd: int) -> str:
    try:
        os.lseek(fd, 0, os.SEEK_SET)
        text = os.read(fd, 4096).decode("utf-8", "replace").strip()
    except OSError:
        text = ""
    return text or "unknown"


class OutputFolder:
    """Lock `path`, check what it holds against `identity`, and record the run.

    Args:
        path: the folder.
        identity: what the run is (JSON-able; compared key by key).
        flag: the option that named the folder, for messages.
        resume: `--resume` was given: a run that differs only in `resumable` keys may go on.
        force: `--force` was given: earlier outputs are removed and the run starts over.
        resumable: the keys `--resume` may change (seeds, agents, ...).
        same_run_ok: a folder holding this very run is rerun in place (for `run`), else the
            user must say --resume or --force (for `compare`, whose results a rerun would reset).
    """

    def __init__(self, path: Path, identity: dict[str, Any], flag: str = "--out", resume: bool = False,
                 force: bool = False, resumable: tuple[str, ...] = (), same_run_ok: bool = True):
        if resume and force:
            raise InputError("--resume and --force exclude each other: --resume keeps what the folder holds,"
                             " --force removes it")
        self.path = Path(path)
        self.identity = identity
        self.flag, self.resume, self.force = flag, resume, force
        self.resumable, self.same_run_ok = resumable, same_run_ok
        self.previous: dict[str, Any] | None = None  # the identity found in the folder
        self._fd: int | None = None

    # -- lifecycle -------------------------------------------------------------------------
    def __enter__(self) -> OutputFolder:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def check(self) -> None:
        """The refusals of `open` that need nothing written, raised now: a command calls this
        before its first line of output, so that a refused folder is the only thing it says."""
        check_out_path(self.path, self.flag)
        if self.path.is_symlink() and not self.path.is_dir():
            raise InputError(f"{self.flag} {self.path} is a link to nothing")
        if self.path.exists():
            self._not_in_use()
            self._check(dry=True)

    def open(self) -> None:
        """Check, lock, check again, record. A folder that is refused is left exactly as it was
        (checked before anything is written, its lock file included), and a folder made here
        for a refused run is removed again."""
        check_out_path(self.path, self.flag)
        if self.path.is_symlink() and not self.path.is_dir():
            raise InputError(f"{self.flag} {self.path} is a link to nothing")
        existed = self.path.exists()
        if existed:
            self._not_in_use()
            self._check(dry=True)
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"{self.flag} {self.path}: cannot create the folder: {exc.strerror or exc}") from exc
        try:
            self._lock()
            self._check()
            atomic_write_text(self.path / MANIFEST, json.dumps(self.identity, indent=2, sort_keys=True) + "\n")
        except BaseException:
            self.close()
            if not existed:
                with contextlib.suppress(OSError):
                    self.path.rmdir()  # only when still empty
            raise

    def close(self) -> None:
        """Release the lock and remove its file (a finished run leaves only its record)."""
        if self._fd is not None:
            with contextlib.suppress(OSError):
                os.unlink(self.path / LOCK)  # while still held: no other run can be inside
            with contextlib.suppress(OSError):
                fcntl.flock(self._fd, fcntl.LOCK_UN)
                os.close(self._fd)
            self._fd = None

    # -- parts -----------------------------------------------------------------------------
    def _not_in_use(self) -> None:
        """Refuse a folder another run holds, writing nothing (its lock file opened read-only)."""
        try:
            fd = os.open(self.path / LOCK, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0))
        except OSError:
            return  # no lock file (or not one to read): nobody holds the folder
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise InputError(f"{self.flag} {self.path} is in use by another run (process {_lock_holder(fd)});"
                                 " wait for it to end or choose another folder") from None
        finally:
            os.close(fd)

    def _lock(self) -> None:
        lock = self.path / LOCK
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0),
                         0o644)
        except OSError as exc:
            if exc.errno == errno.ELOOP:
                raise InputError(f"{lock} is a symbolic link; refusing to follow it") from exc
            raise InputError(f"{self.flag} {self.path}: cannot write its lock file: {exc.strerror or exc}") from exc
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _lock_holder(fd)
            os.close(fd)
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise InputError(f"{self.flag} {self.path} is in use by another run (process {holder});"
                                 " wait for it to end or choose another folder") from exc
            raise InputError(f"{self.flag} {self.path}: cannot lock it: {exc.strerror or exc}") from exc
        self._fd = fd
        try:
            os.ftruncate(fd, 0)
            os.lseek(fd, 0, os.SEEK_SET)
            os.write(fd, f"{os.getpid()} exrap-drive {self.identity.get('command', '')}".encode())
        except OSError as exc:
            self.close()
            raise failed(lock, exc) from exc

    def contents(self) -> list[str]:
        return sorted(p.name for p in self.path.iterdir() if p.name not in OWN)

    def _check(self, dry: bool = False) -> None:
        """Refuse what the folder may not take; with --force, clear it (not when `dry`: the
        look before anything is written)."""
        rest = self.contents()
        self.previous = None
        manifest = self.path / MANIFEST
        if manifest.is_file() and not manifest.is_symlink():
            try:
                self.previous = json.loads(manifest.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                self.previous = None
        if not rest:
            return
        if self.force:
            if not dry:
                self.clear()
            return
        prev = self.previous if isinstance(self.previous, dict) else None
        if prev is None:
            raise InputError(f"{self.flag} {self.path} is not empty and holds no record of an exrap-drive run"
                             f" ({', '.join(rest[:5])}{', ...' if len(rest) > 5 else ''}); choose another folder,"
                             " or --force to write into it (the files runs write are removed first)")
        differ = sorted(k for k in set(prev) | set(self.identity) if prev.get(k) != self.identity.get(k))
        if not differ:
            if self.same_run_ok or self.resume:
                return
            raise InputError(f"{self.flag} {self.path} already holds this run; --resume runs only what is missing,"
                             " --force runs it all again")
        if self.resume and set(differ) <= set(self.resumable):
            return
        what = "; ".join(f"{k}: {_short(prev.get(k))} there, {_short(self.identity.get(k))} here" for k in differ)
        how = f"--resume continues it when only {', '.join(self.resumable)} differ, " if self.resumable else ""
        raise InputError(f"{self.flag} {self.path} holds another run ({what}); {how}--force replaces it,"
                         f" or choose another {self.flag}")

    def clear(self) -> None:
        """Remove what runs write (links themselves, never their targets; nothing inside a
        linked subfolder)."""

        def remove(p: Path) -> None:
            if p.is_symlink() or p.is_file():
                try:
                    p.unlink()
                except OSError as exc:
                    raise OutputError(f"--force: cannot remove {p}: {exc.strerror or exc}") from exc

        for pattern in OUTPUT_GLOBS:
            for p in self.path.glob(pattern):
                remove(p)
        for sub, patterns in SUBFOLDER_GLOBS.items():
            d = self.path / sub
            if d.is_symlink():
                remove(d)
            elif d.is_dir():
                for pattern in patterns:
                    for p in d.glob(pattern):
                        remove(p)
                with contextlib.suppress(OSError):
                    d.rmdir()  # only when empty


def _short(v: Any) -> str:
    s = json.dumps(v, sort_keys=True) if not isinstance(v, str) else v
    return s if len(s) <= 60 else s[:57] + "..."
