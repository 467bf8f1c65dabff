"""Shapes of everyday messages read since the held38 and held39 sets were written (session 16):
each rule with cases it must read and cases it must still refuse. Every sentence here is made up
for the test; none is from a sentence set."""

from __future__ import annotations

import pytest

from tests.core.instruction_set import pairs


@pytest.mark.parametrize("text,want", [
    # a statement about one thing, a comma, then an order on it: the statement only sets the scene
    ("the mug has been sitting around all afternoon, put it in the sink",
     [("mug not inside sink", "mug inside sink")]),
    ("the book is on the desk again, can you put it on the shelf", [("book on desk", "book on bookshelf")]),
    # said in passing
    ("The apple is on the bed for whatever reason, put it back please", [("apple on bed", "apple on kitchentable")]),
    ("any towels on the bed, chuck them in the washing machine", [("towel on bed", "towel inside washingmachine")]),
    # taken out, then put somewhere: the place it is taken from is where it is found
    ("The book's in the microwave. Take it out and put it on the desk.", [("book inside microwave", "book on desk")]),
    ("Open the stove, take the plate out and put it in the sink.",
     [("stove is closed", "stove is open"), ("plate inside stove", "plate inside sink")]),
    # two things, each its own state
    ("switch the radio off and the computer on",
     [("radio is on", "radio is off"), ("computer is off", "computer is on")]),
    ("turn the alarm clock on and the tv off please",
     [("alarmclock is off", "alarmclock is on"), ("tv is on", "tv is off")]),
    # after the order, what the writer will do or how things are
    ("Close the closet, I'll sort the rest out later.", [("closet is open", "closet is closed")]),
    ("turn the tv off, it's far too loud in here", [("tv is on", "tv is off")]),
    ("turn the computer off, I'm going to bed", [("computer is on", "computer is off")]),
    # polite wrappers and openers
    ("I'd appreciate if you could close the cabinet", [("cabinet is open", "cabinet is closed")]),
    ("Be an angel and put the towel away.", [("towel not inside closet", "towel inside closet")]),
    ("No hurry, but could you shut the fridge?", [("fridge is open", "fridge is closed")]),
    ("if you could put the paper on the desk that would be brilliant", [("paper not on desk", "paper on desk")]),
    # notes and lists
    ("Stuff to do:\n1) radio off\n2) plate in the cabinet",
     [("radio is on", "radio is off"), ("plate not inside cabinet", "plate inside cabinet")]),
    ("closet: close", [("closet is open", "closet is closed")]),
    ("condition: tv on. action: radio off", [("tv is on", "radio is off")]),
    ("dishwasher shut asap. Thanks!", [("dishwasher is open", "dishwasher is closed")]),
    # the answer to one's own question
    ("Where's my phone? Ah, on the sofa. Put it on the desk.", [("cellphone on sofa", "cellphone on desk")]),
    # a value said once, left out after 'isn't'
    ("when the radio is on, make sure the computer isn't", [("radio is on", "computer is off")]),
    ("put the plate in the dishwasher and do the same with the mug",
     [("plate not inside dishwasher", "plate inside dishwasher"),
      ("mug not inside dishwasher", "mug inside dishwasher")]),
    ("make the tv out", [("tv is on", "tv is off")]),
])
def test_household_messages(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "Put the lamp light on the desk.",  # no lamp
    "Put the plate rack in the cabinet.",  # a plate rack is no plate
    "Put the book light back on the bookshelf.",
    "close the fridge. Later.",  # a delay, not a goodbye
    "if the radio is on, turn the tv off and the stove on",  # (one condition over two states: refused as before)
    "close the fridge, I will open it again later, not now",
    "The tv is on. Close the fridge and then turn it on.",
])
def test_household_messages_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    # a correction in the next sentence: the condition, or the destination, said again
    ("When green calls, take the goods to red. Sorry, I meant when orange calls.",
     [("orange is calling", "goods_orange at red")]),
    ("Take black's goods to red when black calls. Oops, meant deliver to white.",
     [("black is calling", "goods_black at white")]),
    # a restart after a pause
    ("when blue... when blue calls, take their goods to black", [("blue is calling", "goods_blue at black")]),
    # a statement of a call, then an order on its goods
    ("Green is calling right now! Take their goods to purple.", [("green is calling", "goods_green at purple")]),
    # a statement of calls, with the time of the statement, then 'when it does'
    ("Orange has been calling all afternoon. Whenever it does, take its goods to red.",
     [("orange is calling", "goods_orange at red")]),
    ("white's been ringing a lot lately - whenever they do, their stuff goes to black",
     [("white is calling", "goods_white at black")]),
    # a visit, then the goods: where they are picked up
    ("head over to purple when they call and drop their goods off at white",
     [("purple is calling", "goods_purple at white")]),
    ("Could you pop by orange when they ring and take their stuff to green?",
     [("orange is calling", "goods_orange at green")]),
    # jotted
    ("Black->Green on call", [("black is calling", "goods_black at green")]),
    ("Tonight's jobs:\n1. red calls -> white\n2. blue calls -> black",
     [("red is calling", "goods_red at white"), ("blue is calling", "goods_blue at black")]),
    ("Update, when purple calls take its goods to red", [("purple is calling", "goods_purple at red")]),
    # ellipses of a new condition
    ("If blue calls, take its goods to white. If red calls, same place.",
     [("blue is calling", "goods_blue at white"), ("red is calling", "goods_red at white")]),
    ("when orange calls take their stuff to black. also when green calls",
     [("orange is calling", "goods_orange at black"), ("green is calling", "goods_green at black")]),
    ("Purple's stuff, when purple calls, is bound for yellow.", [("purple is calling", "goods_purple at yellow")]),
    # remarks
    ("Rough shift. When red calls take the goods to blue. That's it. Off to bed.",
     [("red is calling", "goods_red at blue")]),
    ("Roads are icy so drive safe. If yellow calls, their goods go to white.",
     [("yellow is calling", "goods_yellow at white")]),
    ("Just two stops today, green and black. When green calls, take its goods to black; when the other one calls, "
     "take theirs to green.",
     [("green is calling", "goods_green at black"), ("black is calling", "goods_black at green")]),
    ("Dear sir, whenever white is calling, please take their goods to red. Thank you sir.",
     [("white is calling", "goods_white at red")]),
])
def test_delivery_messages(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "Green and white might both call. When it does, take its goods to red.",  # 'it': which one?
    "When red calls, take its goods to blue. Sorry, I meant when blue calls.",  # to itself
    "Take the mug to the sink. Sorry, I meant bring the plate to the sink.",  # (a new order, not a destination)
    "when red calls, go to green and take its goods to blue",  # green's goods, red's call
    "Blue is calling. Take red's goods to green.",  # not the caller's goods
    "when pink calls take the goods to white",
    "when blue calls take its goods to the teal one",
])
def test_delivery_messages_refused(drive, text):
    assert pairs(drive, text) is None
