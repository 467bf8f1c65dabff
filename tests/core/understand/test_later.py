"""Session 18: a condition said in a later sentence, the robot's own step as a condition, one 'it'
for two things, where several things are, and corrections that keep the condition said with them.
Every sentence here is made up for the test; none is from a sentence set."""

from __future__ import annotations

import pytest

from tests.core.instruction_set import pairs


# -- "Only when ..." in the next sentence is the order's condition ---------------------------------
@pytest.mark.parametrize("text,want", [
    ("Bring orange's parcels to white. Only when orange calls, though.",
     [("orange is calling", "goods_orange at white")]),
    ("take yellow's stuff to black. but only if yellow rings", [("yellow is calling", "goods_yellow at black")]),
    ("Deliver blue's goods to purple. Only when it calls.", [("blue is calling", "goods_blue at purple")]),
    ("Take white's cargo to red, but only when white calls.", [("white is calling", "goods_white at red")]),
])
def test_later_condition_drive(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text,want", [
    ("Shut the cabinet. Only if it's open, though.", [("cabinet is open", "cabinet is closed")]),
    ("Switch the computer off. Only when the alarm clock is on.", [("alarmclock is on", "computer is off")]),
    ("Put the plate in the dishwasher. Only if it's on the bed.", [("plate on bed", "plate inside dishwasher")]),
    ("put the book on the shelf but only if it's on the sofa", [("book on sofa", "book on bookshelf")]),
    ("Only if the closet is open, shut it.", [("closet is open", "closet is closed")]),
])
def test_later_condition_home(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("world,text", [
    # a condition after an order that has one already: two conditions for one action
    ("drive", "When green calls, take its goods to red. Only when yellow calls, though."),
    # a limit that is no condition of this world
    ("drive", "Take purple's goods to black. Only on Mondays."),
    ("drive", "Take white's goods to red. Only when white calls, not before."),
    ("home", "Close the cabinet. Only after lunch."),
])
def test_later_limits_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


# -- the robot's own step is no condition to wait for ----------------------------------------------
@pytest.mark.parametrize("text", [
    "after switching off the radio, shut the closet",
    "After you close the cabinet, turn the computer on.",
    "When you turn the tv on, open the closet.",
])
def test_own_step_refused(home, text):
    assert pairs(home, text) is None


def test_own_step_said_as_done_is_an_order_before(home):
    """'once you've put the book away, close the fridge': the writer's step said as done, then the
    order: two orders in that order (since session 23; a blind set labels them so)."""
    assert pairs(home, "once you've put the book away, close the fridge") == [
        ("book not on bookshelf", "book on bookshelf"), ("fridge is open", "fridge is closed")]


@pytest.mark.parametrize("text,want", [
    ("after the radio is switched off, shut the closet", [("radio is off", "closet is closed")]),
    ("when you see the plate on the bed, put it in the sink", [("plate on bed", "plate inside sink")]),
    ("if somebody turns the computer on, switch it off", [("computer is on", "computer is off")]),
])
def test_conditions_beside_own_steps(home, text, want):
    assert pairs(home, text) == want


# -- one 'it' after a condition on two things ------------------------------------------------------
@pytest.mark.parametrize("text", [
    "if the cabinet is open and the dishwasher is open, shut it",
    "If the radio and the computer are on, switch it off.",
    "if the book is on the bed and the paper is on the bed put it on the desk",
])
def test_one_it_for_two_things_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("If the radio and the computer are on, switch them off.",
     [("radio is on", "radio is off"), ("computer is on", "computer is off")]),
    ("if the radio or the computer is on, switch it off",
     [("radio is on", "radio is off"), ("computer is on", "computer is off")]),
])
def test_pronouns_that_fit(home, text, want):
    assert pairs(home, text) == want


# -- where several things are -----------------------------------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("Move the book and the paper from the bed to the desk.",
     [("book on bed", "book on desk"), ("paper on bed", "paper on desk")]),
    ("put the plate, the mug and the apple from the sofa in the sink",
     [("plate on sofa", "plate inside sink"), ("mug on sofa", "mug inside sink"),
      ("apple on sofa", "apple inside sink")]),
])
def test_where_several_things_are(home, text, want):
    assert pairs(home, text) == want


def test_where_one_of_several_is_refused(home):
    # which is on the sofa: the mugs only, or the paper too?
    assert pairs(home, "Put the paper and any mugs you find on the sofa into the sink") is None


# -- a correction keeps the condition said after what it takes back --------------------------------
@pytest.mark.parametrize("text,want", [
    ("take blue's goods to red when blue calls - actually make that white, not red",
     [("blue is calling", "goods_blue at white")]),
    ("bring orange's stuff to green when orange calls, no wait, to black",
     [("orange is calling", "goods_orange at black")]),
])
def test_correction_keeps_condition(drive, text, want):
    assert pairs(drive, text) == want


# -- words ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("world,text,want", [
    ("home", "cna you shut the closet", [("closet is open", "closet is closed")]),
    ("home", "pop the towel in the wash", [("towel not inside washingmachine", "towel inside washingmachine")]),
    ("drive", "Whenever green or red calls, take the caller's goods to white.",
     [("green is calling", "goods_green at white"), ("red is calling", "goods_red at white")]),
    ("drive", "When blue is calling, the parcels belonging to blue should go to orange.",
     [("blue is calling", "goods_blue at orange")]),
    ("drive", "On a pickup request from black, take black's goods to red.",
     [("black is calling", "goods_black at red")]),
    ("drive", "Truck 7, when white calls take its goods to purple.", [("white is calling", "goods_white at purple")]),
    ("drive", "if red calls... yeah take their goods to green", [("red is calling", "goods_red at green")]),
])
def test_words(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


# -- a topic named first, then a condition or an order on 'it' ---------------------------------------
@pytest.mark.parametrize("world,text,want", [
    ("drive", "As for yellow: when it calls, take its goods to black.",
     [("yellow is calling", "goods_yellow at black")]),
    ("drive", "Regarding green, whenever it rings, bring their stuff to white.",
     [("green is calling", "goods_green at white")]),
    ("drive", "Treat black like this: when it calls, take its goods to red. Do the same for blue.",
     [("black is calling", "goods_black at red"), ("blue is calling", "goods_blue at red")]),
    ("home", "About the plate: if it's on the bed, put it in the sink.", [("plate on bed", "plate inside sink")]),
    ("home", "For the closet, if it is open shut it", [("closet is open", "closet is closed")]),
])
def test_topic_first(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("text", [
    "For yellow, when black calls take its goods to red.",  # whose goods: yellow's or black's?
    "For yellow, take its goods to red.",  # no call
])
def test_topic_refused(drive, text):
    assert pairs(drive, text) is None


# -- "respectively" pairs the callers with the destinations ------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("If yellow or black calls, take their goods to purple and orange respectively.",
     [("yellow is calling", "goods_yellow at purple"), ("black is calling", "goods_black at orange")]),
    ("when the white and the green building call, deliver the goods to blue and red, respectively",
     [("white is calling", "goods_white at blue"), ("green is calling", "goods_green at red")]),
])
def test_respectively(drive, text, want):
    assert pairs(drive, text) == want


def test_respectively_to_itself_refused(drive):
    assert pairs(drive, "If yellow or black calls, take their goods to purple and black respectively.") is None


# -- a question the writer answers, and a correction that gives its reason ---------------------------
@pytest.mark.parametrize("world,text,want", [
    ("home", "Where does the paper go? The desk, of course.", [("paper not on desk", "paper on desk")]),
    ("home", "Where should the plate go? In the dishwasher.",
     [("plate not inside dishwasher", "plate inside dishwasher")]),
    ("home", "What about the computer? Off.", [("computer is on", "computer is off")]),
    ("home", "Should I shut the closet? Yes.", [("closet is open", "closet is closed")]),
    ("drive", "Where do yellow's parcels go when it calls? To black.",
     [("yellow is calling", "goods_yellow at black")]),
    ("drive", "When orange calls take its goods to green. Green's back gate is shut, so make it purple instead.",
     [("orange is calling", "goods_orange at purple")]),
])
def test_answered_and_reasoned(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("world,text", [
    ("home", "Should I shut the closet? No."),
    ("home", "Where does the plate go? No idea."),
    ("drive", "Where do yellow's parcels go when it calls?"),
])
def test_unanswered_questions_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


# -- after the sealed set was scored: who left the thing, "this applies", a reason with a time -------
@pytest.mark.parametrize("world,text,want", [
    ("home", "The kids left the plate on the sofa again. Could you put it back?",
     [("plate on sofa", "plate inside cabinet")]),
    ("home", "My flatmate dropped the book on the bed. Put it back.", [("book on bed", "book on bookshelf")]),
    ("drive", "Green's goods are to be taken to black. This applies whenever green calls.",
     [("green is calling", "goods_green at black")]),
    ("drive", "When orange calls, drop their stuff at red. Actually red's side gate is shut this week, so use white.",
     [("orange is calling", "goods_orange at white")]),
])
def test_after_the_sealed_set(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want
