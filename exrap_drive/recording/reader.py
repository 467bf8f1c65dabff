"""Reading episode logs, finished or cut short by a crash."""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from exrap_drive.errors import RecordingError


@dataclass(frozen=True)
class LoggedMessage:
    topic: str
    schema: str
    log_time: int
    data: bytes

    def json(self) -> Any:
        return json.loads(self.data)


@dataclass
class EpisodeLog:
    metadata: dict[str, dict[str, str]]
    attachments: dict[str, bytes]
    messages: list[LoggedMessage]
    complete: bool  # the file reached its footer


def read_log(path: str | Path) -> EpisodeLog:
    """Every record in file order. A file without a footer (a crash) is read up to the first
    damaged record, so all flushed steps come back."""
    if hasattr(path, "read"):
        return _read_stream(path, str(path))
    path = Path(path)
    if not path.is_file():
        raise RecordingError(f"log {path} not found")
    with open(path, "rb") as fh:
        return _read_stream(fh, str(path))


def _read_stream(fh, name: str) -> EpisodeLog:
    from mcap.records import Attachment, Channel, Footer, Message, Metadata, Schema
    from mcap.stream_reader import StreamReader

    schemas: dict[int, str] = {}
    channels: dict[int, tuple[str, int]] = {}
    out = EpisodeLog({}, {}, [], False)
    try:
        for rec in StreamReader(fh, skip_magic=False, emit_chunks=False).records:
            if isinstance(rec, Schema):
                schemas[rec.id] = rec.name
            elif isinstance(rec, Channel):
                channels[rec.id] = (rec.topic, rec.schema_id)
            elif isinstance(rec, Message):
                topic, sid = channels[rec.channel_id]
                out.messages.append(LoggedMessage(topic, schemas.get(sid, ""), rec.log_time, rec.data))
            elif isinstance(rec, Metadata):
                out.metadata[rec.name] = dict(rec.metadata)
            elif isinstance(rec, Attachment):
                out.attachments[rec.name] = rec.data
            elif isinstance(rec, Footer):
                out.complete = True
    except Exception as exc:  # noqa: BLE001 (a cut file ends in a damaged record)
        if not out.messages and not out.metadata:
            raise RecordingError(f"{name} is not a readable MCAP file: {exc}") from exc
    return out


def read_messages(path: str | Path, topics: set[str] | None = None) -> Iterator[LoggedMessage]:
    for m in read_log(path).messages:
        if topics is None or m.topic in topics:
            yield m
