"""Stage 3: frames read from a clause's halves (subjects still unresolved)."""

from __future__ import annotations

import pytest

from exrap_drive.core.understand import NONE, REF
from exrap_drive.core.understand.refusals import Refuse
from tests.core.instruction_set import read
from tests.core.understand.conftest import cut


def frames(interp, text):
    c = cut(interp, text)
    conds = interp.frames.condition(c.condition, c.negating) if c.condition is not None else None
    goals = interp.frames.action(c.action, standing=c.condition is None)
    return conds, goals


def test_a_state_condition_and_a_state_goal(home):
    (cond,), (goal,) = frames(home, "If the radio is blaring, kill it.")
    assert (cond.subjects, cond.kind, cond.values) == (["radio"], "state", frozenset({"on"}))
    assert (goal.subjects, goal.kind, goal.values) == ([REF], "state", frozenset({"off"}))


def test_a_place_goal_and_a_standing_order(home):
    conds, (goal,) = frames(home, "Pop the mug back in the cupboard.")
    assert conds is None and (goal.kind, goal.place, goal.subjects) == ("loc", "cabinet", ["mug"])


def test_two_goals_on_one_subject(home):
    _, goals = frames(home, "When the stove is on, switch it off and shut it.")
    assert [sorted(g.values) for g in goals] == [["off"], ["closed"]]


def test_negation_and_an_unknown_condition_word(home):
    (cond,), _ = frames(home, "If the TV isn't on, turn it on.")
    assert cond.negated and cond.values == frozenset({"on"})
    with pytest.raises(Refuse, match="'full' is nothing this world observes"):
        frames(home, "Once the mug is full, put it in the sink.")  # never dropped
    with pytest.raises(Refuse, match="'raining' is nothing this world observes"):
        frames(home, "If it's raining when the TV is on, turn it off.")  # beside a state it can see


def test_a_possessive_before_a_word_no_list_knows_is_another_thing(home, drive):
    for text in ("Put the remote's batteries in the cupboard.", "If the stove's extractor fan is on, switch it off."):
        assert read(home, text) is None
    assert read(home, "When the washer's door is open, close it.") == \
        [{"condition": "washingmachine is open", "goal": "washingmachine is closed"}]
    assert read(drive, "When purple calls, bring its goods to the red building's car park.") is None
    assert read(drive, "If the orange building's manager phones, take the goods to blue.") is None


def test_a_delivery_frame(drive):
    (cond,), (goal,) = frames(drive, "Whenever the orange building gives a ring, haul its stuff to purple.")
    assert (cond.subjects, cond.values) == (["orange"], frozenset({"calling"}))
    assert (goal.kind, goal.subjects, goal.place) == ("delivery", [REF], "purple")


def test_no_subject_named(home):
    _, (goal,) = frames(home, "Turn on.")
    assert goal.subjects == [NONE]


@pytest.mark.parametrize("text,word", [
    ("If the dog is on the sofa, put the towel on the bed.", "dog"),  # never a pronoun's guess
    ("If the window is open, close the fridge.", "window"),
    ("Turn the lights off when the tv is on.", "lights"),  # a verb of the lists used as a noun
])
def test_a_thing_the_world_lacks_is_named(home, text, word):
    from exrap_drive.core.understand import Refusal

    with pytest.raises(Refusal, match=f"it names '{word}', which is not in this world"):
        home.parse(text)


def test_a_place_the_world_lacks_after_a_preposition_is_no_subject(home):
    from tests.core.instruction_set import read

    assert read(home, "Put the paper in the cabinet, not on the floor.") == \
        [{"condition": "paper not inside cabinet", "goal": "paper inside cabinet"}]
    assert read(home, "Books left on the sofa should be shelved.") == \
        [{"condition": "book on sofa", "goal": "book on bookshelf"}]


def test_an_order_without_its_verb(home, drive):
    assert read(drive, "Yellow's parcels to black whenever yellow calls.") == \
        [{"condition": "yellow is calling", "goal": "goods_yellow at black"}]
    assert read(home, "If the towel is on the bed, back in the closet with it.") == \
        [{"condition": "towel on bed", "goal": "towel inside closet"}]
    assert read(home, "The book on the bed, back on the ledge.") is None  # no ledge: not a guess


def test_the_object_after_a_switching_particle_must_be_a_thing_here(home):
    assert read(home, "Switch off the heater when the radio is on.") is None
    assert read(home, "Switch off the radio when the TV is on.") == [{"condition": "tv is on", "goal": "radio is off"}]
