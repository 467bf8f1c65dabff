"""Session 19: an order changed after it is given (a change of plan, 'instead', a thing left out of a
list, an order taken back by its subject's name), the words around it that ask nothing (a radio's
chatter, a description of a building, a reason run on with no stop), and word orders of other
languages. Every sentence here is made up for the test; none is from a sentence set."""

from __future__ import annotations

import pytest

from tests.core.instruction_set import pairs


# -- a change of plan is a correction of the order before it --------------------------------------
@pytest.mark.parametrize("text,want", [
    ("When white calls, bring their parcels to green. Change of plan: bring them to orange.",
     [("white is calling", "goods_white at orange")]),
    ("When white calls, bring their parcels to green. Slight change of plans, take them to black instead.",
     [("white is calling", "goods_white at black")]),
    ("Whenever yellow rings, goods to red. On second thoughts, purple.",
     [("yellow is calling", "goods_yellow at purple")]),
    ("Whenever yellow rings, goods to red. Make that white.", [("yellow is calling", "goods_yellow at white")]),
    ("When blue calls, deliver to red. Deliver to yellow instead.", [("blue is calling", "goods_blue at yellow")]),
    ("When blue calls, deliver to red. Yellow instead!", [("blue is calling", "goods_blue at yellow")]),
    ("Whenever purple calls, their stuff goes to red - change of plan, white.",
     [("purple is calling", "goods_purple at white")]),
])
def test_change_of_plan_drive(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text,want", [
    ("Put the book in the closet. Change of plan, put it on the desk instead.", [("book not on desk", "book on desk")]),
    ("Pop the plate in the sink. Actually, put it on the kitchen table.",
     [("plate not on kitchentable", "plate on kitchentable")]),
    ("On second thought, switch the computer off.", [("computer is on", "computer is off")]),
    ("Actually, close the cabinet.", [("cabinet is open", "cabinet is closed")]),
])
def test_change_of_plan_home(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("world,text", [
    # 'instead' after an order that says what not to do: no correction of it
    ("drive", "When green calls, don't take it to white. Take it to red instead."),
    # 'instead' of an order with nothing before it to replace
    ("home", "Put the towel on the bed instead."),
    # a new order 'instead' of a different one: which one stands?
    ("home", "Turn on the radio. Turn off the computer instead."),
    # a limit of time in the correction
    ("home", "Put the book on the desk. Actually, put it on the bed on the weekend."),
])
def test_change_of_plan_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


# -- a thing left out of the list of the sentence before -------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("Switch off the computer and the radio. Actually leave the computer, my son is gaming.",
     [("radio is on", "radio is off")]),
    ("Could you turn off the radio and the tv? Leave the radio.", [("tv is on", "tv is off")]),
    ("Close the fridge and the closet. Actually, leave the closet open.", [("fridge is open", "fridge is closed")]),
    # a statement before: nothing to leave out of, the thing left is one of the two named
    ("The fridge and the cabinet are both open. Leave the fridge, close the other one.",
     [("cabinet is open", "cabinet is closed")]),
])
def test_left_out_of_the_list_before(home, text, want):
    assert pairs(home, text) == want


def test_the_one_thing_ordered_left_is_refused(home):
    assert pairs(home, "Switch the radio off. Leave the radio as it is.") is None


# -- an order taken back by its subject's name ------------------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("Close the closet. Actually scratch the closet, switch on the tv.", [("tv is off", "tv is on")]),
    ("Put the paper on the desk and the mug in the sink. Never mind the paper, I'll sort it.",
     [("mug not inside sink", "mug inside sink")]),
    ("Turn the computer off and shut the dishwasher. Forget about the computer.",
     [("dishwasher is open", "dishwasher is closed")]),
    # no order before it names the radio: 'never mind' asks nothing of it
    ("never mind the radio, close the fridge", [("fridge is open", "fridge is closed")]),
])
def test_taken_back_by_name_home(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text,want", [
    ("When red calls, take their goods to blue, and when black calls, take theirs to white. Scrap the black one.",
     [("red is calling", "goods_red at blue")]),
    ("If yellow calls, goods to green. If orange calls, goods to red. Forget orange, they cancelled.",
     [("yellow is calling", "goods_yellow at green")]),
])
def test_taken_back_by_name_drive(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("world,text", [
    # the name is also the place an order keeps: which order goes?
    ("home", "Put the mug in the dishwasher. Forget the dishwasher."),
    ("drive", "When purple calls, take their goods to green. Forget green."),
])
def test_taken_back_unclear_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


# -- words that ask nothing --------------------------------------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("Unit five, come in. Orange is on the line. Collect their cargo and run it to white. Do you copy?",
     [("orange is calling", "goods_orange at white")]),
    ("Base to all vans: whenever green calls, their goods go to black. Over and out.",
     [("green is calling", "goods_green at black")]),
    ("When black calls, take their goods to yellow. Yellow is the tall one by the station.",
     [("black is calling", "goods_black at yellow")]),
    ("Good morning, so sorry to bother you. When red calls, could you take their stuff to green?",
     [("red is calling", "goods_red at green")]),
    ("Deliver the goods to white. Only when orange calls though, they're the customer.",
     [("orange is calling", "goods_orange at white")]),
])
def test_words_around_the_order_drive(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text,want", [
    # a reason run on with no stop (these read the order's state as its goal before)
    ("shut the dishwasher its been left open again", [("dishwasher is open", "dishwasher is closed")]),
    ("switch the radio off it is on", [("radio is on", "radio is off")]),
    ("close the cabinet it was left open again", [("cabinet is open", "cabinet is closed")]),
    # 'please, then': two orders, not a condition and its order (read as one before)
    ("radio off please, then open the closet",
     [("radio is on", "radio is off"), ("closet is closed", "closet is open")]),
    # who did it, in brackets
    ("The cabinet got left open (not by me!) so can you shut it.", [("cabinet is open", "cabinet is closed")]),
    ("My aunt knitted that blanket. Anyway could you put the book on the desk?",
     [("book not on desk", "book on desk")]),
    ("Where does the paper live? On the desk. Put it back there.", [("paper not on desk", "paper on desk")]),
    ("Put the book on the bed. No wait, on the desk. The desk.", [("book not on desk", "book on desk")]),
])
def test_words_around_the_order_home(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    # an order hidden by a word before it is refused, never dropped as a scene before the next order
    "qwz you put the apple on the bed. switch on the radio",
    "zorp you close the closet. turn the tv off",
    # 'then' inside a condition stays the condition's
    "If the radio is on please then close the fridge and shut it twice",
])
def test_hidden_orders_refused(home, text):
    assert pairs(home, text) is None


# -- typed slips of short words ------------------------------------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("cud u shut the fridge", [("fridge is open", "fridge is closed")]),
    ("wud ya put the towel in the closet", [("towel not inside closet", "towel inside closet")]),
    ("Put the apple on the desk. Than turn off the computer.",
     [("apple not on desk", "apple on desk"), ("computer is on", "computer is off")]),
])
def test_slips_of_short_words(home, text, want):
    assert pairs(home, text) == want


# -- word orders of other languages and short ellipses ---------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("When green calls, her parcels you bring to purple.", [("green is calling", "goods_green at purple")]),
    ("When orange calls, goods of orange to black deliver.", [("orange is calling", "goods_orange at black")]),
    ("If calling is white, their stuff take to red.", [("white is calling", "goods_white at red")]),
    ("When red calls, take their goods to blue. Also yellow same.",
     [("red is calling", "goods_red at blue"), ("yellow is calling", "goods_yellow at blue")]),
    ("when purple calls bring its stuff to white and do the same for orange",
     [("purple is calling", "goods_purple at white"), ("orange is calling", "goods_orange at white")]),
])
def test_other_word_orders_drive(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("world,text,want", [
    ("home", "The plate to the dishwasher bring.", [("plate not inside dishwasher", "plate inside dishwasher")]),
    ("home", "The cellphone on the desk you put.", [("cellphone not on desk", "cellphone on desk")]),
    # a statement, not an order turned round
    ("drive", "The goods you take to yellow are fragile.", None),
])
def test_other_word_orders_home(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


# -- 'back' is the first thing's own place; a scene of several things at one place lends that place to
# each thing's own order (session 22: before, refused)
@pytest.mark.parametrize("text,want", [
    ("Put the mug back and the cellphone on the desk.",
     [("mug not inside cabinet", "mug inside cabinet"), ("cellphone not on desk", "cellphone on desk")]),
    ("Put the remote away, and the apple in the fridge.",
     [("remotecontrol not on coffeetable", "remotecontrol on coffeetable"),
      ("apple not inside fridge", "apple inside fridge")]),
    ("put the towel back and the paper too",
     [("towel not inside closet", "towel inside closet"), ("paper not on desk", "paper on desk")]),
    ("About the towel: it's on the bed again. Put it away.", [("towel on bed", "towel inside closet")]),
    ("The apple and the paper are on the bed. Turn the radio on.", [("radio is off", "radio is on")]),
    ("The mug and the book are both on the sofa. Put the mug in the sink.", [("mug on sofa", "mug inside sink")]),
    ("The mug is next to the book on the sofa. Put it in the sink.", None),
])
def test_back_and_scenes_of_several_things(home, text, want):
    assert pairs(home, text) == want


# -- a delivery order said again after a correction's opener replaces the caller's order ------------
@pytest.mark.parametrize("text,want", [
    ("When orange calls, take their goods to red. Actually, when orange calls, take them to black.",
     [("orange is calling", "goods_orange at black")]),
    ("When green calls take theirs to white, and when blue calls take theirs to red. Change of plan for green, "
     "take theirs to purple.",
     [("green is calling", "goods_green at purple"), ("blue is calling", "goods_blue at red")]),
    ("whenever yellow calls, goods to blue. correction: for yellow, take them to orange.",
     [("yellow is calling", "goods_yellow at orange")]),
    ("When white calls, take thier gods to red.", [("white is calling", "goods_white at red")]),
    ("Parcels collected from purple are to go to black whenever purple calls.",
     [("purple is calling", "goods_purple at black")]),
])
def test_restated_and_slipped_drive(drive, text, want):
    assert pairs(drive, text) == want


def test_a_restated_order_of_another_caller_is_refused(drive):
    assert pairs(drive, "When red calls, take their goods to blue. Actually, when white calls, take them to green.") \
        is None
