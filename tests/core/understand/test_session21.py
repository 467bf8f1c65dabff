"""Session 21: shapes of real messages around an order (the writer's day with its times and
counts, a count of the orders, who writes, dictated punctuation, an order called off) and a
scene's place kept for its one thing when a second order follows. The sentences are variations
written for these tests; each kind has neighbours that must stay refused."""

from __future__ import annotations

import pytest

from exrap_drive.errors import GroundingError
from tests.core.instruction_set import pairs


@pytest.mark.parametrize("world,text,want", [
    # a scene's place is the condition of its own thing's task, not of a second order's
    ("home", "The mug is on the desk. Put it in the sink and turn off the tv.",
     [("mug on desk", "mug inside sink"), ("tv is on", "tv is off")]),
    ("home", "The book's on the bed. Put it back, then close the closet.",
     [("book on bed", "book on bookshelf"), ("closet is open", "closet is closed")]),
    ("home", "There's a plate on the sofa. Pop it in the sink and shut the fridge please.",
     [("plate on sofa", "plate inside sink"), ("fridge is open", "fridge is closed")]),
    ("home", "The mug is on the desk. Put it in the microwave and turn it on.",
     [("mug on desk", "mug inside microwave"), ("microwave is off", "microwave is on")]),
    ("home", "Anyway the apple is on the bed. Put it in the fridge.", [("apple on bed", "apple inside fridge")]),
    ("home", "Oh, the towel is on the sofa. Put it back.", [("towel on sofa", "towel inside closet")]),
    # who is spoken to, after a word of courtesy
    ("home", "Please robot, the paper is on the bed. Bring it to the desk.", [("paper on bed", "paper on desk")]),
    ("home", "ok team, turn off the radio", [("radio is on", "radio is off")]),
    # the writer's day, with a time or a count that no order is near
    ("home", "Off to the gym, back around seven. Turn off the computer please.",
     [("computer is on", "computer is off")]),
    ("home", "running late, 15 mins. if the stove is on switch it off",
     [("stove is on", "stove is off")]),
    ("home", "We had 6 people over last night, what a mess. Put the plate in the dishwasher.",
     [("plate not inside dishwasher", "plate inside dishwasher")]),
    ("home", "Thanks for earlier! Close the closet.", [("closet is open", "closet is closed")]),
    ("home", "Turn off the tv. Back around nine.", [("tv is on", "tv is off")]),
    ("drive", "The van's heater was broken last week, three days in the cold. Anyway. When red calls, "
              "take its goods to blue.", [("red is calling", "goods_red at blue")]),
    ("drive", "We did 22 drops on Friday! When white calls, take their goods to black.",
     [("white is calling", "goods_white at black")]),
    ("drive", "can't talk, driving. when green calls take its stuff to orange",
     [("green is calling", "goods_green at orange")]),
    # a count of the orders before a colon
    ("drive", "Just two jobs today: when red calls, take its goods to blue. When green calls, take its goods to white.",
     [("red is calling", "goods_red at blue"), ("green is calling", "goods_green at white")]),
    ("home", "One thing for you: close the fridge.", [("fridge is open", "fridge is closed")]),
    ("drive", "One pickup to set up: when red calls, its goods go to yellow.",
     [("red is calling", "goods_red at yellow")]),
    # a call and its destination, a colon between
    ("drive", "Runs:\n- purple calls: to red\n- black calls: white",
     [("purple is calling", "goods_purple at red"), ("black is calling", "goods_black at white")]),
    # who writes
    ("home", "Hi, this is grandpa. Could you turn off the radio?", [("radio is on", "radio is off")]),
    ("home", "It's mum here. Put the towel back.", [("towel not inside closet", "towel inside closet")]),
    ("drive", "Hello, this is Ahmed from the green building. When we call, please take our boxes to purple.",
     [("green is calling", "goods_green at purple")]),
    ("drive", "We're the orange building. Whenever we ring, bring our stuff to black.",
     [("orange is calling", "goods_orange at black")]),
    ("drive", "We're the orange building. When red calls, take its goods to us.",
     [("red is calling", "goods_red at orange")]),
    # dictated punctuation, letters said one by one, 'n' for 'and'
    ("home", "hi robot comma please close the fridge full stop", [("fridge is open", "fridge is closed")]),
    ("home", "switch off the T V", [("tv is on", "tv is off")]),
    ("home", "paper off the bed n onto the desk", [("paper on bed", "paper on desk")]),
    ("home", "turn the radio off, its giving me a headache", [("radio is on", "radio is off")]),
    ("home", "Turn off the tv and close the closet while you're at it.",
     [("tv is on", "tv is off"), ("closet is open", "closet is closed")]),
    # someone else's reason, said in passing
    ("drive", "whenever black calls take their stuff to red dunno why but the boss said so",
     [("black is calling", "goods_black at red")]),
    # 'ensure that' over a condition and a passive
    ("drive", "Please ensure that, upon a call from white, white's parcels are taken to green.",
     [("white is calling", "goods_white at green")]),
    # an order called off, and what is said in its place
    ("home", "Put the book on the desk. Never mind, put the apple in the fridge.",
     [("apple not inside fridge", "apple inside fridge")]),
    ("home", "Open the cabinet... forget it, turn on the radio.", [("radio is off", "radio is on")]),
    ("home", "When the radio is... oh never mind. Close the closet.", [("closet is open", "closet is closed")]),
    # a call and the order after it, with no comma, or 'you' between; the destination as 'the drop'
    ("drive", "green calls take greens stuff to white", [("green is calling", "goods_green at white")]),
    ("drive", "purple rings you bring its boxes to black", [("purple is calling", "goods_purple at black")]),
    ("drive", "white calls, orange is the drop", [("white is calling", "goods_white at orange")]),
    ("drive", "when black calls take its goods too yellow", [("black is calling", "goods_black at yellow")]),
    # one more caller, 'likewise'; a call said as 'calls from X mean'
    ("drive", "Red's goods go to blue whenever red calls; green's likewise.",
     [("red is calling", "goods_red at blue"), ("green is calling", "goods_green at blue")]),
    ("drive", "Please note: calls from yellow mean its parcels go to purple.",
     [("yellow is calling", "goods_yellow at purple")]),
    ("drive", "When red calls, goods to green. When green calls, goods to red. Don't get them mixed up.",
     [("red is calling", "goods_red at green"), ("green is calling", "goods_green at red")]),
    ("drive", "Routes for tonight:\n- red calls: to white\n- white calls: to red",
     [("red is calling", "goods_red at white"), ("white is calling", "goods_white at red")]),
    # the writer's day: a clock time, a story with its own 'till', a remark with a dummy 'it'
    ("home", "It's 11pm and I'm wiped. Turn off the radio please.", [("radio is on", "radio is off")]),
    ("home", "Long shift, we worked till 9 and the bus was late. Could you close the fridge?",
     [("fridge is open", "fridge is closed")]),
    ("home", "Had 4 guests round, it's a tip in here. Put the plate in the sink.",
     [("plate not inside sink", "plate inside sink")]),
    ("drive", "Morning all! When blue calls, take its goods to yellow.", [("blue is calling", "goods_blue at yellow")]),
    ("drive", "Hi, office here. Busy day, 5 runs so far. When red calls take its goods to green.",
     [("red is calling", "goods_red at green")]),
    # what someone keeps doing, between the scene and the order
    ("home", "The book is on the sofa again. The kids keep moving it. Put it back.",
     [("book on sofa", "book on bookshelf")]),
    # a correction that puts it back somewhere
    ("home", "Put the mug in the sink. No wait, put it back in the cabinet.",
     [("mug not inside cabinet", "mug inside cabinet")]),
    # a jotted note: the thing, where it is, and where it goes
    ("home", "towel on the bed - closet please", [("towel on bed", "towel inside closet")]),
    ("home", "book on the sofa, back on the shelf thx", [("book on sofa", "book on bookshelf")]),
    ("home", "the plate, dishwasher please", [("plate not inside dishwasher", "plate inside dishwasher")]),
    ("home", "Any apples you find on the desk, fridge please.", [("apple on desk", "apple inside fridge")]),
    # a sentence that only names the thing, then 'it'; a place alone after a scene
    ("home", "The remote. It's on the sofa again. Put it back.",
     [("remotecontrol on sofa", "remotecontrol on coffeetable")]),
    ("home", "so the radio. turn it off please", [("radio is on", "radio is off")]),
    ("home", "The towel is on the bed. Closet please.", [("towel on bed", "towel inside closet")]),
    ("home", "Quick one. Turn off the computer.", [("computer is on", "computer is off")]),
    # what the writer will do with the thing themself, after the order
    ("home", "Turn on the radio. I want to listen to it tonight.", [("radio is off", "radio is on")]),
    ("home", "Put the towel in the washing machine. I'll run it in the morning.",
     [("towel not inside washingmachine", "towel inside washingmachine")]),
    # ... and what must still read: a count that matches, a building that writes, a heading of priority
    ("home", "Two things: close the fridge and turn off the tv.",
     [("fridge is open", "fridge is closed"), ("tv is on", "tv is off")]),
    ("drive", "This is the white building. When we call, take our goods to green.",
     [("white is calling", "goods_white at green")]),
    ("drive", "Hi, Omar from the purple shop here. When we call, take our parcels to red.",
     [("purple is calling", "goods_purple at red")]),
    ("home", "No rush: put the book back.", [("book not on bookshelf", "book on bookshelf")]),
    ("home", "Not urgent: turn off the computer.", [("computer is on", "computer is off")]),
])
def test_session21_reads(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("world,text", [
    # a time the order could wait for, or a bare time, stays refused
    ("home", "Back by six. Then turn off the tv."),
    ("home", "Tonight. Turn off the tv."),
    ("home", "In 20 mins. Turn off the tv."),
    ("home", "Wait 20 mins. Turn off the tv."),
    ("home", "Give it an hour. Then close the fridge."),
    ("drive", "Two jobs, both after six: when red calls, take its goods to blue."),
    ("drive", "One thing only: when red calls, take its goods to blue."),
    # a call line whose destination is no one building
    ("drive", "red calls: to the moon"),
    ("drive", "red calls: to blue or green"),
    # who writes, naming two buildings
    ("drive", "This is red and blue. When we call take our goods to green."),
    # 'never mind' after two orders: which one goes?
    ("home", "Turn off the tv and close the fridge. Never mind, open the cabinet."),
    ("home", "Turn off the tv. Oh never mind."),
    # a note that lists things, or a place that is where the thing already is
    ("home", "the mug, the sink, the book"),
    ("home", "mug on the desk, desk please"),
    ("home", "the mug is on the desk, the plate in the sink"),
    # a story of a time with a thing of the world in it
    ("home", "The tv was on till 6. Turn it off."),
    # a place alone after an order, not a scene; the writer's plan with the order's own verb
    ("home", "Put the mug in the sink. Cabinet."),
    ("home", "Close the fridge. I'll open it later."),
    ("home", "Put the mug in the sink. I'll do it later."),
    # a bare name before a sentence that is not about it
    ("home", "The book. Put the mug in the sink."),
    # hunt 21 (a black-box tester at 3847882): a building shut or not answering, a fire
    ("drive", "If white is closed, when black calls take their goods to red."),
    ("drive", "If yellow isn't answering, when orange calls take its stuff to blue."),
    ("drive", "When red calls take their goods to blue, as blue is shut today."),
    ("home", "If the microwave is on fire, open the fridge."),
    # ... a surname or a team that is a colour is no building that writes
    ("drive", "This is Pete Green. When we call, take our boxes to red."),
    ("drive", "Hi, this is Ann Black. When red calls, bring their goods to us."),
    ("drive", "This is the orange team. When we call, take our stuff to white."),
    # ... a time or a condition as a label before a colon
    ("home", "7pm: turn off the radio"),
    ("home", "By 8: put the mug in the sink"),
    ("home", "Every night: close the closet"),
    ("home", "If time: open the dishwasher."),
    # ... a count of orders that the orders do not match
    ("home", "Three jobs: close the fridge."),
    ("home", "Two things: put the book on the desk, turn off the tv, open the closet."),
    ("drive", "Two pickups today: when red calls, take its goods to blue."),
    # ... orders for someone else beside the robot's
    ("home", "Kids, close the fridge. Robot, turn off the tv."),
    ("home", "Robot: open the cabinet. Dad: turn off the radio."),
    # ... how the writer likes things, which asks for nothing
    ("home", "I always fall asleep with the tv on."),
    ("home", "We usually eat with the radio on."),
    ("home", "Can't work with the radio on. Put the mug in the sink."),
    # ... two callers at once
    ("drive", "When blue and white both call, take their goods to red."),
    # 'ensure that' over a passive that is negated
    ("drive", "Make sure that when red calls, its goods are not taken to blue."),
])
def test_session21_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


@pytest.mark.parametrize("world,text,cause", [
    ("home", "Put the apple on the table.", "'on the table' names no one place"),
    ("home", "Turn off the tv and close the fridge. Never mind, open the cabinet.", "after several orders"),
])
def test_session21_refusals_name_the_cause(request, world, text, cause):
    with pytest.raises(GroundingError) as err:
        request.getfixturevalue(world).parse(text)
    assert cause in str(err.value)
