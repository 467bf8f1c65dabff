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
    # where the thing is, said after the order
    ("Could the towel go back where it belongs? It's been lying on the bed all day.",
     [("towel on bed", "towel inside closet")]),
    ("Put the book back. It is on the sofa again.", [("book on sofa", "book on bookshelf")]),
    ("I dropped my phone on the bed, could it go on the desk?", [("cellphone on bed", "cellphone on desk")]),
    ("the plate's been on the desk since yesterday, put it in the sink", [("plate on desk", "plate inside sink")]),
    # 'there': the one place the scene names
    ("The plate lives in the cabinet. Put it there.", [("plate not inside cabinet", "plate inside cabinet")]),
    # what someone did, with 'has'
    ("Shut the closet please. Someone's left it open again.", [("closet is open", "closet is closed")]),
    ("The paper is in the microwave for some reason. Fish it out and put it on the desk.",
     [("paper inside microwave", "paper on desk")]),
    ("Keep the mug where it is, but the plate needs to go in the sink.",
     [("plate not inside sink", "plate inside sink")]),
    ("It would be much appreciated if the towel could be returned to the closet.",
     [("towel not inside closet", "towel inside closet")]),
    ("For the hundredth time, the book belongs on the shelf. Put it there.",
     [("book not on bookshelf", "book on bookshelf")]),
    ("Mug: dishwasher. Remote: coffee table.",
     [("mug not inside dishwasher", "mug inside dishwasher"),
      ("remotecontrol not on coffeetable", "remotecontrol on coffeetable")]),
    ("leave the phone on the kitchen cable", [("cellphone not on kitchentable", "cellphone on kitchentable")]),
    ("just put the plate in the zinc", [("plate not inside sink", "plate inside sink")]),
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
    ("Delivery rules: if white calls, green. If green calls, white.",
     [("white is calling", "goods_white at green"), ("green is calling", "goods_green at white")]),
    ("Purple rings a lot these days. Next time it does, take its goods to black.",
     [("purple is calling", "goods_purple at black")]),
    ("Orange and white are both on the rota today. If orange calls, its goods go to red; if the other one calls, "
     "take its goods to blue.",
     [("orange is calling", "goods_orange at red"), ("white is calling", "goods_white at blue")]),
    ("if black calls could you take their stuff to green? they're always so nice",
     [("black is calling", "goods_black at green")]),
    ("When yellow calls, take their goods to red, I mean, purple.", [("yellow is calling", "goods_yellow at purple")]),
    ("Calls from orange: deliver to white.", [("orange is calling", "goods_orange at white")]),
    ("Upon receipt of a call from the red building, ship its goods to the black building.",
     [("red is calling", "goods_red at black")]),
    ("when green calls, green stuff to blue", [("green is calling", "goods_green at blue")]),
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


# The review of these rules: each misread it found is now refused (or read right), and kept here.
@pytest.mark.parametrize("text", [
    "When the tv is on, turn the radio off. Sorry, I meant when the computer is on too.",
    "don't turn the computer on and the tv off",
    "stop turning the computer on and the tv off",
    "Put the mug in the sink. I've changed my mind.",
    "Put the mug in the sink. I'll do it myself.",
    "Put the mug in the sink. I'll confirm later.",
    "put the mug in the sink, I'll confirm later",
    "Turn the tv off, I'm going to watch it",
    "1) mug back 2) alarm off",
    "1) xyzzy 2) alarm off",
    "when the tv is on, turn the radio off. also when the computer is on",
    "make the radio out to be broken",
    "the tv is on and make sure the computer isn't",
    "Ignore this list:\n- tv off\n- fridge shut",
    "Old list: tv off, fridge shut",
])
def test_household_review_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text", [
    "When purple calls, take the goods to yellow. Sorry, I meant when white calls too.",
    "When purple calls, take the goods to yellow. Sorry, I meant deliver to black too.",
    "When purple calls, take the goods to yellow. Sorry, I meant go to black first.",
    "When purple calls, take the goods to yellow. Sorry, I meant when white stops calling.",
    "When purple calls, take the goods to yellow. Sorry, I meant deliver to black on Mondays.",
    "Purple might not call later. If it does, take its goods to black.",
    "Purple hasn't called today. Whenever it does, take its goods to black.",
    "yellow hasn't been calling - whenever they do, their goods go to green",
    "go to green when they call and drop red's goods at purple",
    "go to green when red and green call and drop their goods at purple",
    "When red calls, take the goods to blue. I'll handle it.",
    "When red calls, take the goods to blue, it's blue's day off.",
    "If blue calls, take its goods to white. If green calls, take its goods to black. If red calls, same place as "
    "blue.",
    "When purple calls, red's load goes to yellow.",
    "Only red and yellow today. When red calls take its goods to yellow; when green calls take theirs to blue.",
    # (held40's two misreads, fixed after it was scored: made-up sentences of their shapes)
    "Green and black both ring all day. When it rings, take its goods to white.",
    "When orange calls, refuel the van and then take their goods to red.",
    "when white calls, clean the goods and take them to black",
])
def test_delivery_review_refused(drive, text):
    assert pairs(drive, text) is None
