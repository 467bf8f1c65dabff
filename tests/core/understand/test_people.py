"""Shapes of everyday messages read since the held35 set was written (session 15): each rule with
cases it must read and cases it must still refuse. Every sentence here is made up for the test;
none is from a sentence set."""

from __future__ import annotations

import pytest

from exrap_drive.core.understand.spelling import english
from tests.core.instruction_set import pairs


@pytest.mark.parametrize("text,want", [
    # a condition cut off from its action by "..." or a full stop
    ("If the stove is on... switch it off.", [("stove is on", "stove is off")]),
    ("When the dishwasher is open. Shut it.", [("dishwasher is open", "dishwasher is closed")]),
    # a pause inside a phrase
    ("if the closet is... uh... open, close it", [("closet is open", "closet is closed")]),
    ("put the plate in the... dishwasher", [("plate not inside dishwasher", "plate inside dishwasher")]),
    # two slips, one of them in a two-word name
    ("swtich the alarm clok off", [("alarmclock is on", "alarmclock is off")]),
    # an order ending in "?" is a request
    ("the closet is open again. shut it?", [("closet is open", "closet is closed")]),
    # a statement of where a thing is, then an order on it: the condition
    ("the towel is still on the sofa, can you put it in the washing machine",
     [("towel on sofa", "towel inside washingmachine")]),
    ("There is a plate on the desk, stick it in the sink.", [("plate on desk", "plate inside sink")]),
    ("There's an apple on the bed. Put it in the fridge.", [("apple on bed", "apple inside fridge")]),
    # a phrase of where the thing is before "to" its destination
    ("carry the paper on the bed over to the desk", [("paper on bed", "paper on desk")]),
    # the thing named first, then the order on "it"
    ("The radio, please switch it off.", [("radio is on", "radio is off")]),
    # remarks that name nothing of the world
    ("The neighbours were loud last night. Turn the computer off.", [("computer is on", "computer is off")]),
    ("Put the mug in the dishwasher. My sister was here, don't ask.",
     [("mug not inside dishwasher", "mug inside dishwasher")]),
    # a label before a colon
    ("Quick favour from me: close the microwave.", [("microwave is open", "microwave is closed")]),
    # what someone did, and when: not when to act
    ("I think I left the radio on this morning, could you switch it off?", [("radio is on", "radio is off")]),
    # a wish said in the past tense after a polite wrapper
    ("It would be lovely if the remote went back on the coffee table.",
     [("remotecontrol not on coffeetable", "remotecontrol on coffeetable")]),
    # homophones of speech-to-text
    ("put the mug on the kitten table", [("mug not on kitchentable", "mug on kitchentable")]),
])
def test_household_people(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "if it's chilly, switch the stove on",  # "chilly" is nothing the world observes (no slip of a known word)
    "if it's cold, switch the stove on",  # "cold" is a word of its own, not "could"
    "put the radio on Radio Gold",  # a station the world does not have
    "turn the tv on to the football",  # a programme the world does not have
    "Did you turn the radio off?",  # a question about what was done
    "Close the fridge. Actually, don't bother.",  # the second sentence takes the order back
    "Close the fridge. Not tonight.",  # the second sentence limits the order
    "Put the mug in the sink. Only if it's dirty.",
    "put the book on the bed on the shelf",  # no "to": which is where it is, which where it goes?
    "Turn the radio off this evening.",  # a time for the order itself
    "Tonight: turn the tv off.",  # a label that limits the order
])
def test_household_people_still_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("When yellow calls... take its goods to purple.", [("yellow is calling", "goods_yellow at purple")]),
    ("when grn calls take the stuf to blk", [("green is calling", "goods_green at black")]),
    ("wen prpl calls, goods 2 orng", [("purple is calling", "goods_purple at orange")]),
    ("when reed calls, bring its goods to blew", [("red is calling", "goods_red at blue")]),
    ("if white cause, take its goods to black", [("white is calling", "goods_white at black")]),
    ("Black and purple ring a lot; when either one does, their goods go to white.",
     [("black is calling", "goods_black at white"), ("purple is calling", "goods_purple at white")]),
    ("Green and yellow are on this run. When green calls, take its goods to red; when the other one calls, to blue.",
     [("green is calling", "goods_green at red"), ("yellow is calling", "goods_yellow at blue")]),
    ("If black calls take its goods to white, and if orange, to purple.",
     [("black is calling", "goods_black at white"), ("orange is calling", "goods_orange at purple")]),
    ("whenever blue calls, pick up blue's own cargo and drop it at red", [("blue is calling", "goods_blue at red")]),
    ("Parcels from the orange building, whenever it calls, should go to green.",
     [("orange is calling", "goods_orange at green")]),
    ("when white calls its goods were going to red but now it's black.",
     [("white is calling", "goods_white at black")]),
    ("Van two from base: on a call from red, red's cargo to green. Over and out.",
     [("red is calling", "goods_red at green")]),
    ("Evening! The ring road was jammed for ages. New rule from dispatch: whenever yellow calls, its goods go to"
     " white.", [("yellow is calling", "goods_yellow at white")]),
    ("If red calls, swing by and pick up its goods, then drop them at blue.",
     [("red is calling", "goods_red at blue")]),
])
def test_delivery_people(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "When red calls. Blue is busy.",  # the stop ends a condition with nothing to do
    "when bl calls take its goods to rd",  # too short to say which building
    "When the other one calls, take its goods to white.",  # the other of nothing named
    "Red, blue and green call. When the other one calls, take its goods to white.",  # the other of three
    "when purple, take its goods to green",  # no call said anywhere
    "when red calls their goods were going to blue",  # no new route
    "Nobody calls on Sundays. When red calls, take its goods to blue.",  # the first sentence limits the calls
])
def test_delivery_people_still_refused(drive, text):
    assert pairs(drive, text) is None


def test_english_words_come_from_the_encoder_vocabulary():
    words = english()
    assert {"cold", "sync", "kitten", "could"} <= words
    assert not {"swich", "clok", "frdge", "micowave"} & words
