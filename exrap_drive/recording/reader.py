"""Reading episode logs, finished or cut short by a crash."""

from __future__ import annotations

import json
import struct
import zlib
from collections.abc import Iterator
from dataclasses import dataclass, field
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
    damage: list[str] = field(default_factory=list)  # what failed its CRC or could not be parsed
    lost: int | None = 0  # messages lost to damage (None: how many is unknown)

    @property
    def damaged(self) -> bool:
        return bool(self.damage)

    def damage_text(self) -> str:
        lost = "an unknown number of" if self.lost is None else str(self.lost)
        return f"{'; '.join(self.damage)} ({lost} message(s) lost)"


MAGIC = b"\x89MCAP0\r\n"
_FOOTER_LEN = 1 + 8 + 8 + 8 + 4  # opcode, length, summary_start, summary_offset_start, summary_crc
_DATA_END_LEN = 1 + 8 + 4


def read_log(path: str | Path) -> EpisodeLog:
    """Every record in file order, every chunk's CRC checked. A damaged chunk is left out and
    reported (`damage`, `lost`); a file without a footer (a crash) is read up to its first
    damaged record, so all flushed steps come back."""
    if hasattr(path, "read"):
        return _read_stream(path, str(path), None)
    path = Path(path)
    if not path.is_file():
        raise RecordingError(f"log {path} not found")
    try:
        with open(path, "rb") as fh:
            return _read_stream(fh, str(path), path.stat().st_size)
    except OSError as exc:
        raise RecordingError(f"log {path} is unreadable: {exc.strerror or exc}") from None


def intact(path: str | Path) -> bool | None:
    """A finished file whose data-section and summary CRCs both match: True; a mismatch:
    False; no data-section CRC (older files) or no footer: None (read it whole to know)."""
    try:
        with open(path, "rb") as fh:
            size = fh.seek(0, 2)
            if size < len(MAGIC) * 2 + _FOOTER_LEN + _DATA_END_LEN:
                return None
            fh.seek(size - len(MAGIC) - _FOOTER_LEN)
            tail = fh.read(_FOOTER_LEN + len(MAGIC))
            if tail[-len(MAGIC):] != MAGIC or tail[0] != 0x02:
                return None
            summary_start, _, summary_crc = struct.unpack("<QQI", tail[9:_FOOTER_LEN])
            footer_at = size - len(MAGIC) - _FOOTER_LEN
            end_data = summary_start if summary_start else footer_at
            if not 0 < end_data - _DATA_END_LEN <= footer_at:
                return False
            fh.seek(end_data - _DATA_END_LEN)
            rec = fh.read(_DATA_END_LEN)
            if rec[0] != 0x0F:
                return False
            (data_crc,) = struct.unpack("<I", rec[9:13])
            if data_crc == 0:
                return None
            fh.seek(0)
            if _crc(fh, end_data - _DATA_END_LEN) != data_crc:
                return False
            if summary_start and summary_crc:
                fh.seek(summary_start)
                if _crc(fh, footer_at + 1 + 8 + 8 + 8 - summary_start) != summary_crc:
                    return False
            return True
    except (OSError, struct.error, IndexError):
        return None


def _crc(fh, n: int) -> int:
    crc = 0
    while n > 0:
        block = fh.read(min(n, 1 << 20))
        if not block:
            break
        crc = zlib.crc32(block, crc)
        n -= len(block)
    return crc


def _read_stream(fh, name: str, size: int | None) -> EpisodeLog:
    from mcap.records import (Attachment, Channel, Chunk, DataEnd, Footer, Message, MessageIndex, Metadata,
                              Schema)
    from mcap.stream_reader import CRCValidationError, StreamReader, breakup_chunk

    schemas: dict[int, str] = {}
    channels: dict[int, tuple[str, int]] = {}
    out = EpisodeLog({}, {}, [], False)
    lost: int | None = 0
    in_bad_chunk = False
    chunk_damage = False

    def take(rec) -> None:
        if isinstance(rec, Schema):
            schemas[rec.id] = rec.name
        elif isinstance(rec, Channel):
            channels[rec.id] = (rec.topic, rec.schema_id)
        elif isinstance(rec, Message):
            topic, sid = channels[rec.channel_id]  # KeyError: a message on no channel (damage)
            out.messages.append(LoggedMessage(topic, schemas.get(sid, ""), rec.log_time, rec.data))
        elif isinstance(rec, Metadata):
            out.metadata[rec.name] = dict(rec.metadata)
        elif isinstance(rec, Attachment):
            out.attachments[rec.name] = rec.data

    data_end = False
    try:
        for rec in StreamReader(fh, skip_magic=False, emit_chunks=True, validate_crcs=True,
                                record_size_limit=1 << 30).records:
            if isinstance(rec, MessageIndex):
                if in_bad_chunk and lost is not None:
                    lost += len(rec.records)
                continue
            in_bad_chunk = False
            if isinstance(rec, Chunk):
                n = len(out.messages)
                try:
                    for r in breakup_chunk(rec, validate_crc=True):
                        take(r)
                except Exception as exc:  # noqa: BLE001 (CRC mismatch, a bad compressed stream, ...)
                    del out.messages[n:]
                    in_bad_chunk = chunk_damage = True
                    why = "CRC mismatch" if isinstance(exc, CRCValidationError) else f"{type(exc).__name__}: {exc}"
                    out.damage.append(f"a chunk ({rec.message_start_time / 1e9:.1f}-{rec.message_end_time / 1e9:.1f}"
                                      f" s simulated) is damaged: {why[:100]}")
                continue
            if isinstance(rec, DataEnd):
                data_end = True
            elif isinstance(rec, Footer):
                out.complete = True
            else:
                take(rec)
    except CRCValidationError:  # the data section's CRC, checked at its end
        out.complete = _ends_with_magic(fh, size)
        if not chunk_damage:
            out.damage.append("data-section CRC mismatch: a record outside the message chunks (metadata,"
                              " attachments, chunk headers) is damaged")
    except Exception as exc:  # noqa: BLE001 (a cut file ends in a damaged record)
        if not out.messages and not out.metadata:
            raise RecordingError(f"{name} is not a readable MCAP file: {exc}") from None
        if data_end or _ends_with_magic(fh, size):
            # A finished file that stops parsing before its end: damaged, not cut short.
            out.damage.append(f"an unreadable record ({type(exc).__name__}: {str(exc)[:100]});"
                              " the rest of the file was not read")
            total = _message_count(fh)
            lost = None if total is None else max(0, total - len(out.messages))
    if out.complete and not out.damage and _summary_crc_ok(fh, size) is False:
        out.damage.append("summary-section CRC mismatch: the file's index is damaged (the messages are whole)")
    out.lost = lost
    return out


def _summary_crc_ok(fh, size: int | None) -> bool | None:
    try:
        end = fh.seek(0, 2) if size is None else size
        footer_at = end - len(MAGIC) - _FOOTER_LEN
        fh.seek(footer_at)
        tail = fh.read(_FOOTER_LEN)
        summary_start, _, summary_crc = struct.unpack("<QQI", tail[9:_FOOTER_LEN])
        if not summary_start or not summary_crc or summary_start > footer_at:
            return None if not summary_start or not summary_crc else False
        fh.seek(summary_start)
        return _crc(fh, footer_at + 1 + 8 + 8 + 8 - summary_start) == summary_crc
    except (OSError, ValueError, struct.error):
        return None


def _message_count(fh) -> int | None:
    """The message count a finished file's summary gives, if it can be read."""
    from mcap.reader import make_reader

    try:
        fh.seek(0)
        summary = make_reader(fh).get_summary()
        return int(summary.statistics.message_count) if summary and summary.statistics else None
    except Exception:  # noqa: BLE001 (the summary is damaged too)
        return None


def _ends_with_magic(fh, size: int | None) -> bool:
    try:
        pos = fh.tell()
        end = fh.seek(0, 2) if size is None else size
        fh.seek(end - len(MAGIC))
        ok = fh.read(len(MAGIC)) == MAGIC
        fh.seek(pos)
        return ok
    except (OSError, ValueError):
        return False


def read_messages(path: str | Path, topics: set[str] | None = None) -> Iterator[LoggedMessage]:
    for m in read_log(path).messages:
        if topics is None or m.topic in topics:
            yield m
