"""A persistent cache for language-model calls, safe across processes (sqlite, WAL)."""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import sqlite3
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any


def default_cache_path() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "exrap-drive" / "llm-cache.sqlite"


def _notice(text: str) -> None:
    print(f"exrap-drive: notice: {text}", file=sys.stderr, flush=True)


class CallCache:
    """key = sha256 of (backend, model, parameters, prompt); value = a JSON answer.

    Several `compare` workers may share the file: sqlite serialises writers, WAL lets readers
    go on, and a write that loses a race is simply retried by sqlite's busy timeout.

    A cache file that is not a database is moved aside (`NAME.corrupt-TIME`) with a notice and
    a fresh one is started; a row whose value does not decode, or fails the caller's check, is
    dropped with a notice and counted as a miss. A cache is never a reason for a run to fail:
    if the file cannot be used at all, calls go uncached (with a notice).
    """

    def __init__(self, path: str | Path | None = None):
        self.path = Path(path) if path else default_cache_path()
        self._local = threading.local()
        self.hits = 0
        self.misses = 0
        self.disabled = False
        self._told: set[str] = set()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._create()
        except sqlite3.DatabaseError as exc:
            self._set_aside(exc)
        except (OSError, sqlite3.Error) as exc:
            self._disable(exc)

    def _create(self) -> None:
        with self._conn() as c:
            c.execute("CREATE TABLE IF NOT EXISTS calls (key TEXT PRIMARY KEY, value TEXT NOT NULL)")
            c.execute("SELECT count(*) FROM calls LIMIT 1").fetchone()

    def _set_aside(self, exc: Exception) -> None:
        self._close()
        aside = self.path.with_name(f"{self.path.name}.corrupt-{time.strftime('%Y%m%dT%H%M%S')}-{os.getpid()}")
        try:
            os.replace(self.path, aside)
            for ext in ("-wal", "-shm"):
                with contextlib.suppress(OSError):
                    os.replace(str(self.path) + ext, str(aside) + ext)
            _notice(f"the LM cache {self.path} could not be read ({exc}); moved aside to {aside},"
                    " starting a fresh cache")
            self._create()
        except (OSError, sqlite3.Error) as exc2:
            self._disable(exc2)

    def _disable(self, exc: Exception) -> None:
        self._close()
        self.disabled = True
        _notice(f"the LM cache {self.path} cannot be used ({exc}); calls go uncached")

    def _close(self) -> None:
        conn = getattr(self._local, "conn", None)
        if conn is not None:
            with contextlib.suppress(sqlite3.Error):
                conn.close()
            self._local.conn = None

    def _conn(self) -> sqlite3.Connection:
        conn = getattr(self._local, "conn", None)
        if conn is None:
            conn = sqlite3.connect(self.path, timeout=30.0, isolation_level=None)
            self._local.conn = conn
            conn.execute("PRAGMA journal_mode=WAL")
        return conn

    @staticmethod
    def key(backend: str, model: str, params: dict[str, Any], prompt: str) -> str:
        blob = json.dumps([backend, model, params, prompt], sort_keys=True, ensure_ascii=False)
        return hashlib.sha256(blob.encode()).hexdigest()

    def get(self, key: str, check: Callable[[Any], bool] | None = None) -> Any | None:
        if self.disabled:
            self.misses += 1
            return None
        try:
            row = self._conn().execute("SELECT value FROM calls WHERE key = ?", (key,)).fetchone()
        except sqlite3.Error as exc:
            self._disable(exc)
            self.misses += 1
            return None
        value = None
        if row is not None:
            try:
                value = json.loads(row[0])
                if check is not None and not check(value):
                    raise ValueError("unexpected value")
            except (TypeError, ValueError):
                self._drop(key)
                value = None
        if value is None:
            self.misses += 1
            return None
        self.hits += 1
        return value

    def _drop(self, key: str) -> None:
        if "row" not in self._told:
            self._told.add("row")
            _notice(f"a damaged entry in the LM cache {self.path} was dropped (it will be asked again)")
        with contextlib.suppress(sqlite3.Error):
            self._conn().execute("DELETE FROM calls WHERE key = ?", (key,))

    def put(self, key: str, value: Any) -> None:
        if self.disabled:
            return
        try:
            self._conn().execute("INSERT OR REPLACE INTO calls (key, value) VALUES (?, ?)", (key, json.dumps(value)))
        except sqlite3.Error as exc:
            self._disable(exc)


class NoCache:
    hits = misses = 0

    def get(self, key: str, check=None) -> None:
        return None

    def put(self, key: str, value: Any) -> None:
        pass

    key = staticmethod(CallCache.key)
