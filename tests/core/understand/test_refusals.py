"""Stage 6: refusals name the part and the cause, and show the closest readings."""

from __future__ import annotations

import pytest

from exrap_drive.core.types import Fact
from exrap_drive.core.understand import InstructionInterpreter, Refusal
from tests.core.instruction_set import world


def test_a_refusal_carries_its_part_detail_and_suggestions():
    r = Refusal("Feed the cat.", "action", "it names nothing this world knows",
                [(Fact("tv", "is", "on"), (Fact("tv", "is", "off"),))])
    assert "cannot ground instruction 'Feed the cat.': action: it names nothing" in str(r)
    assert str(r).endswith("did you mean: tv is on -> tv is off")


def test_say_writes_a_canonical_sentence():
    d = InstructionInterpreter(world("drive"))
    assert d.say(Fact("green", "is", "calling"), (Fact("goods_green", "at", "red"),)) == \
        "If the green building is calling, take the goods of the green building to the red building."


@pytest.mark.slow
def test_an_unknown_building_is_named_with_the_buildings_there_are():
    with pytest.raises(Refusal) as err:
        InstructionInterpreter(world("drive")).parse("Whenever the pink building rings, take its goods to red.")
    msg = str(err.value)
    assert "there is no pink building; the buildings are black, blue, green, orange, purple, red, white, yellow" in msg
    assert "did you mean" in msg  # readings for red, which the sentence does name
