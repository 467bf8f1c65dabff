"""The one exception module. Messages name the file, field or instruction at fault."""

from __future__ import annotations


class ExrapError(Exception):
    """Base class of every error this package raises on purpose."""


class InputError(ExrapError):
    """Bad input from the user: a scenario, a flag, an instruction. The CLI exits 2."""


class ScenarioError(InputError):
    """A scenario file that cannot be read or has a bad field."""


class GroundingError(InputError):
    """An instruction the interpreter cannot ground in the environment's vocabulary."""

    def __init__(self, instruction: str, part: str, detail: str):
        self.instruction = instruction
        self.part = part
        self.detail = detail
        super().__init__(f"cannot ground instruction {instruction!r}: {part}: {detail}")


class NetworkError(InputError):
    """A network folder that is missing, malformed or inconsistent with a scenario."""


class RecordingError(ExrapError):
    """An MCAP file that cannot be read or written."""


class OutputError(ExrapError):
    """A file that cannot be written (disk full, permissions). The CLI exits 1 with one line."""


class ServiceError(ExrapError, RuntimeError):
    """A service a run depends on failed or answered what it must not (an LM server). The CLI
    exits 1 with one line naming the service."""


class TruthLeakError(ExrapError, AssertionError):
    """An agent that may not know the world's true state read it (see exrap_drive.envs.seal):
    a bug in the agent, never a user's error."""
