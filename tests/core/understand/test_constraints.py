"""Stage 4: constraints, refusals of the impossible and the unobservable, and contradictions."""

from __future__ import annotations

import pytest

from exrap_drive.core.types import Fact
from exrap_drive.core.understand import Refusal
from exrap_drive.core.understand.constraints import contradictions, exclusive, fight
from tests.core.instruction_set import read

F = Fact


@pytest.mark.parametrize("sentence,needle", [
    ("Once the towels are damp, hang them in the closet.", "'damp' is nothing this world observes"),
    ("When it is snowing, shut the fridge.", "'snowing' is nothing this world observes"),
    ("Open the radio.", "radio cannot be open"),
    ("Put the sofa in the sink.", "sofa cannot be carried"),
    ("If the closet is closed, keep it closed.", "nothing to do"),
])
def test_refused_with_the_cause(home, sentence, needle):
    with pytest.raises(Refusal, match=needle):
        home.parse(sentence)


def test_perception_is_not_a_condition(home):
    assert read(home, "If you spot the apple, put it on the kitchen table.") == \
        [{"condition": "apple not on kitchentable", "goal": "apple on kitchentable"}]


def test_an_unreachable_goal_in_a_delivery_world(drive):
    with pytest.raises(Refusal, match="calls on its own"):
        drive.parse("Make the green building call.")
    with pytest.raises(Refusal, match="there is no moon in this world to deliver to; the buildings are black"):
        drive.parse("When red calls, deliver its goods to the moon.")


def test_fight_and_exclusive(home):
    v = home.vocab
    assert fight(F("radio", "is", "on"), F("radio", "is", "off"), v)
    assert not fight(F("stove", "is", "off"), F("stove", "is", "closed"), v)  # two groups: both can hold
    assert fight(F("mug", "inside", "sink"), F("mug", "on", "desk"), v)
    assert exclusive(F("mug", "on", "desk"), F("mug", "on", "sofa"), v)
    assert not exclusive(F("tv", "is", "on"), F("radio", "is", "on"), v)


def test_contradictions_name_both_and_skip_tasks_never_due_together(home):
    on = (F("tv", "is", "on"), (F("radio", "is", "on"),))
    off = (F("tv", "is", "on"), (F("radio", "is", "off"),))
    apart = (F("tv", "is", "off"), (F("radio", "is", "off"),))
    assert set(contradictions([[on], [off], [apart]], home.vocab)) == {0, 1}
    assert contradictions([[on], [apart]], home.vocab) == {}


def test_read_all_refuses_both_of_a_contradicting_pair(drive):
    a = "When green calls, take its goods to red."
    b = "Should the green building ring, ferry its cargo over to blue."
    c = "When blue calls, take its goods to red."
    got = drive.read_all([a, b, c])
    assert "error" in got[0] and b in got[0]["error"] and "error" in got[1] and a in got[1]["error"]
    assert got[2]["tasks"] == [{"condition": "blue is calling", "goal": "goods_blue at red"}]
    assert all("tasks" in r for r in drive.read_all([a, c]))


def test_the_other_of_two_buildings(drive):
    assert read(drive, "Whenever white or black rings, haul its cargo over to the other one.") == [
        {"condition": "white is calling", "goal": "goods_white at black"},
        {"condition": "black is calling", "goal": "goods_black at white"}]
    assert read(drive, "When white calls, take its goods to the other one.") is None  # which other?


def test_two_goals_that_cannot_both_hold_in_one_task_are_refused(home):
    assert read(home, "When the computer is on, switch the TV on, and make sure the TV is off.") is None
    assert read(home, "If the stove is on, turn it off and put the towel in the closet.") == \
        [{"condition": "stove is on", "goal": "stove is off and towel inside closet"}]


def test_on_top_of_a_place_that_holds_things_inside_is_refused(home):
    assert read(home, "Put the mug on top of the dishwasher.") is None
    assert read(home, "Put the mug on top of the desk.") == [{"condition": "mug not on desk", "goal": "mug on desk"}]


def test_in_it_is_the_place_the_condition_speaks_of(home):
    assert read(home, "When the closet is open, hang the towel in it.") == \
        [{"condition": "closet is open", "goal": "towel inside closet"}]
    assert read(home, "if the cabinet is open put the mug in") == \
        [{"condition": "cabinet is open", "goal": "mug inside cabinet"}]
