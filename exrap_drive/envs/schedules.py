"""Non-stationarity schedules: when the world toggles an active instruction's condition."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exrap_drive.errors import InputError

# DESIGN.md section 1 / paper appendix A: one condition toggled every 8 (low), 6 (medium)
# or 4 (high) skill steps.
BUILTIN_PERIODS = {"low": 8, "medium": 6, "high": 4}


@dataclass(frozen=True)
class Schedule:
    """Every `period` steps one active instruction's condition is toggled; or, with `rate`,
    each step toggles one with that probability (random toggles at a rate)."""

    name: str
    period: int | None = None
    rate: float | None = None

    def __post_init__(self) -> None:
        if (self.period is None) == (self.rate is None):
            raise InputError(f"schedule {self.name!r}: give exactly one of 'period' or 'rate'")
        if self.period is not None and (not isinstance(self.period, int) or self.period < 1):
            raise InputError(f"schedule {self.name!r}: period must be an integer >= 1, got {self.period!r}")
        if self.rate is not None and not (isinstance(self.rate, (int, float)) and 0 < self.rate <= 1):
            raise InputError(f"schedule {self.name!r}: rate must be in (0, 1], got {self.rate!r}")

    def fires(self, t: int, rng: np.random.Generator) -> bool:
        if self.period is not None:
            return t % self.period == 0
        return bool(rng.random() < self.rate)

    def describe(self) -> dict:
        return {"name": self.name, "period": self.period, "rate": self.rate}


def builtin_schedules() -> dict[str, Schedule]:
    return {name: Schedule(name, period=p) for name, p in BUILTIN_PERIODS.items()}
