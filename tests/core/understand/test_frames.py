"""Stage 3: frames read from a clause's halves (subjects still unresolved)."""

from __future__ import annotations

import pytest

from exrap_drive.core.understand import NONE, REF, InstructionInterpreter
from tests.core.instruction_set import world


@pytest.fixture(scope="module")
def home():
    return InstructionInterpreter(world("home"))


@pytest.fixture(scope="module")
def drive():
    return InstructionInterpreter(world("drive"))


def frames(interp, text):
    (part,) = interp.clauses.split(interp.world.mentions(text))
    c = interp.clauses.cut(part)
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
    (cond,), _ = frames(home, "Once the mug is full, put it in the sink.")
    assert cond.kind == "none" and cond.unknown == ["full"]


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
