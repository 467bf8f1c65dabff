"""Reports, remarks and chatter around an order (session 17): what is read, and what must never be
read as an order. Every sentence here is made up for the test; none is from a sentence set."""

from __future__ import annotations

import pytest

from exrap_drive.errors import GroundingError
from tests.core.instruction_set import pairs


# -- a report of how things are, or of what someone did, orders nothing ---------------------------
@pytest.mark.parametrize("text", [
    "the closet isn't closed",  # never "open the closet"
    "heads up, the radio still isn't off",
    "dishwasher not shut",
    "the microwave is always open!",
    "the radio's always on in this house",
    "you didn't shut the closet",
    "the kids still haven't turned the computer off",
    "the alarm clock won't turn off",
    "the cabinet door doesn't close",
    "I can't open the microwave",
    "The cabinet never stays shut.",
    "the computer is never off",
    "close the closet. wait it's already closed",
    "shut the cabinet, it's already shut",
])
def test_reports_order_nothing(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    # what an order looks like next to a report
    ("the computer should not be on", [("computer is on", "computer is off")]),
    ("the radio is not to be on", [("radio is on", "radio is off")]),
    ("the stove can't be on", [("stove is on", "stove is off")]),
    ("make sure the computer isn't on", [("computer is on", "computer is off")]),
    ("The closet is never left open.", [("closet is open", "closet is closed")]),
    ("I don't want the radio left on.", [("radio is on", "radio is off")]),
    ("if the computer is already on, turn the radio off", [("computer is on", "radio is off")]),
    # a complaint before the order lends it nothing
    ("The cabinet never stays shut. Whenever it's open, put the plate in it and close it.",
     [("cabinet is open", "plate inside cabinet and cabinet is closed")]),
])
def test_orders_beside_reports(home, text, want):
    assert pairs(home, text) == want


# -- no need, a permission, a doubt, a go-ahead, a delay: never dropped ---------------------------
@pytest.mark.parametrize("text", [
    "no need to shut the cabinet",
    "don't bother switching the radio off",
    "you don't have to close the closet",
    "the towel can stay on the bed",
    "the microwave can stay open",
    "I'm not sure you should turn the computer off",
    "switch the radio off after I confirm",
    "close the cabinet on my signal",
    "turn the computer off, check with me first",
    "let me shut the cabinet",
    "you close the closet, I'll get the cabinet",
    "open the cabinet for a sec",
    "turn the radio on for now",
    "shut the closet in a minute",
    "put the towel away shortly",
    "switch the radio off at teatime",
    "turn the tv off occasionally",
    "switch the computer off, probably",
    "throw the towel away",
    "put the mug back where you found it",
    "switch the radio on, it's a joke",
    "put the plate in the sink, it's for tomorrow",
    "turn the radio off, it's not time yet",
    "shut the closet, it's optional",
    "turn the computer off, I'm still using it",
    "Put the plate in the sink on Sundays.",
    "Shut the cabinet next month",
    "if the cabinet is... hmm. put the plate in it",
    # a statement after the order about another thing: no order for it
    "switch the radio off, the computer is fine",
    "put the plate in the sink, the mug is fine where it is",
    "shut the cabinet, the closet stays open",
    # list headings that do not order their items
    "Status:\n- radio on\n- cabinet open",
    "Problems:\n- closet open",
    "Not needed:\n- radio off",
    "[x] radio off\n[ ] computer off",
])
def test_household_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("No rush:\n- computer off\n- mug in the sink",
     [("computer is on", "computer is off"), ("mug not inside sink", "mug inside sink")]),
    ("Never:\n- radio on", [("radio is on", "radio is off")]),
    ("shut the closet, it's been open for hours", [("closet is open", "closet is closed")]),
    ("the towel has been on the bed all week. put it away", [("towel on bed", "towel inside closet")]),
])
def test_household_notes_and_reasons(home, text, want):
    assert pairs(home, text) == want


# -- chatter around the order ---------------------------------------------------------------------
@pytest.mark.parametrize("text,want", [
    ("Rough week, the boiler broke again and I've lost track of the days. Anyway, switch the computer off.",
     [("computer is on", "computer is off")]),
    ("Note for the robot. Shut the microwave.", [("microwave is open", "microwave is closed")]),
    ("Could you do me a favour? Shut the microwave.", [("microwave is open", "microwave is closed")]),
    ("Sorry to bother you. Put the towel away.", [("towel not inside closet", "towel inside closet")]),
    ("Shut the microwave. I keep forgetting.", [("microwave is open", "microwave is closed")]),
    ("Put the towel away. I've got a stack of ironing to get through later.",
     [("towel not inside closet", "towel inside closet")]),
    ("argh plate in sink pls. dogs again", [("plate not inside sink", "plate inside sink")]),
    ("My phone is on the bed, don't ask. Put it on the desk.", [("cellphone on bed", "cellphone on desk")]),
    ("if you could put the book back that would be a weight off my mind",
     [("book not on bookshelf", "book on bookshelf")]),
    ("pleas put the mug in the sink", [("mug not inside sink", "mug inside sink")]),
    ("Radio - off. Stove - off.", [("radio is on", "radio is off"), ("stove is on", "stove is off")]),
    ("Why is the towel on the sofa?? If you see it there, put it away.", [("towel on sofa", "towel inside closet")]),
    ("mug in the sink and turn the radio off",
     [("mug not inside sink", "mug inside sink"), ("radio is on", "radio is off")]),
    ("Turn the computer off. The radio can stay as it is.", [("computer is on", "computer is off")]),
    ("Put the book away. no idea who put it there", [("book not on bookshelf", "book on bookshelf")]),
])
def test_household_chatter(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "Only for tonight. Anyway, shut the closet.",  # what comes before 'anyway' limits it
    "Everything off please. Anyway, shut the closet too.",
    "Shut the closet. jk",
    "Shut the closet. Thoughts?",
    "Shut the closet. I misspoke.",
    "Open the dishwasher. I just started a wash.",
    "The radio is always off. Turn the computer on.",  # a rule or a complaint: never dropped
    "When the radio, oops, the computer is on, shut the closet.",
    "Shut the closet. others",
    "Shut the closet. I'll do it myself.",
])
def test_household_chatter_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("Unit three, be advised: whenever purple calls, run their load to white. Over.",
     [("purple is calling", "goods_purple at white")]),
    ("Van one, standing instruction: on any call from green, their cargo goes to red. Copy?",
     [("green is calling", "goods_green at red")]),
    ("Kindly be advised that, upon a call from the white building, the driver shall take white's goods to black.",
     [("white is calling", "goods_white at black")]),
    ("so like if purple calls just take their junk to red k", [("purple is calling", "goods_purple at red")]),
    ("ugh orange won't stop calling. take their stuff to white when they do",
     [("orange is calling", "goods_orange at white")]),
    ("when the green won calls take their stuff two purple", [("green is calling", "goods_green at purple")]),
    ("new rule: red calls, red's goods head to white.", [("red is calling", "goods_red at white")]),
    ("if blue pings us, their stuff's going to yellow", [("blue is calling", "goods_blue at yellow")]),
    ("Dispatcher note: yellow has called. Take its goods to green.", [("yellow is calling", "goods_yellow at green")]),
    ("Just two stops this shift, red and black. Whenever red calls, take its goods to the other one.",
     [("red is calling", "goods_red at black")]),
    ("Hi, it's Jo from the depot, sorry about the mess earlier. Anyway: when green calls, get their stuff to white.",
     [("green is calling", "goods_green at white")]),
    ("New rule for the van: if orange calls, orange's goods to red. That's all for now.",
     [("orange is calling", "goods_orange at red")]),
    ("Just so you know, white usually calls around midday. When they do, their goods go to red.",
     [("white is calling", "goods_white at red")]),
])
def test_delivery_chatter(drive, text, want):
    assert pairs(drive, text) == want


def test_a_stopped_call_is_never_a_call(drive):
    """'when orange stops calling, take their goods to black': the idle state, never the call; and a
    building's own goods wait only while it calls, so the order is refused (since session 23)."""
    with pytest.raises(GroundingError) as err:
        drive.parse("when orange stops calling, take their goods to black")
    assert "orange is idle" in str(err.value) and "orange's goods wait only while orange calls" in str(err.value)


@pytest.mark.parametrize("text", [
    "When red calls, take the goods to blue, it's closed",
    "When red calls, take the goods to blue, they're shut this week",
    "when red calls take some of its goods to blue",
    "when black calls, its goods used to go to white",
    "when red calls, take their goods to blue after I approve",
    "When red calls take the goods to blue on Sundays",
    "when red calls, take their goods to blue probably",
])
def test_delivery_refused(drive, text):
    assert pairs(drive, text) is None
