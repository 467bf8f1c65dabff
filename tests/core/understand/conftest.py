"""Interpreters for the stage tests: the household and the grid5x5 delivery world."""

from __future__ import annotations

import pytest

from exrap_drive.core.understand import InstructionInterpreter
from tests.core.instruction_set import world


@pytest.fixture(scope="module")
def home():
    return InstructionInterpreter(world("home"))


@pytest.fixture(scope="module")
def drive():
    return InstructionInterpreter(world("drive"))


def cut(interp, text):
    """The one clause of a sentence, cut into condition and action."""
    (part,) = interp.clauses.split(interp.world.mentions(text))
    return interp.clauses.cut(part)
