"""Session 19's review: the silent misreads a reviewer found in the session's new rules (1,220
probes at 58b34b3). Each shape is now refused or read right; the sentences are the reviewer's."""

from __future__ import annotations

import pytest

from tests.core.instruction_set import pairs


@pytest.mark.parametrize("world,text", [
    # an order after the reason of a taken-back one is no part of the reason
    ("home", "Put the mug in the sink and turn off the tv. Forget the tv, the kids are watching, close the fridge."),
    ("drive", "When red calls take goods to blue. When green calls take goods to white. Forget green, yellow will "
              "call, take their goods to white."),
    # the name taken back is only an order's condition: the order, or its condition?
    ("home", "Close the fridge when the tv is on. Turn off the radio. Forget the tv."),
    # a correction with 'too' or 'as well' adds; it replaces nothing
    ("home", "Close the fridge. Make that the cabinet too."),
    ("home", "Turn on the tv. Make that the radio as well."),
    ("drive", "When blue calls, take their goods to red. Make that white too."),
    # a new caller in a correction: the caller, or the destination?
    ("drive", "When blue calls, take their goods to red. Make that green calls."),
    ("drive", "When blue calls, take their goods to red. Green calls instead."),
    ("drive", "When orange calls, goods to black. On second thought, purple calls too."),
    # 'them' after orders of two places; a correction after a list or a condition: which is replaced?
    ("home", "Put the mug in the sink and the plate in the cabinet. Change of plan, put them in the dishwasher."),
    ("home", "Close the fridge and the cabinet. The closet instead."),
    ("home", "Turn off the tv when the radio is on. Make that the computer."),
    # an order inside the brackets of an aside
    ("home", "Close the fridge (not mine to close, but do the cabinet too)."),
    # a question, a statement or a complaint about what was put somewhere is no order
    ("home", "The towel you put in the closet?"),
    ("home", "On the desk you put the book, didn't you?"),
    ("home", "The apple you put in the fridge went bad."),
    ("home", "The towel you put in the closet, wrong place."),
    # more than a remark after 'leave X'
    ("home", "Turn off the tv and the radio. Leave the radio, the tv too."),
    # 'come to think of it' takes nothing back (it was read as a correction)
    ("home", "Close the fridge. Come to think of it, close the cabinet."),
    # 'holding' is no call
    ("drive", "When blue calls, take their goods to red. Red is holding, take them to white."),
])
def test_review19_misreads_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


@pytest.mark.parametrize("text,want", [
    # the reason ends where the next order begins
    ("Close the fridge and turn on the tv. Skip the fridge, the radio is on, turn it off.",
     [("tv is off", "tv is on"), ("radio is on", "radio is off")]),
    ("close the fridge it is open and turn off the tv",
     [("fridge is open", "fridge is closed"), ("tv is on", "tv is off")]),
    ("put the mug in the sink it is dirty then put the plate in the dishwasher",
     [("mug not inside sink", "mug inside sink"), ("plate not inside dishwasher", "plate inside dishwasher")]),
    # a statement before 'so could you' is no condition of it
    ("The radio is on so could you close the fridge", [("fridge is open", "fridge is closed")]),
    # a thing left as the order has it stays in the order
    ("Turn off the tv and the radio. Leave the radio off.",
     [("tv is on", "tv is off"), ("radio is on", "radio is off")]),
    ("Put the book and the mug on the desk. Leave the mug on the desk.",
     [("book not on desk", "book on desk"), ("mug not on desk", "mug on desk")]),
    ("close the fridge and make sure it is shut", [("fridge is open", "fridge is closed")]),
])
def test_review19_neighbours_read(home, text, want):
    assert pairs(home, text) == want


def test_a_building_described_first_lends_its_it(drive):
    assert pairs(drive, "Yellow's the one by the station. When it calls, take its goods to red.") == \
        [("yellow is calling", "goods_yellow at red")]
