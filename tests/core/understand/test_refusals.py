"""Stage 6: refusals name the part and the cause, and show the closest readings."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from exrap_drive.core.types import Fact
from exrap_drive.core.understand import InstructionInterpreter, Refusal
from exrap_drive.envs.sumo.delivery import drive_vocabulary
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


@pytest.mark.parametrize("text", [
    "when pink calls take the goods to white",
    "If silver rings, bring its goods to red.",
    "when blue calls take its goods to pink",
    "when blue calls, take the goods to the teal one",
    "when pink's calling take its stuff to red",
])
def test_a_bare_unknown_colour_is_an_unknown_building(drive, text):
    with pytest.raises(Refusal) as err:
        drive.parse(text)
    assert "; the buildings are black, blue, green, orange, purple, red, white, yellow" in str(err.value)
    assert "there is no " in str(err.value) and " building;" in str(err.value)


def test_a_colour_the_world_lacks_is_named_on_another_network():
    names = {"amber": None, "crimson": None, "gold": None}
    other = InstructionInterpreter(drive_vocabulary(SimpleNamespace(buildings=names, edges=("e1", "e2"))))
    with pytest.raises(Refusal) as err:
        other.parse("when black calls take its goods to gold")
    assert "there is no black building; the buildings are amber, crimson, gold" in str(err.value)
    assert other.parse("when amber calls take its goods to gold")[0][0] == Fact("amber", "is", "calling")
