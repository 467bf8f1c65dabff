"""Misread shapes a reviewer found in session 18 (/work/review18/misreads.md): each is refused or
read right now. The sentences are variants made up for the test, not the reviewer's own probes."""

from __future__ import annotations

import pytest

from tests.core.instruction_set import pairs


# -- a note of a state marked as a report is never an order for that state -------------------------
@pytest.mark.parametrize("text", [
    "closet open again",
    "computer still on",
    "Radio on as usual.",
    "plate on the bed again :(",
    "Alert: stove on.",
    "Issue: closet open",
    "Heads up, computer on.",
    "Shut the cabinet. Radio on again.",
    "Shut the cabinet. Btw radio on.",
    "microwave open lol",
])
def test_reported_notes_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("radio off", [("radio is on", "radio is off")]),
    ("radio off again please", [("radio is on", "radio is off")]),
    ("switch the radio off again", [("radio is on", "radio is off")]),
    ("computer still on? switch it off when you can", [("computer is on", "computer is off")]),
    ("If the computer is on again, switch it off", [("computer is on", "computer is off")]),
])
def test_notes_and_orders_beside_reports(home, text, want):
    assert pairs(home, text) == want


# -- a retraction or a correction with no stop before it ---------------------------------------------
@pytest.mark.parametrize("text", [
    "shut the cabinet never mind",
    "switch off the radio forget it",
    "open the closet scratch that",
    "shut the cabinet, actually no.",
    "switch the computer off just kidding",
    "Switch the radio off (not really).",
])
def test_retractions_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("world,text,want", [
    ("home", "shut the cabinet no the closet", [("closet is open", "closet is closed")]),
    ("home", "switch off the radio i mean the computer", [("computer is on", "computer is off")]),
    ("drive", "when white calls take their goods to red i mean purple",
     [("white is calling", "goods_white at purple")]),
    ("drive", "When yellow, sorry, black calls, take their goods to red.",
     [("black is calling", "goods_black at red")]),
    # a hesitation before a name is no correction
    ("drive", "when white calls um take their goods to uh red", [("white is calling", "goods_white at red")]),
    ("home", "Long week. I have forgotten half of what I meant to do. Anyway, please shut the closet.",
     [("closet is open", "closet is closed")]),
])
def test_corrections_without_a_comma(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


# -- a go-ahead said with a negation is not its opposite ---------------------------------------------
@pytest.mark.parametrize("text", [
    "No harm in shutting the cabinet.",
    "Wouldn't hurt to switch the radio off.",
    "Not a bad idea to close the closet.",
])
def test_negated_go_ahead_never_flipped(home, text):
    assert pairs(home, text) is None


# -- conditions no sensor of this world sees -----------------------------------------------------------
@pytest.mark.parametrize("text", [
    "Switch the computer off when nobody is using it and it's not in use.",
    "If the radio is idle, switch it off.",
    "Shut the closet if it's been open too long.",
    "Switch the radio off if it bothers you.",
    "Open the stove when it dings.",
    "When the kids wake up, switch on the radio.",
])
def test_unseen_conditions_refused(home, text):
    assert pairs(home, text) is None


def test_alarm_sounds_still_read(home):
    assert pairs(home, "When it buzzes, switch the alarm clock off.") == [("alarmclock is on", "alarmclock is off")]


# -- which thing: one, either, both, anything ---------------------------------------------------------
@pytest.mark.parametrize("text", [
    "When the computer and the radio are both on, switch one off.",
    "If the cabinet and the closet are open, shut either.",
    "If the cabinet is open, shut both.",
    "Switch off anything that's on.",
    "Radio off if computer on else on.",
    "Shut the cabinet, closet no.",
    "Computer - off, not the radio - off.",
])
def test_open_choices_refused(home, text):
    assert pairs(home, text) is None


def test_either_way_and_something_described(home):
    assert pairs(home, "Put something to drink coffee from into the sink.") == [("mug not inside sink",
                                                                                    "mug inside sink")]


# -- deliveries: other buildings' goods, labels, 'after', other buildings' calls ---------------------
@pytest.mark.parametrize("text", [
    "When white calls, take their goods and black's to red.",
    "When white calls, take their goods to red as well as black's.",
    "When white calls, take everybody's goods to red.",
    "When white calls, source: red.",
    "When white calls, via: red.",
    "If white calls after black, take their goods to red.",
    "When white calls, take their goods to red after black calls.",
    "Unless black calls, take white's goods to red.",
    "If black is idle, take white's goods to red.",
    "When white calls, unless black calls, take their goods to red.",
    "When the white building calls, take its goods halfway to red.",
    "When white calls, take their goods to red lane.",
    "When white calls it off, take their goods to red.",
    "When white calls, take their goods to red. For black, green.",
])
def test_delivery_misreads_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("When white calls, take their goods to red. When black calls, green.",
     [("white is calling", "goods_white at red"), ("black is calling", "goods_black at green")]),
    ("When white calls, take their goods to red. If black calls, then orange.",
     [("white is calling", "goods_white at red"), ("black is calling", "goods_black at orange")]),
    ("When white calls, destination: red.", [("white is calling", "goods_white at red")]),
    ("After white calls, take their goods to red.", [("white is calling", "goods_white at red")]),
    ("Take white's to red when white calls.", [("white is calling", "goods_white at red")]),
])
def test_deliveries_still_read(drive, text, want):
    assert pairs(drive, text) == want


# -- a second review, of this session's own rules (/work/review18b/misreads.md) ----------------------
@pytest.mark.parametrize("world,text", [
    # a later "Only ..." sentence that holds an order of its own, or whose condition could be either order's
    ("home", "Shut the cabinet. Only when the closet is open, shut it too."),
    ("home", "Switch the radio on. Only when the computer is off, and shut the closet."),
    ("home", "Switch off the computer. Only if you can."),
    # a correction that could be of the caller
    ("drive", "Take its goods to red when black calls - no wait, purple calls."),
    ("drive", "take black's goods to red when black calls - no, purple, not black."),
    # a correction inside a condition still open
    ("home", "If the cabinet is open no the closet shut it"),
    ("home", "If the computer is on i mean the radio switch it off"),
    # a reason that names a building no order sends goods to
    ("drive", "When purple calls, take its goods to red. Orange is closed today, so use white."),
    ("drive", "When purple calls take its goods to red. If red is closed, so use white."),
    # an answer that is no answer
    ("home", "Should I shut the closet? Yeah, no."),
    ("home", "Should I switch the radio off? Absolutely, not."),
    ("drive", "Should I take red's goods to white when red calls? Definitely not."),
    # the wash and the containers
    ("home", "Put the plate in the wash."),
    ("home", "Put the towel in the laundry basket."),
    ("drive", "When purple calls, take the red crate to white."),
    ("drive", "When purple calls, take the goods belonging to Sam to white."),
    # a hedge or a question after a second call
    ("drive", "When purple calls, take its goods to red. When black calls, white?"),
    ("drive", "When purple calls, take its goods to red. After black, white."),
    # what a place word in a condition does not name
    ("home", "Put the book on the shelf if it's on the table."),
    ("home", "What about the closet? Open."),
])
def test_second_review_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


@pytest.mark.parametrize("world,text,want", [
    ("home", "Shut the cabinet wait no shut the closet", [("closet is open", "closet is closed")]),
    ("home", "Switch off the computer, no wait, switch off the radio.", [("radio is on", "radio is off")]),
    ("home", "Shut the cabinet. Sorry, shut the closet too.",
     [("cabinet is open", "cabinet is closed"), ("closet is open", "closet is closed")]),
    ("drive", "When purple calls, take its goods to red, no wait, take them to white.",
     [("purple is calling", "goods_purple at white")]),
    ("drive", "When purple calls take its goods to red. Red's back door is shut, so use white.",
     [("purple is calling", "goods_purple at white")]),
    ("home", "Bung the towel in the wash.", [("towel not inside washingmachine", "towel inside washingmachine")]),
])
def test_second_review_read(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


# -- misreads the first reviewer saw again from earlier reviews, closed last -------------------------
@pytest.mark.parametrize("world,text", [
    ("home", "Yeah no shut the cabinet"),
    ("home", "Shut the cabinet, never mind that the radio is on"),
    ("home", "Switch the computer off and the radio stays on."),
    ("home", "Whenever the closet is open, shut the cabinet and it."),
    ("drive", "When orange calls, take a parcel to black."),
    ("drive", "When black and white call at the same time, take their goods to red."),
])
def test_old_misreads_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


@pytest.mark.parametrize("world,text,want", [
    ("home", "open the cabinet and put the plate in it",
     [("cabinet is closed", "cabinet is open"), ("plate not inside cabinet", "plate inside cabinet")]),
    ("home", "never mind the radio, switch off the computer", [("computer is on", "computer is off")]),
    ("drive", "When black and white call, take their goods to red.",
     [("black is calling", "goods_black at red"), ("white is calling", "goods_white at red")]),
])
def test_old_misreads_neighbours_read(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want
