"""Session 20's hunts: silent misreads two black-box testers found (1,348 probes at 77cd054 and 732
at ca74ef1, without reading the code), and shapes found beside them. Each is now refused, or read as a careful
reader would; the neighbours that must keep reading are pinned too."""

from __future__ import annotations

import pytest

from exrap_drive.errors import GroundingError
from tests.core.instruction_set import pairs


@pytest.mark.parametrize("world,text", [
    # a chore no skill does, beside a place, is no order to put the thing there
    ("home", "Wash the mug on the desk."),
    ("home", "The mug on the desk needs washing."),
    ("home", "The towel on the bed needs ironing."),
    ("home", "the plate in the sink should be rinsed"),
    ("home", "Dry the towel on the bed."),
    ("home", "Take the mug to the sink and wash it."),
    ("home", "Close the fridge and then vacuum."),
    # a thing said twice with two places after 'away': where it is, or where it goes?
    ("home", "put the mug on the desk away and the book on the bed"),
    # what the robot can do is no condition
    ("home", "Turn off the tv once you, then close the fridge"),
    # a bare name after a correction that contradicts it
    ("home", "Put the book on the bed. No wait, on the desk. The bed."),
    ("drive", "When red calls take their goods to purple. No, green. Purple."),
    # a second building beside the destination, with no word of correction
    ("drive", "When red calls, take its goods to blue, the green one"),
    ("drive", "When orange calls, bring their stuff to white, the yellow building."),
    ("drive", "When red calls, take its goods to blue (the white one)"),
    ("drive", "When red, the orange one, calls, take its goods to blue"),
    ("drive", "When red calls, take its goods to the blue one, the green one"),
    # a person named by a colour is no building
    ("drive", "When Mrs White calls, take her parcel to yellow"),
    ("drive", "If old man Black rings, bring his boxes to green."),
    # what was done, or should have been, is no order
    ("home", "If the tv was on, you should have turned it off"),
    ("home", "I wish you had closed the fridge"),
    ("home", "Mum says you put the mug in the sink"),
    ("home", "Dad reckons you left the closet open."),
    ("home", "You put the book on the sofa yesterday"),
    ("drive", "If red called, you should have taken its goods to blue"),
    ("drive", "Red's goods went to blue when it called"),
    ("drive", "Yesterday green's parcels were taken to black."),
    # one of several, where this world has one
    ("home", "Put the bigger mug in the sink"),
    ("home", "Put another plate in the cabinet"),
    ("home", "put the last apple in the fridge"),
    ("home", "Move the left book onto the desk."),
    # another thing of the same word
    ("home", "Put the license plate in the closet"),
    ("home", "Put the toilet paper in the cabinet"),
    ("home", "Put the apple watch on the desk"),
    ("home", "Put the mug lid in the sink"),
    # an order no skill does after the delivery, or a route
    ("drive", "When red calls, take its goods to blue and honk"),
    ("drive", "When red calls, take its goods to blue, then park"),
    ("drive", "When yellow calls, deliver its goods to green and bring back the empty crates"),
    ("drive", "When red calls, take its goods to blue via green"),
    ("drive", "When white calls, take their load to black, going through orange."),
    # 'it' after two things put in two places, the second said without its verb
    ("home", "Put the mug on the desk and the plate in the sink, then put it in the cabinet"),
    ("home", "Put the book on the desk and the paper on the bed, then put it on the shelf."),
    # an otherwise branch said as 'if it's already ...'
    ("home", "Turn off the tv, and if it's already off, turn off the radio"),
    ("home", "Close the fridge. If it is already shut, open the closet."),
    # where a thing came from is not known
    ("home", "Put the plate back where it came from"),
    # 'on it' after a thing and its place: the thing, or the place?
    ("home", "If the book is on the desk put the paper on it"),
    # half a condition
    ("drive", "If red is calling and blue is not, take red's goods to blue"),
    ("drive", "When both red and green call, take their goods to blue"),
    # how a thing lies
    ("home", "Turn the radio on its side"),
    # a part set apart from the condition ('either way'), and 'it' in a condition over several things
    ("home", "If the radio is on, close the fridge, and turn off the stove either way."),
    ("home", "When the tv is on, open the cabinet and, regardless, shut the closet."),
    ("home", "Put the mug in the sink if it's on the desk, and put the plate in the cabinet."),
    # someone's wish the robot is told to set aside
    ("home", "Ignore my daughter's request to turn on the tv. Close the fridge."),
    ("home", "Don't listen to Sam, who wants the fridge closed."),
    ("home", "Disregard dad's note about the radio, and put the book away."),
    # colours of no building: joined by a hyphen, or in a name
    ("drive", "When the red-and-white building calls, take its goods to blue."),
    ("drive", "When purple calls, take its goods to blue-green."),
    ("drive", "If the off-white place rings, bring their stuff to black."),
    ("drive", "When red calls, take its goods to the green grocer."),
    # a call that takes the pickup back, a job not needed, a hedge
    ("drive", "When red calls to cancel, take its goods to blue."),
    ("drive", "When white rings asking us not to come, take their goods to green."),
    ("home", "Putting the mug in the sink won't be needed."),
    ("home", "Turn the tv off or something."),
    ("drive", "When red calls, take its goods to blue or whatever."),
    # the other branch said as 'if it isn't'
    ("home", "If the tv is on, turn on the radio; if it's not, close the fridge."),
    ("home", "Open the closet if the radio is off, and if it isn't, shut the cabinet."),
    # what belongs to a building is not the building
    ("drive", "When green calls, take its goods to red's destination."),
    ("drive", "When green calls, take its goods to red's customer."),
    # the writer's own doing after 'and' is no second thing for the order
    ("home", "Please put the mug in the dishwasher and I'll wash the plate."),
    ("home", "Stick the book on the shelf and we can sort the paper later."),
    # the rest of a list, unsaid
    ("home", "Turn off the tv and everything else"),
    ("home", "Close the fridge, the closet etc"),
])
def test_hunt20_misreads_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


@pytest.mark.parametrize("world,text,want", [
    # a place beside the thing, when its own place is where it goes, is where it is
    ("home", "Put away the mug on the desk.", [("mug on desk", "mug inside cabinet")]),
    ("home", "Put the mug on the desk away.", [("mug on desk", "mug inside cabinet")]),
    ("home", "put the book on the bed back please", [("book on bed", "book on bookshelf")]),
    ("home", "Return the book on the bed.", [("book on bed", "book on bookshelf")]),
    ("home", "The mug on the desk needs putting away.", [("mug on desk", "mug inside cabinet")]),
    # ... but not when 'away' is another thing's
    ("home", "Put the remote away, and the apple in the fridge.",
     [("remotecontrol not on coffeetable", "remotecontrol on coffeetable"),
      ("apple not inside fridge", "apple inside fridge")]),
    ("home", "Put the book back on the desk.", [("book not on desk", "book on desk")]),
    ("home", "Take the apple on the bed to the fridge and the mug to the sink.",
     [("apple on bed", "apple inside fridge"), ("mug not inside sink", "mug inside sink")]),
    # a courtesy of when is no condition
    ("home", "Turn off the tv once you can, please then close the fridge",
     [("tv is on", "tv is off"), ("fridge is open", "fridge is closed")]),
    ("home", "Turn off the tv as soon as you can, then close the fridge",
     [("tv is on", "tv is off"), ("fridge is open", "fridge is closed")]),
    ("home", "Close the fridge once you can.", [("fridge is open", "fridge is closed")]),
    # a name said again after a correction keeps it
    ("home", "Put the book on the bed. No wait, on the desk. Desk.", [("book not on desk", "book on desk")]),
    ("drive", "When red calls take their goods to, uh, purple. Purple, yeah.",
     [("red is calling", "goods_red at purple")]),
    # corrections with an article, 'or better', and 'I mean' after what it puts in
    ("drive", "When red calls, take its goods to blue, I mean the green one",
     [("red is calling", "goods_red at green")]),
    ("drive", "When red calls, take its goods to blue, or better, green", [("red is calling", "goods_red at green")]),
    ("drive", "When red calls, take its goods to blue, sorry, the green one",
     [("red is calling", "goods_red at green")]),
    ("drive", "When red calls, take its goods to blue, I meant the green building",
     [("red is calling", "goods_red at green")]),
    ("home", "Close the fridge, the closet I mean", [("closet is open", "closet is closed")]),
    ("home", "Turn on the radio, I mean the tv", [("tv is off", "tv is on")]),
    # lists keep reading
    ("home", "Close the closet, the fridge, and the dishwasher.",
     [("closet is open", "closet is closed"), ("fridge is open", "fridge is closed"),
      ("dishwasher is open", "dishwasher is closed")]),
    ("drive", "When red calls, take its goods to blue, the one by the river",
     [("red is calling", "goods_red at blue")]),
    ("drive", "When white calls, take their goods to yellow", [("white is calling", "goods_white at yellow")]),
    # the same condition said for one more thing: one task, its goals joined
    ("home", "When the tv is on, close the fridge; same with the cabinet.",
     [("tv is on", "fridge is closed and cabinet is closed")]),
    ("home", "When the radio is on, put the mug in the sink and the plate too.",
     [("radio is on", "mug inside sink and plate inside sink")]),
    # the orders in the order they were said
    ("home", "Take the book from the bed to the desk and turn on the tv",
     [("book on bed", "book on desk"), ("tv is off", "tv is on")]),
    ("home", "Move the towel from the bed to the closet, then shut it",
     [("towel on bed", "towel inside closet"), ("closet is open", "closet is closed")]),
    # harmless words after a delivery keep it
    ("drive", "When green calls, take its goods to red, then come back.", [("green is calling", "goods_green at red")]),
    ("drive", "When red calls, go to red, collect the goods and take them to blue",
     [("red is calling", "goods_red at blue")]),
    # a modal of the future, and an ordinary thing
    ("drive", "When red calls, you would have to take its goods to blue", [("red is calling", "goods_red at blue")]),
    ("home", "Put the dinner plate in the cabinet", [("plate not inside cabinet", "plate inside cabinet")]),
    ("home", "Close the microwave door", [("microwave is open", "microwave is closed")]),
    ("home", "put the phone charger on the desk", None),
    ("home", "The plate in the sink, put it in the cabinet", [("plate inside sink", "plate inside cabinet")]),
    ("home", "If the radio is on, close the fridge. Turn off the stove either way.",
     [("radio is on", "fridge is closed"), ("stove is on", "stove is off")]),
    ("home", "Put the mug in the sink if it's on the desk.", [("mug on desk", "mug inside sink")]),
    ("home", "Ignore the tv, close the fridge.", [("fridge is open", "fridge is closed")]),
    ("drive", "When red and white call, take their goods to blue.",
     [("red is calling", "goods_red at blue"), ("white is calling", "goods_white at blue")]),
    ("drive", "Drop off blue's goods at the black building whenever blue rings.",
     [("blue is calling", "goods_blue at black")]),
    ("drive", "red/blue/green calls -> goods to white",
     [("red is calling", "goods_red at white"), ("blue is calling", "goods_blue at white"),
      ("green is calling", "goods_green at white")]),
    # the writer's own plans after the order leave it as it is
    ("home", "Put the apple in the fridge. I'll sort the rest tomorrow.",
     [("apple not inside fridge", "apple inside fridge")]),
    ("home", "Close the fridge. I'll be back later.", [("fridge is open", "fridge is closed")]),
    ("home", "Close the fridge. I'll do it tomorrow.", None),
    ("drive", "When green calls, take its goods to the red customer.", [("green is calling", "goods_green at red")]),
    ("drive", "When green calls, take its goods to red's depot.", [("green is calling", "goods_green at red")]),
    ("home", "If the dishwasher is open, put the plate in it", [("dishwasher is open", "plate inside dishwasher")]),
    ("home", "Close the fridge if it's already open", [("fridge is open", "fridge is closed")]),
    ("home", "Put the plate back where it belongs", [("plate not inside cabinet", "plate inside cabinet")]),
    ("home", "Put the book on the top of the bookshelf", [("book not on bookshelf", "book on bookshelf")]),
])
def test_hunt20_neighbours_read(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("world,text,cause", [
    ("home", "Wash the mug on the desk.", "no skill here does"),
    ("home", "Put the bigger mug in the sink", "picks one of several"),
    ("home", "Put the toilet paper in the cabinet", "is not the paper"),
    ("drive", "When red calls, take its goods to blue via green", "route"),
    ("drive", "When Mrs White calls, take her parcel to yellow", "a person named by a colour"),
    ("drive", "When red calls, take its goods to blue, the green one", "beside the destination"),
])
def test_hunt20_refusals_name_the_cause(request, world, text, cause):
    with pytest.raises(GroundingError) as err:
        request.getfixturevalue(world).parse(text)
    assert cause in str(err.value)
