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


@pytest.mark.parametrize("text,want", [
    # "X not Y" with no comma: the one turned down
    ("switch the radio on not the tv", [("radio is off", "radio is on")]),
    ("shut the closet not the cabinet", [("closet is open", "closet is closed")]),
    ("put the apple in the fridge not the cabinet", [("apple not inside fridge", "apple inside fridge")]),
    # openers, tags and sign-offs
    ("heading out, can you turn off the radio and the computer. nite",
     [("radio is on", "radio is off"), ("computer is on", "computer is off")]),
    ("Robot, you will put the towel in the closet, yes?", [("towel not inside closet", "towel inside closet")]),
    ("Would you mind awfully closing the dishwasher? Ta", [("dishwasher is open", "dishwasher is closed")]),
    ("Mad week. Could you put the book back on the shelf?", [("book not on bookshelf", "book on bookshelf")]),
    # a wish in the past tense: where a thing would be, or its state
    ("it'd be lovely if the plate was back in the cabinet", [("plate not inside cabinet", "plate inside cabinet")]),
    ("I'd love it if the computer was off.", [("computer is on", "computer is off")]),
    # what the thing has been doing, after the order
    ("please turn the radio off, it's been on all afternoon", [("radio is on", "radio is off")]),
    # a condition between the verb and where the thing goes
    ("put the remote, if it's on the bed, on the coffee table",
     [("remotecontrol on bed", "remotecontrol on coffeetable")]),
    # "the same" under a condition of its own, or after a question
    ("If the computer is on, switch it off. If the tv is on, do the same.",
     [("computer is on", "computer is off"), ("tv is on", "tv is off")]),
    ("Dishwasher open? Close it. Washing machine open? Same.",
     [("dishwasher is open", "dishwasher is closed"), ("washingmachine is open", "washingmachine is closed")]),
    # a jotted list of things and places
    ("towel -> closet, paper -> desk", [("towel not inside closet", "towel inside closet"),
                                        ("paper not on desk", "paper on desk")]),
])
def test_household_people_more(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "the towel is in the closet, the paper on the desk",  # two statements, the second with its verb left out
    "it'd be nice if it was off",  # 'it' points at nothing
    "Close the fridge. It has been open, so leave it.",  # the second sentence takes the order back
    "turn the tv off not now",  # a delay, not a thing turned down
])
def test_household_people_more_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("when green calls, their goods go to red not white", [("green is calling", "goods_green at red")]),
    ("if the black building asks for a pickup their goods should end up at blue",
     [("black is calling", "goods_black at blue")]),
    ("Could the driver take white's goods to purple once white calls?",
     [("white is calling", "goods_white at purple")]),
    ("you there? when purple calls, their stuff to red pls", [("purple is calling", "goods_purple at red")]),
    ("yellow calls? green gets the goods.", [("yellow is calling", "goods_yellow at green")]),
    ("orange has parcels to send to black whenever they call in", [("orange is calling", "goods_orange at black")]),
    ("When red calls I want red's goods at yellow", [("red is calling", "goods_red at yellow")]),
    ("it'd be great if blue's parcels ended up at white whenever blue calls",
     [("blue is calling", "goods_blue at white")]),
    ("When green calls, take its goods to red. When orange calls, take them there too.",
     [("green is calling", "goods_green at red"), ("orange is calling", "goods_orange at red")]),
    ("if purple's calling, get their goods to white. and if it's black, to green",
     [("purple is calling", "goods_purple at white"), ("black is calling", "goods_black at green")]),
    ("hope your day is going well, the roads have been awful. anyway if red calls their goods go to blue",
     [("red is calling", "goods_red at blue")]),
    ("Green calling = take to white. Blue calling = same.",
     [("green is calling", "goods_green at white"), ("blue is calling", "goods_blue at white")]),
    ("When yellow calls, take its goods to red. When black calls, do the same.",
     [("yellow is calling", "goods_yellow at red"), ("black is calling", "goods_black at red")]),
    ("purple needs a pickup? -> white", [("purple is calling", "goods_purple at white")]),
    ("mirror: when green calls take green's to blue, when blue calls take blue's to green",
     [("green is calling", "goods_green at blue"), ("blue is calling", "goods_blue at green")]),
])
def test_delivery_people_more(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "when orange calls take their goods to white and get a receipt",  # something this world cannot do
    "when blue calls take its goods to the building behind red",  # a place beside a building
    "when white calls, their goods go to red not yet",  # a delay
    "When red calls, take its goods to blue. When blue calls, do the same.",  # blue's goods to blue itself
])
def test_delivery_people_more_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    # a reviewer's misreads of this session's rules, each now read right
    # (the scene's place is the towel's condition alone, as with one order: session 21)
    ("There's a towel on the bed. Put it in the closet and switch off the radio.",
     [("towel on bed", "towel inside closet"), ("radio is on", "radio is off")]),
    ("Take the apple on the bed to the fridge and the mug to the sink.",
     [("apple on bed", "apple inside fridge"), ("mug not inside sink", "mug inside sink")]),
    ("put the plate on the sofa", [("plate not on sofa", "plate on sofa")]),
    # real words in a thing's place
    ("Close the fringe, please", [("fridge is open", "fridge is closed")]),
    ("Switch the computer on quick", [("computer is off", "computer is on")]),
])
def test_household_review_read(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "If the radio is on... no. Close the fridge.",  # the condition called off
    "If the tv is on, that's fine. Shut the closet.",
    "Close the closet. I was only kidding.",  # a remark that takes the order back
    "Switch on the radio. My request was cancelled.",
    "Rules we scrapped last month: close the fridge.",  # a label that takes back what follows
    "Note to self: turn off the tv.",
    "Example: switch the radio off.",
    "We agreed the radio goes off this evening.",  # the time is the order's
    "I asked you to close the fridge this afternoon.",
    "Put the mug in the sink and... no, just the plate.",
    "Remember the towel on the bed?",  # a question, not an order
    "Keep the apple in the fridge?",
    "Put the radio on mute",  # a setting this world has not
])
def test_household_review_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text", [
    "When green calls... no need.",
    "When orange calls take its goods to blue, and then when purple, to green.",  # "then": on from purple
    "Red and blue both call. When the other one calls, take its goods to white.",  # no contrast named
    "When red calls take its goods to black; when the other one calls take them to black too.",
    "when yellow calls their goods were going to blue, but now they go to green as well",
    "take its goods to the org office when red calls",  # "org" is a word, not orange
])
def test_delivery_review_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("My mug is probably somewhere on the desk. Put it in the dishwasher.",
     [("mug on desk", "mug inside dishwasher")]),
    ("The towel's lying on the sofa again, it drives me mad. Put it back.",
     [("towel on sofa", "towel inside closet")]),
    ("switch on the tee vee", [("tv is off", "tv is on")]),
    ("could you to put the mug inside of the cabinet", [("mug not inside cabinet", "mug inside cabinet")]),
])
def test_household_late_shapes(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text,want", [
    ("When green- sorry, when white calls, take its goods to black.", [("white is calling", "goods_white at black")]),
    ("when red calls comma take their goods to blue period", [("red is calling", "goods_red at blue")]),
    ("ngl if yellow hits u up just yeet their stuff to green", [("yellow is calling", "goods_yellow at green")]),
    ("Please bring, whenever orange calls, their goods to white.", [("orange is calling", "goods_orange at white")]),
])
def test_delivery_late_shapes(drive, text, want):
    assert pairs(drive, text) == want


def test_english_words_come_from_the_encoder_vocabulary():
    words = english()
    assert {"cold", "sync", "kitten", "could"} <= words
    assert not {"swich", "clok", "frdge", "micowave"} & words
