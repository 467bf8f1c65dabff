"""Session 23: words people use for things and calls (regional names, slang, misspellings that tie
two words, 'close the TV'), the order of steps ('after that', 'before you ...', 'after you've ...'),
a pickup in one sentence and its drop in the next, 'them' after a scene of several things, 'in it'
after an order on a place, where each thing is in a scene of two statements, corrections said in
passing ('or, better,', 'err', 'I meant', 'no, just the radio'), and the refusals a black-box hunt
asked for (a call made to a building, an unknown colour in a list of callers, a building's own goods
while it is idle, 'its' after two callers, 'both' of a thing there is one of, an 'it' that could be
either of two). The sentences are variations written for these tests;
each kind has neighbours that must stay refused or read as before."""

from __future__ import annotations

import pytest

from exrap_drive.errors import GroundingError
from tests.core.instruction_set import pairs


@pytest.mark.parametrize("world,text,want", [
    # words people use for the things of the house
    ("home", "Turn the gogglebox off, would you.", [("tv is on", "tv is off")]),
    ("home", "Pop the Granny Smith on the kitchen table.", [("apple not on kitchentable", "apple on kitchentable")]),
    ("home", "switch on my lappy please", [("computer is off", "computer is on")]),
    ("home", "Hang the towel in the almirah.", [("towel not inside closet", "towel inside closet")]),
    ("home", "Put the cuppa in the sink.", [("mug not inside sink", "mug inside sink")]),
    ("home", "Leave the phone on the study table.", [("cellphone not on desk", "cellphone on desk")]),
    ("home", "Put the remote on the centre table.", [("remotecontrol not on coffeetable",
                                                      "remotecontrol on coffeetable")]),
    ("home", "Open the nuker.", [("microwave is closed", "microwave is open")]),
    ("home", "Please put off the computer.", [("computer is on", "computer is off")]),
    ("home", "Please close the radio, it is very loud.", [("radio is on", "radio is off")]),  # a learner's 'close'
    # misspellings, a tie going to the word of the world
    ("home", "shut the cubbard", [("cabinet is open", "cabinet is closed")]),
    ("home", "moove the book to the desk", [("book not on desk", "book on desk")]),
    ("home", "put the apple in the fridj", [("apple not inside fridge", "apple inside fridge")]),
    ("drive", "when bleck calls take its goods to red", [("black is calling", "goods_black at red")]),
    # calls said in other words, and goods
    ("drive", "When the green shop lights up, take its goods to orange.", [("green is calling",
                                                                           "goods_green at orange")]),
    ("drive", "If the purple one's light comes on, haul its stuff to red.", [("purple is calling",
                                                                            "goods_purple at red")]),
    ("drive", "When yellow texts, bring yellow's boxes to blue.", [("yellow is calling", "goods_yellow at blue")]),
    ("drive", "Orange's lot on the phone? Take their parcels to black.", [("orange is calling",
                                                                          "goods_orange at black")]),
    ("drive", "When white calls, bring white's lot over to green.", [("white is calling", "goods_white at green")]),
    ("drive", "Whenever the red shop has something to send, it goes to yellow.", [("red is calling",
                                                                                  "goods_red at yellow")]),
    ("drive", "if green calls for a pickup the parcels go to white", [("green is calling", "goods_green at white")]),
    ("drive", "When blue beeps, its pallets go to orange.", [("blue is calling", "goods_blue at orange")]),
    ("drive", "whenever orange calls can its parcels go to purple", [("orange is calling", "goods_orange at purple")]),
    ("drive", "Ensure that any parcels from green are taken to white whenever green calls.",
     [("green is calling", "goods_green at white")]),
    ("drive", "Boss says whenever black buzzes, its boxes go over to yellow.", [("black is calling",
                                                                                "goods_black at yellow")]),
    ("drive", "right here's the deal, every time red pings us with a pickup, whatever they've got goes to blue",
     [("red is calling", "goods_red at blue")]),
    ("drive", "Purple's buzzing, run its goods to green.", [("purple is calling", "goods_purple at green")]),
    # the order of steps
    ("home", "Open the closet. After that, put the towel in it.", [("closet is closed", "closet is open"),
                                                                   ("towel not inside closet", "towel inside closet")]),
    ("home", "Switch on the tv. Lastly, close the fridge.", [("tv is off", "tv is on"), ("fridge is open",
                                                                                        "fridge is closed")]),
    ("home", "Shut the microwave before you switch the radio on.", [("microwave is open", "microwave is closed"),
                                                                    ("radio is off", "radio is on")]),
    ("home", "Before you turn on the computer, close the closet.", [("closet is open", "closet is closed"),
                                                                    ("computer is off", "computer is on")]),
    ("home", "Once you've put the mug in the dishwasher, close the dishwasher.",
     [("mug not inside dishwasher", "mug inside dishwasher"), ("dishwasher is open", "dishwasher is closed")]),
    ("home", "put the towel in the washing machine after opening it",
     [("washingmachine is closed", "washingmachine is open"),
      ("towel not inside washingmachine", "towel inside washingmachine")]),
    # a pickup in one sentence and its drop in the next
    ("drive", "When purple calls, collect its parcels. Drop them at white.", [("purple is calling",
                                                                              "goods_purple at white")]),
    ("drive", "Whenever green buzzes, grab green's stuff. It goes to black.", [("green is calling",
                                                                               "goods_green at black")]),
    # 'them' after a scene of several things, and 'in it' after an order on a place
    ("home", "The cabinet and the closet are both open. Shut them.", [("cabinet is open", "cabinet is closed"),
                                                                      ("closet is open", "closet is closed")]),
    ("home", "The computer and the radio are still on. Turn each of them off.", [("computer is on", "computer is off"),
                                                                                 ("radio is on", "radio is off")]),
    ("home", "The book and the mug are on the sofa. Put them where they belong.",
     [("book on sofa", "book on bookshelf"), ("mug on sofa", "mug inside cabinet")]),
    ("home", "Open the microwave. Put the plate in it.", [("microwave is closed", "microwave is open"),
                                                          ("plate not inside microwave", "plate inside microwave")]),
    # where each thing is, in a scene of two statements
    ("home", "there's a towel on the bed and a book on the sofa. put the towel in the closet.",
     [("towel on bed", "towel inside closet")]),
    ("home", "The radio is on and the plate is on the desk. Put the plate in the sink.",
     [("plate on desk", "plate inside sink")]),
    ("home", "the towel was dropped on the sofa. put it in the washing machine",
     [("towel on sofa", "towel inside washingmachine")]),
    # corrections said in passing
    ("drive", "when blue calls, take its goods to red or, better, white", [("blue is calling", "goods_blue at white")]),
    ("drive", "when blue calls, take its goods to red, erm, white", [("blue is calling", "goods_blue at white")]),
    ("drive", "when blue calls, take its goods to red - sorry, I meant yellow", [("blue is calling",
                                                                                 "goods_blue at yellow")]),
    ("drive", "When white calls, take its goods to red, no, scratch that, to green.", [("white is calling",
                                                                                       "goods_white at green")]),
    ("home", "close the closet, the cabinet, no, just the cabinet", [("cabinet is open", "cabinet is closed")]),
    ("home", "put the book on the desk, no, the paper on the desk", [("paper not on desk", "paper on desk")]),
    ("home", "The mug goes in the sink. Not in the cabinet, in the sink.", [("mug not inside sink",
                                                                             "mug inside sink")]),
    # two things, each with its own state; a state left out after 'whenever'; a trailing condition of one order
    ("home", "Make sure the computer is on and the tv is off.", [("computer is off", "computer is on"),
                                                                 ("tv is on", "tv is off")]),
    ("home", "The tv should be on whenever the radio is.", [("radio is on", "tv is on")]),
    ("home", "close the closet if the tv is off, and turn on the radio", [("tv is off", "closet is closed"),
                                                                          ("radio is off", "radio is on")]),
    ("home", "tv on, and shut the fridge", [("tv is off", "tv is on"), ("fridge is open", "fridge is closed")]),
    # what is said around the order
    ("home", "Switch the radio on, the football's about to start.", [("radio is off", "radio is on")]),
    ("home", "Close the fridge, you're letting the cold out.", [("fridge is open", "fridge is closed")]),
    ("home", "I really hate clutter. Put the paper on the desk.", [("paper not on desk", "paper on desk")]),
    ("home", "Close the washing machine, somebody left it open.", [("washingmachine is open",
                                                                    "washingmachine is closed")]),
    ("home", "The book needs putting back. So does the towel.", [("book not on bookshelf", "book on bookshelf"),
                                                                ("towel not inside closet", "towel inside closet")]),
    ("home", "Leave the radio alone. But turn the tv on.", [("tv is off", "tv is on")]),
    ("drive", "When red calls, take its goods to blue. That's all I need.", [("red is calling", "goods_red at blue")]),
    ("drive", "Keep an ear out for white. When white calls, its goods go to red.", [("white is calling",
                                                                                    "goods_white at red")]),
    ("drive", "When green calls, take its goods to blue. When it calls again, do the same.",
     [("green is calling", "goods_green at blue")]),
    ("drive", "If red calls, its goods don't go to green, they go to orange.", [("red is calling",
                                                                                "goods_red at orange")]),
    ("drive", "When white calls, take its goods to yellow, and don't touch anything else.",
     [("white is calling", "goods_white at yellow")]),
    # routes under one call heading said in words
    ("drive", "Whenever a building calls, here's where its goods go: green to red, black to white.",
     [("green is calling", "goods_green at red"), ("black is calling", "goods_black at white")]),
    ("drive", "Yellow's goods to red and white's goods to blue, both only when they call.",
     [("yellow is calling", "goods_yellow at red"), ("white is calling", "goods_white at blue")]),
    ("drive", "Red: on call -> white. Blue: on call -> green.", [("red is calling", "goods_red at white"),
                                                                  ("blue is calling", "goods_blue at green")]),
    ("drive", "Here it is:\n- green rings: green's goods to red\n- red rings: red's goods to green",
     [("green is calling", "goods_green at red"), ("red is calling", "goods_red at green")]),
    ("drive", "Both blue and orange, once they call, get their goods taken to white.",
     [("blue is calling", "goods_blue at white"), ("orange is calling", "goods_orange at white")]),
    ("drive", "When green calls, take its goods to red. When red calls, take its goods to green. Scratch the last one.",
     [("green is calling", "goods_green at red")]),
    # found by a second round of blind sets and a fuzz hunt (at 36f5bc3)
    ("home", "Shut everything that's open: the microwave and the closet.",
     [("microwave is open", "microwave is closed"), ("closet is open", "closet is closed")]),
    ("home", "Turn off everything that's on: the tv and the radio.", [("tv is on", "tv is off"),
                                                                      ("radio is on", "radio is off")]),
    ("home", "Shift note 2/5: plate left on sofa. Put it in the sink.", [("plate on sofa", "plate inside sink")]),
    ("home", "The stove should be turned off and closed.", [("stove is on", "stove is off"),
                                                            ("stove is open", "stove is closed")]),
    ("home", "switch off and shut the microwave", [("microwave is on", "microwave is off"),
                                                   ("microwave is open", "microwave is closed")]),
    ("home", "Quick list for you:\n- close the fridge\n- turn off the radio", [("fridge is open", "fridge is closed"),
                                                                              ("radio is on", "radio is off")]),
    ("home", "put the towel away, after that put the book on the desk",
     [("towel not inside closet", "towel inside closet"), ("book not on desk", "book on desk")]),
    ("home", "put the mug on the desk, afterwards put the remote back", [("mug not on desk", "mug on desk"),
                                                                         ("remotecontrol not on coffeetable",
                                                                          "remotecontrol on coffeetable")]),
    ("home", "could u switch the radio on for grandma pls", [("radio is off", "radio is on")]),
    ("home", "Mum's book is on the bed, put it back on the shelf.", [("book on bed", "book on bookshelf")]),
    ("home", "Yes, the closet. Put the towel in the closet.", [("towel not inside closet", "towel inside closet")]),
    ("home", "the mug on the sofa and the plate on the desk, both in the dishwasher",
     [("mug on sofa", "mug inside dishwasher"), ("plate on desk", "plate inside dishwasher")]),
    ("home", "if it's not the case that the radio is on, turn on the tv", [("radio is off", "tv is on")]),
    ("drive", "Hi, this is Omar at the green shop. When I ring, please take my parcels to red.",
     [("green is calling", "goods_green at red")]),
    ("drive", "Dear Madam, I write on behalf of the orange building. When we call, please take our goods to blue.",
     [("orange is calling", "goods_orange at blue")]),
    ("drive", "Second, when white calls, goods to red.", [("white is calling", "goods_white at red")]),
    ("drive", "When blue calls, its goods are for the black shop.", [("blue is calling", "goods_blue at black")]),
    ("drive", "When red calls, take its goods to green, but if green calls, take its goods to red.",
     [("red is calling", "goods_red at green"), ("green is calling", "goods_green at red")]),
    ("drive", "When yellow calls, its stuff goes to white, same as usual.", [("yellow is calling",
                                                                             "goods_yellow at white")]),
    ("drive", "The black lot want their boxes at orange whenever they call.", [("black is calling",
                                                                               "goods_black at orange")]),
    ("drive", "If white calls, take its goods to red and not to blue.", [("white is calling", "goods_white at red")]),
    ("drive", "When green calls, its goods are needed at purple.", [("green is calling", "goods_green at purple")]),
    ("drive", "When orange calls, take orange's goods to red, and take blue's to white when blue calls.",
     [("orange is calling", "goods_orange at red"), ("blue is calling", "goods_blue at white")]),
    ("home", "We're off to bed, so please switch the tv off.", [("tv is on", "tv is off")]),
    ("home", "Hi, it's Sam from flat 2. The towel is on the sofa, could you put it back?",
     [("towel on sofa", "towel inside closet")]),
    ("drive", "Jobs for the van:\n1. green calls -> green's goods to red\n2. white calls -> white's goods to blue",
     [("green is calling", "goods_green at red"), ("white is calling", "goods_white at blue")]),
])
def test_session23_reads(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("world,text", [
    # an unknown colour in a list of callers, or of destinations
    ("drive", "When brown or red calls, take their goods to blue."),
    ("drive", "When red, teal or blue calls, take their goods to white."),
    ("drive", "When red calls, take its goods to green or silver."),
    # a building's own goods while it is idle, and 'its' after two callers joined by 'and'
    ("drive", "When blue is not calling, take its goods to red."),
    ("drive", "Once white stops calling, bring its stuff to black."),
    ("drive", "When green and white call, take its goods to red."),
    # a call made to a building, by the writer, or the end of a call
    ("drive", "when we phone green, take its goods to blue"),
    ("drive", "when orange is called, take its goods to red"),
    ("drive", "when black gets a call, bring its goods to yellow"),
    ("drive", "when I call, take white's goods to red"),
    ("drive", "when blue's call ends, take its goods to green"),
    # 'both' of a thing there is one of, an 'it' that could be either of two
    ("home", "shut both closets"),
    ("home", "switch off both radios"),
    ("home", "if the closet is open, put the plate in the cabinet and close it"),
    # a correction that keeps neither named thing, and the same for every other building
    ("home", "close the fridge, the closet, no, just the cabinet"),
    ("drive", "when red calls, take its goods to blue, and the same for all the rest"),
    ("drive", "take goods to white whenever green, or any other building, calls"),
    # scratching 'the second one' of three orders is not the last
    ("drive", "When red calls, take its goods to blue. When blue calls, take its goods to red. When green calls, take "
              "its goods to red. Scratch the second one."),
    # a scene that could be the condition of both goals or of one
    ("home", "The fridge was left open. Put the apple in it and close it."),
    # a list headed by a day: its items may be for that day
    ("drive", "Jobs for Monday:\n1. green calls -> green's goods to red"),
    # 'open the TV' stays refused (its back, or switched on?)
    ("home", "Open the tv."),
])
def test_session23_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


@pytest.mark.parametrize("world,text,want", [
    # neighbours read as before
    ("drive", "When red or green calls, take their goods to blue.", [("red is calling", "goods_red at blue"),
                                                                     ("green is calling", "goods_green at blue")]),
    ("drive", "When red and green call, take their goods to blue.", [("red is calling", "goods_red at blue"),
                                                                     ("green is calling", "goods_green at blue")]),
    ("drive", "When red or green calls, take its goods to blue.", [("red is calling", "goods_red at blue"),
                                                                   ("green is calling", "goods_green at blue")]),
    ("drive", "If the orange building is not calling, take red's goods to blue.", None),
    ("drive", "Keep an eye on the red building. If it calls, its goods go to green.", [("red is calling",
                                                                                       "goods_red at green")]),
    ("drive", "Yellow here. When we call, take our goods to white.", [("yellow is calling", "goods_yellow at white")]),
    ("drive", "When the blue building has a call, take its goods to red.", [("blue is calling", "goods_blue at red")]),
    ("drive", "yeah so when, um, when white calls take their stuff to, uh, red", [("white is calling",
                                                                                  "goods_white at red")]),
    ("drive", "orange and black, when they call, both go to white", [("orange is calling", "goods_orange at white"),
                                                                    ("black is calling", "goods_black at white")]),
    ("home", "If the fridge is open, put the apple in it and close it.", [("fridge is open",
                                                                          "apple inside fridge and fridge is closed")]),
    ("home", "If the microwave's open, close it and put the plate in the cabinet.",
     [("microwave is open", "microwave is closed and plate inside cabinet")]),
    ("home", "Put the cellphone into the bookshelf.", [("cellphone not on bookshelf", "cellphone on bookshelf")]),
    ("home", "The mug and the plate are both in the sink. Put the mug in the cabinet and the other one in the "
             "dishwasher.", [("mug inside sink", "mug inside cabinet"),
                             ("plate inside sink", "plate inside dishwasher")]),
    ("home", "If nobody's watching the tv, turn it off.", [("tv is on", "tv is off")]),  # (the first sets' reading)
    ("home", "put off the lights", None),
    ("home", "put the dog on the sofa", None),
    ("home", "Turn on the radio, the news starts at six.", None),  # (a time after the order)
    ("home", "Close the fridge, the milk is going off.", None),  # (a state word in the remark)
    ("home", "turn off the tv, the tv is annoying", None),
])
def test_session23_neighbours(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("world,text,cause", [
    ("drive", "When pink or green calls, take their goods to orange.", "there is no pink building"),
    ("drive", "When green isn't calling, ship its goods to red.", "green's goods wait only while green calls"),
    ("drive", "When red and blue call, take its goods to green.", "'its' after two buildings that call together"),
    ("drive", "when you call red, take its goods to blue", "a call made to a building"),
    ("home", "if the fridge is open, put the apple in the microwave and close it", "'it' could be the fridge or the "
                                                                                   "microwave"),
])
def test_session23_refusals_name_the_cause(request, world, text, cause):
    with pytest.raises(GroundingError) as err:
        request.getfixturevalue(world).parse(text)
    assert cause in str(err.value)
