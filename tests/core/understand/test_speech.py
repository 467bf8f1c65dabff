"""Shapes of speech, texting and notes read since the held33 set was scored (session 14): each
rule with cases it must read and cases it must still refuse. Every sentence here is made up for
the test, none is from a sentence set."""

from __future__ import annotations

import pytest

from tests.core.instruction_set import pairs


@pytest.mark.parametrize("text,want", [
    # "the goods go to X" after a call: the action, not an ellipsis of a clause before it
    ("If yellow calls, the goods go to black.", [("yellow is calling", "goods_yellow at black")]),
    ("When black calls, the parcels go to white. And when white calls, the parcels go to black.",
     [("black is calling", "goods_black at white"), ("white is calling", "goods_white at black")]),
    # a call someone receives
    ("If we get a call from purple take the lot to orange", [("purple is calling", "goods_purple at orange")]),
    ("if you receive a call from green, bring its goods to red", [("green is calling", "goods_green at red")]),
    # texting and regional words for "to", "their", "calls"
    ("when orange calls take there gear 2 black", [("orange is calling", "goods_orange at black")]),
    ("whenever white is calling bring its goods till yellow", [("white is calling", "goods_white at yellow")]),
    ("If the purple crowd ring up, run their freight over to red", [("purple is calling", "goods_purple at red")]),
    ("when the green folks ring in, take their stuff to blue", [("green is calling", "goods_green at blue")]),
    ("red \U0001f4de? its goods to white", [("red is calling", "goods_red at white")]),
    # "need to end up at", a relative clause about how often
    ("Whenever blue calls, its parcels need to end up at orange.", [("blue is calling", "goods_blue at orange")]),
    ("when white calls, which it does quite a bit, take its goods to black",
     [("white is calling", "goods_white at black")]),
    # a building alone after a call: where the goods go
    ("when black calls: yellow", [("black is calling", "goods_black at yellow")]),
    ("Purple calls? to green. Orange calls? to green too.",
     [("purple is calling", "goods_purple at green"), ("orange is calling", "goods_orange at green")]),
])
def test_delivery_speech(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text,want", [
    # an order turned down and the one given in its place
    ("If orange calls, don't take its goods to blue, take them to white.",
     [("orange is calling", "goods_orange at white")]),
    ("When red calls, do not deliver to green; deliver to black instead.",
     [("red is calling", "goods_red at black")]),
    ("When white calls, its goods go to red, not blue.", [("white is calling", "goods_white at red")]),
    # a stutter, a filler after "to", and a last sentence that only says the name again
    ("so um if, uh, if green calls take their stuff to, er, purple. Purple, yes.",
     [("green is calling", "goods_green at purple")]),
    ("when blue calls, could you, could you take its goods to red", [("blue is calling", "goods_blue at red")]),
    # a correction that names one building in place of another
    ("When yellow calls, sorry, I mean white, take the goods to black.",
     [("white is calling", "goods_white at black")]),
    ("Both orange and black: when they call, take their goods to red.",
     [("orange is calling", "goods_orange at red"), ("black is calling", "goods_black at red")]),
])
def test_delivery_corrections(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "When green calls, don't take its goods to blue.",  # says only what not to do
    "when red calls, red",  # its own building
    "when blue calls, green calls",  # a second call is no destination
    "yellow: when calling, take to red",  # a building before the condition is no destination
    "green \U0001f4de",  # a call and nothing to do
    "take there stuff 2 red",  # no call
    "Keep taking white's goods to red until red is full.",  # "until" a state, not "to"
])
def test_delivery_shapes_still_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("Don't put the apple on the sofa, put it in the fridge.", [("apple not inside fridge", "apple inside fridge")]),
    ("Never leave the closet open, shut it.", [("closet is open", "closet is closed")]),
    ("Don't switch on the radio, switch on the tv instead.", [("tv is off", "tv is on")]),
    # a statement, then "so" and the order
    ("the dishwasher is open again so just close it", [("dishwasher is open", "dishwasher is closed")]),
    ("ok so the radio is on and I keep asking everyone so turn it off",
     [("radio is on", "radio is off")]),
    # a question the next sentence takes as its condition
    ("Is the computer on? If so, switch it off.", [("computer is on", "computer is off")]),
    ("towel on the bed?? if so hang it in the wardrobe", [("towel on bed", "towel inside closet")]),
    ("Is the fridge open? If it is, shut it.", [("fridge is open", "fridge is closed")]),
    # a thing turned down that the list does not name
    ("Turn off the radio and the computer, but not the tv.",
     [("radio is on", "radio is off"), ("computer is on", "computer is off")]),
    # vocatives, tags, tails and letters
    ("Honey, if the mug is on the bed, put it in the sink, okay?", [("mug on bed", "mug inside sink")]),
    ("Oi, switch the telly off, there's a good lad", [("tv is on", "tv is off")]),
    ("Pop the towel in the closet when ya get a sec", [("towel not inside closet", "towel inside closet")]),
    ("Before you do anything else, close the fridge.", [("fridge is open", "fridge is closed")]),
    ("Dear Robot,\n\nI would be very grateful if you could put the paper on the desk at your earliest "
     "convenience.\n\nBest,\nTom", [("paper not on desk", "paper on desk")]),
    ("Please, you can to switch off the radio?", [("radio is on", "radio is off")]),
    # emoji for things; a typo'd verb before "of"
    ("\U0001f4fb off please", [("radio is on", "radio is off")]),
    ("trun of the radio", [("radio is on", "radio is off")]),
    # a word said twice only when starting over: "shut, shut it" is the condition and the order
    ("Unless the closet is shut, shut it.", [("closet is open", "closet is closed")]),
])
def test_household_speech(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "Put the book club poster on the desk.",  # two nouns after the thing name another thing
    "Put the phone charger cable on the sofa.",
    "Is the fridge open? If it is closed, open it.",  # a condition of its own after the question
    "Turn off the radio and the tv, but not the radio.",  # contradicts itself
    "the tv is on and I keep telling everyone",  # a statement, no order
    "Is the radio on? If so, why?",
])
def test_household_shapes_still_refused(home, text):
    assert pairs(home, text) is None


def test_a_call_by_any_building_other_than_the_destination(drive):
    others = [b for b in ("black", "blue", "green", "orange", "purple", "red", "white", "yellow") if b != "orange"]
    want = [(f"{b} is calling", f"goods_{b} at orange") for b in others]
    assert pairs(drive, "If any building besides orange calls, bring its goods to orange.") == want
    assert pairs(drive, "Whoever rings, take their stuff to orange, except orange itself.") == want
    left = [b for b in others if b not in ("red", "white")]
    assert pairs(drive, "Take everybody's goods to orange when they call, except red, white and orange.") == \
        [(f"{b} is calling", f"goods_{b} at orange") for b in left]


@pytest.mark.parametrize("text", [
    "If any building calls, bring its goods to orange.",  # orange's own goods cannot go to orange
    "Take everyone's goods to white when they call, except blue.",  # the same: white is not excepted
    "Whoever calls, take their goods to green or blue.",  # two destinations
    "Whoever calls first, take their goods to red, except red.",  # an order of calls
    "When blue calls last, take its goods to red.",
    "When green calls, take its goods to blue, except on Mondays.",
    "Take everyone's goods to red, except red.",  # no call
])
def test_a_call_by_any_building_refused_where_it_is_not_one_set(drive, text):
    assert pairs(drive, text) is None


def test_a_call_by_any_building_on_another_network():
    from exrap_drive.core.understand import InstructionInterpreter
    from tests.core.instruction_set import world

    custom = InstructionInterpreter(world("drive-custom"))
    assert pairs(custom, "When any building other than teal calls, take its goods to teal.") == [
        (f"{b} is calling", f"goods_{b} at teal") for b in ("brown", "cyan", "magenta", "pink")]


@pytest.mark.parametrize("text,want", [
    ("Collections, whenever they call:\n- purple -> red\n- black -> white",
     [("purple is calling", "goods_purple at red"), ("black is calling", "goods_black at white")]),
    ("each time they ring: orange to blue; yellow to green",
     [("orange is calling", "goods_orange at blue"), ("yellow is calling", "goods_yellow at green")]),
    ("from: green\nto: purple\nwhen: green rings", [("green is calling", "goods_green at purple")]),
    ("Kindly bring the goods of white to black when white is calling, do the needful.",
     [("white is calling", "goods_white at black")]),
    ("If blue is calling, its goods to be taken to yellow.", [("blue is calling", "goods_blue at yellow")]),
])
def test_delivery_notes_and_forms(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "whenever they call:\n- purple -> red\n- black -> the moon",  # one route names no building
    "from: green\nto: purple",  # a form with no call
    "from: green\nto: purple\nwhen: blue calls",  # another building's goods
    "from: green\nto: purple\nwhen: it is late",
])
def test_delivery_notes_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("radio on? off please", [("radio is on", "radio is off")]),
    ("if the closet is open: shut", [("closet is open", "closet is closed")]),
    ("please off the computer and kindly on the radio",
     [("computer is on", "computer is off"), ("radio is off", "radio is on")]),
    ("Do the needful and put the towel where it lives.", [("towel not inside closet", "towel inside closet")]),
])
def test_household_bare_states_and_indian_english(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "if the mug is on the bed: off",  # a state of no device the condition names
    "tv on? on",  # already holds
])
def test_household_bare_states_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("If orange calls, take its goods to red, and vice versa.",
     [("orange is calling", "goods_orange at red"), ("red is calling", "goods_red at orange")]),
    ("When white calls, its goods go to blue. The reverse for blue.",
     [("white is calling", "goods_white at blue"), ("blue is calling", "goods_blue at white")]),
    ("when the reed building calls take it's stuff two the black one", [("red is calling", "goods_red at black")]),
    ("if blew rings, take there stuff too white", [("blue is calling", "goods_blue at white")]),
    ("whenorangecallstakeitsgoodstogreen", [("orange is calling", "goods_orange at green")]),
    ("When blue, sorry, I mean when white calls, its goods go to red.", [("white is calling", "goods_white at red")]),
    ("When black calls, take its goods to red. Wait, not red. Yellow.",
     [("black is calling", "goods_black at yellow")]),
    ("Three rules. One: when red calls, its goods go to blue. Two: when blue calls, to red. Three: when white "
     "calls, to green.", [("red is calling", "goods_red at blue"), ("blue is calling", "goods_blue at red"),
                          ("white is calling", "goods_white at green")]),
    ("Collection request from green -> drop-off at purple.", [("green is calling", "goods_green at purple")]),
    ("when white calls, unload at black", [("white is calling", "goods_white at black")]),
])
def test_delivery_reversals_homophones_and_restarts(drive, text, want):
    assert pairs(drive, text) == want


def test_everyone_but_the_excepted_buildings(drive):
    assert pairs(drive, "Everyone except red and yellow: when they call, take their goods to yellow.") == [
        (f"{b} is calling", f"goods_{b} at yellow") for b in ("black", "blue", "green", "orange", "purple", "white")]


@pytest.mark.parametrize("text", [
    "If orange calls, take its goods to red or blue, and vice versa.",
    "When white calls, its goods go to blue. The reverse for green.",  # the reverse is for blue
    "vice versa",
    "When black calls, take its goods to red. not blue. green.",  # takes back a name never said
    "Everyone except blue: take their goods to white.",  # no call
    "Everyone except red: when they call, take their goods to yellow.",  # yellow's own goods
    "drop it at yellow",
    "when blue calls, drop the van at yellow",
])
def test_delivery_reversals_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("If the towel is on the sofa, put it on the bed, and vice versa.",
     [("towel on sofa", "towel on bed"), ("towel on bed", "towel on sofa")]),
    ("If the radio is on, switch the computer off, and vice versa.",
     [("radio is on", "computer is off"), ("computer is on", "radio is off")]),
    ("Switch off the radio, the tv and the computer, actually leave the tv, I'm watching it.",
     [("radio is on", "radio is off"), ("computer is on", "computer is off")]),
    ("Close the fridge but leave the closet alone.", [("fridge is open", "fridge is closed")]),
    ("switchoffthecomputerplease", [("computer is on", "computer is off")]),
])
def test_household_reversals_and_things_left_alone(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "If the radio is on, switch it off, and vice versa.",  # on and off at once
    "put the book on the bed and vice versa",
    "If the radio is on, turn off the tv and close the fridge, and vice versa.",  # two goals
    "leave the radio alone",
])
def test_household_reversals_refused(home, text):
    assert pairs(home, text) is None


def test_whichever_is_one_word(drive):
    assert pairs(drive, "Red and white: whichever of the two calls, its goods go to the other.") == [
        ("red is calling", "goods_red at white"), ("white is calling", "goods_white at red")]


# A reviewer's misreads of this session's rules, each now refused (made up by the reviewer)
@pytest.mark.parametrize("text", [
    "When red or blue calls, take its goods to green, except blue.",  # an exception with no 'any building'
    "When red calls, take its goods to green, apart from red.",
    "When red calls, take its goods to green besides blue.",
    "When black calls, take its goods to red, not right away.",  # ', not X' of no name
    "When red calls, take its goods to green, but not the heavy ones.",
    "When red is idle, orange.",  # a building alone under no call
    "Unless white calls, orange.",
    "When red calls, keep its goods till green calls.",  # 'till' of time
    "When red calls, hold the goods until green.",
    "red is calling so take them to blue when green calls",
])
def test_reviewed_delivery_shapes_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text", [
    "Put the mug in the sink, not when wet.",
    "Put the mug in the sink, but not now.",
    "Turn off the tv, but not before the radio.",
    "the tv is on so turn it off when the radio is on",  # the order has its own condition
    "the apple is rotten so throw it away",
    "I really left the fridge open",  # statements of the speaker's, no wish
    "I'd say the tv is on",
    "I am pretty sure the tv is on",
    "I just put the mug in the sink",
    "Is the tv on, or the radio? If so, turn it off.",
    "Does the tv work? If so, turn it on.",
    "Where is the mug? If so, put it in the sink.",
    "Put the paper clip box on the desk.",
])
def test_reviewed_household_shapes_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("Don't open the fridge, open the closet and put the towel in it.",
     [("fridge is open", "fridge is closed"), ("closet is closed", "closet is open"),
      ("towel not inside closet", "towel inside closet")]),  # 'it' of the new clause, not the one turned down
    ("Don't turn on the radio, turn it off.", [("radio is on", "radio is off")]),
    ("I would like the radio on.", [("radio is off", "radio is on")]),
])
def test_reviewed_household_shapes_read(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text,want", [
    # where two things are said to be is each one's condition (session 19: refused, as one clause cannot
    # hold them; session 22: read, each thing's task with the one place)
    ("There's a towel and a book on the bed. Put the former in the closet and the latter on the shelf.",
     [("towel on bed", "towel inside closet"), ("book on bed", "book on bookshelf")]),
    ("The tv and the radio are both in here. If the latter is on, turn the former off.",
     [("radio is on", "tv is off")]),
    # a remark in brackets that names nothing of this world
    ("Put the towel in the closet (the cat sleeps on it, I know) please.",
     [("towel not inside closet", "towel inside closet")]),
    # corrections that say 'not X' or 'hang on' first
    ("Put the apple in the sink, wait, no, not the sink, the fridge.",
     [("apple not inside fridge", "apple inside fridge")]),
])
def test_household_former_latter_asides_and_corrections(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "put the former in the sink",  # nothing named before
    "The mug, the plate and the book: put the former in the sink",  # three named
    "turn off the tv (only on weekends)",  # a bracket that says when stays, and is refused
    "turn off the tv (every morning)",
    "turn off the tv, not now",
    "Put the mug in the sink (not yet).",
])
def test_household_former_latter_and_asides_refused(home, text):
    assert pairs(home, text) is None


def test_a_correction_after_hang_on(drive):
    assert pairs(drive, "When white calls, take its goods to blue, no, hang on, to yellow.") == [
        ("white is calling", "goods_white at yellow")]


# A second reviewer's misreads of the latest rules (made up by the reviewer), each now refused or read right
@pytest.mark.parametrize("text", [
    "When the radio is on, turn off the tv but leave the radio alone.",  # 'leave' never reaches a condition
    "Turn off the tv, the radio, and the computer, but leave the computer on if the alarm clock is on.",
    "Turn off the tv (only at night, I sleep then).",  # a bracket that limits the order stays, and is refused
    "Turn off the tv (no, don't, I'm watching it).",
    "Put the book on the shelf (later, I'm reading it).",
    "Put the mug in the sink and the plate in the cabinet, wait, no, not the sink, the dishwasher.",
    "If the mug is on the desk, put it in the sink, wait, no, not the desk, the bed.",
    "Don't turn off the tv, just mute it.",
])
def test_second_review_household_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("If the mug is in the sink, put the book on the desk, and leave the mug.", [("mug inside sink", "book on desk")]),
    ("Close the fridge (it's open).", [("fridge is open", "fridge is closed")]),
    ("When the towel is on the bed, move it into the washing machine, and the reverse.",
     [("towel on bed", "towel inside washingmachine"), ("towel inside washingmachine", "towel on bed")]),
    ("If the book is on the desk, move it to the bed. Do the same for the mug, and vice versa.",
     [("book on desk", "book on bed"), ("mug on desk", "mug on bed"), ("mug on bed", "mug on desk")]),
])
def test_second_review_household_read(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "When red calls, take its goods to blue, wait, not blue, purple is closed.",
    "Unless red calls, take blue's goods to green, and vice versa.",
    "When red is not calling, take its goods to green and vice versa.",
])
def test_second_review_delivery_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("The blue building is new. It rings a lot. When it does, take its goods to white.",
     [("blue is calling", "goods_blue at white")]),
    ("The radio is on. It is loud. Turn it off.", [("radio is on", "radio is off")]),
])
def test_a_scene_of_two_sentences_about_one_thing(drive, home, text, want):
    assert pairs(drive if "building" in text else home, text) == want


@pytest.mark.parametrize("text", [
    "The fridge is open. It is annoying. The radio is on. Turn it off.",  # which one?
    "The mug is on the sofa. It is dirty. Put it in the sink.",  # a state the world does not observe
])
def test_a_scene_that_does_not_go_on_is_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("put the plait in the sink", [("plate not inside sink", "plate inside sink")]),  # sounds like the plate
    ("put my fone on the desk", [("cellphone not on desk", "cellphone on desk")]),
])
def test_a_word_that_sounds_like_a_thing(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "put the plot on the desk",  # another vowel: no plate
    "turn on the fan",  # no phone
    "put the mag in the sink",
])
def test_a_word_that_only_nearly_sounds_like_a_thing_is_refused(home, text):
    assert pairs(home, text) is None
