"""Stage 2: clauses, where a thing is, ellipsis and scenes."""

from __future__ import annotations

import pytest

from exrap_drive.core.understand import InstructionInterpreter
from exrap_drive.core.understand.refusals import Refuse
from tests.core.instruction_set import read, world
from tests.core.understand.conftest import cut


def words(units):
    return [u.ent or u.w for u in units]


def test_a_clause_is_cut_at_its_marker_on_either_side(home):
    c = cut(home, "Close the fridge whenever it is open.")
    assert words(c.condition) == ["it", "is", "open"] and words(c.action)[:2] == ["close", "the"]
    c = cut(home, "If the TV is on, turn it off.")
    assert words(c.condition) == ["the", "tv", "is", "on"] and words(c.action) == ["turn", "it", "off"]
    assert cut(home, "Never leave the oven on.").condition is None  # a standing order


def test_where_a_thing_is_becomes_the_condition(home):
    c = cut(home, "Put any cups you find on the desk into the sink.")
    assert words(c.condition) == ["mug", "is", "at", "desk"]
    assert "desk" not in words(c.action) and "sink" in words(c.action)
    c = cut(home, "Take the book from the bed to the bookshelf when it is there.")
    assert words(c.condition) == ["book", "is", "at", "bed"]
    c = cut(home, "Whenever the desk has a mug on it, move the mug to the sink.")
    assert words(c.condition) == ["mug", "is", "at", "desk"]
    # two destinations are not a place and a destination
    assert cut(home, "Put the mug in the sink or in the dishwasher.").condition is None


def test_a_fragment_names_other_things(home, drive):
    f = home.clauses.fragment(home.world.mentions("and the radio too"))
    assert f.subjects == ["radio"] and f.dest is None and f.condition is None
    f = drive.clauses.fragment(drive.world.mentions("and black's to purple when black calls"))
    assert f.subjects == ["black"] and f.dest == "purple" and words(f.condition) == ["black", "calls"]
    f = drive.clauses.fragment(drive.world.mentions("when green calls, to black"))
    assert f.subjects == [] and f.dest == "black"
    assert home.clauses.fragment(home.world.mentions("and turn the radio off")) is None


@pytest.mark.parametrize("world_name,text,want", [
    ("home", "Switch the lamp... no wait: turn the TV on when it's off, and the computer as well.",
     None),
    ("home", "Shut the fridge whenever it is open, and likewise the closet.",
     [("fridge is open", "fridge is closed"), ("closet is open", "closet is closed")]),
    ("home", "If the book is on the bed, put it on the bookshelf, and the paper too.",
     [("book on bed", "book on bookshelf"), ("paper on bed", "paper on bookshelf")]),
    ("drive", "When yellow calls, take its goods to red, and do the same for orange.",
     [("yellow is calling", "goods_yellow at red"), ("orange is calling", "goods_orange at red")]),
    ("drive", "When white calls, bring its goods to green; when green calls, to white.",
     [("white is calling", "goods_white at green"), ("green is calling", "goods_green at white")]),
    ("drive", "Take purple's goods to black whenever purple calls, and orange's whenever orange does.",
     [("purple is calling", "goods_purple at black"), ("orange is calling", "goods_orange at black")]),
])
def test_ellipsis_repeats_the_previous_clause(world_name, text, want):
    got = read(InstructionInterpreter(world(world_name)), text)
    assert (got and [(t["condition"], t["goal"]) for t in got]) == want or (want is None and got is None)


@pytest.mark.parametrize("world_name,text,want", [
    ("home", "The microwave tends to be left open. When that happens, close it.",
     [("microwave is open", "microwave is closed")]),
    ("home", "Keep an eye on the closet. If it's open, shut it.", [("closet is open", "closet is closed")]),
    ("drive", "Black is a busy customer. Whenever it rings, take its goods to white.",
     [("black is calling", "goods_black at white")]),
])
def test_a_scene_lends_its_subject_to_the_next_sentence(world_name, text, want):
    got = read(InstructionInterpreter(world(world_name)), text)
    assert [(t["condition"], t["goal"]) for t in got] == want


def test_a_scene_that_no_order_follows_is_refused(home):
    assert read(home, "The microwave tends to be left open.") is None
    assert read(home, "Feed the cat. Turn off the TV.") is None  # an order no skill does is never a scene


def test_refusals_of_modified_and_unknown_things(home, drive):
    with pytest.raises(Refuse, match="not the cellphone"):
        cut(home, "Put the phone charger on the desk.")
    with pytest.raises(Refuse, match="there is no pink building; the buildings are black, blue"):
        cut(drive, "When the pink building calls, take its goods to red.")


@pytest.mark.parametrize("world_name,text", [
    ("home", "If the fridge is open, close it, and the lamp too."),  # a thing the world lacks, never dropped
    ("drive", "When red calls, take its goods to blue, and do the same for the moon."),
    ("home", "If the phone case is on the bed, put it on the desk."),  # a case is not the phone
    ("drive", "When the red truck calls, take its goods to blue."),
    ("home", "When the TV is on, turn it off; do the same for the lamp."),
])
def test_no_silent_drop_in_ellipsis_or_modifiers(world_name, text):
    assert read(InstructionInterpreter(world(world_name)), text) is None


def test_a_bare_and_with_too_is_an_ellipsis(home):
    assert read(home, "If the cooker's on, switch it off and the microwave too.") == [
        {"condition": "stove is on", "goal": "stove is off"},
        {"condition": "microwave is on", "goal": "microwave is off"}]


def test_an_ellipsis_repeats_for_what_the_previous_clause_acted_on(home):
    # one condition, so one task whose goal joins both, as "turn the radio and the computer on" reads
    assert read(home, "If the tv's on, turn the radio on, and the computer too.") == [
        {"condition": "tv is on", "goal": "radio is on and computer is on"}]


@pytest.mark.parametrize("text,want", [
    # the pronoun comes before the only thing the clause names, which is a place: the scene's subject
    ("My mobile keeps going missing. If it's on the bed, put it on the desk.",
     [("cellphone on bed", "cellphone on desk")]),
    ("Mind the towel. When it's on the sofa, hang it in the closet.", [("towel on sofa", "towel inside closet")]),
    ("Notice the radio? Whenever it's off, turn it on.", [("radio is off", "radio is on")]),
])
def test_a_scene_subject_reaches_a_pronoun_before_a_place(home, text, want):
    got = read(home, text)
    assert got is not None and [(t["condition"], t["goal"]) for t in got] == want


def test_the_other_one_is_the_thing_the_condition_does_not_name(home):
    assert read(home, "The radio and the telly should not both be on. When the radio is on, turn the other one off.") \
        == [{"condition": "radio is on", "goal": "tv is off"}]
    assert read(home, "Keep an eye on the stove and the fridge. If the fridge is open, switch the other one off.") == \
        [{"condition": "fridge is open", "goal": "stove is off"}]
    # no second thing, or two left over: refused, never the condition's own subject
    assert read(home, "If the radio is on, switch off the other one.") is None
    assert read(home, "With the tv, the radio and the computer: if the tv is on, turn the other one off.") is None
    # a rule about two things together asks for no one task
    assert read(home, "The radio and the tv should never both be on.") is None


def test_there_in_a_condition_is_the_place_named_before_or_refused(home):
    assert read(home, "Plates pile up on the sofa. Whenever you find one there, take it to the sink.") == \
        [{"condition": "plate on sofa", "goal": "plate inside sink"}]
    assert read(home, "Whenever you find the plate there, take it to the sink.") is None  # no place before
    # 'there is' and 'it's (not) there' are not this 'there'
    assert read(home, "If there is a mug on the desk, put it in the sink.") == \
        [{"condition": "mug on desk", "goal": "mug inside sink"}]
    assert read(home, "Put the mug back in the cabinet whenever it isn't there.") == \
        [{"condition": "mug not inside cabinet", "goal": "mug inside cabinet"}]


def test_an_ellipsis_with_a_place_this_world_lacks_is_refused(home):
    assert read(home, "Put the towel in the closet, and the book on the windowsill.") is None
    assert read(home, "Put the towel in the closet, and the book on the bookshelf.") == [
        {"condition": "towel not inside closet", "goal": "towel inside closet"},
        {"condition": "book not on bookshelf", "goal": "book on bookshelf"}]


@pytest.mark.parametrize("world_name,text,want", [
    ("home", "Radio on? Switch it off.", [("radio is on", "radio is off")]),
    ("home", "Is the fridge open? Close it, please.", [("fridge is open", "fridge is closed")]),
    ("home", "Plate on the desk? Into the dishwasher with it.", [("plate on desk", "plate inside dishwasher")]),
    ("drive", "White calling? Take its goods to black.", [("white is calling", "goods_white at black")]),
    ("home", "Is the fridge open?", None),  # a question alone asks for nothing
    ("home", "Could you check the fridge? Close it when it's open.", [("fridge is open", "fridge is closed")]),
])
def test_a_question_whether_something_holds_is_the_next_orders_condition(world_name, text, want):
    got = read(InstructionInterpreter(world(world_name)), text)
    assert (got and [(t["condition"], t["goal"]) for t in got]) == want or (want is None and got is None)


def test_an_order_right_after_a_state_without_a_comma(home):
    assert read(home, "when the microwave is open shut it and then turn the radio on") == \
        [{"condition": "microwave is open", "goal": "microwave is closed and radio is on"}]


def test_the_other_one_in_an_elliptical_clause(home):
    assert read(home, "The fridge and the microwave get left open. Close the microwave when it's open, and "
                      "the other one too.") == [{"condition": "microwave is open", "goal": "microwave is closed"},
                                                {"condition": "fridge is open", "goal": "fridge is closed"}]
    assert read(home, "Close the microwave when it's open, and the other one too.") is None  # no other one


@pytest.mark.parametrize("world_name,text,want", [
    ("drive", "yellow calls -> its parcels to red", [("yellow is calling", "goods_yellow at red")]),
    ("drive", "Purple calling = purple's goods to black.", [("purple is calling", "goods_purple at black")]),
    ("home", "Microwave on, switch it off.", [("microwave is on", "microwave is off")]),
    ("home", "The radio is on, the TV is off.", None),  # two states, no order
])
def test_a_bare_state_before_an_order_is_its_condition(world_name, text, want):
    got = read(InstructionInterpreter(world(world_name)), text)
    assert (got and [(t["condition"], t["goal"]) for t in got]) == want or (want is None and got is None)


def test_an_order_goes_on_after_a_condition_in_its_middle(drive):
    assert read(drive, "load up at white whenever it calls and unload at yellow") == \
        [{"condition": "white is calling", "goal": "goods_white at yellow"}]


def test_where_a_thing_belongs_sets_the_scene_for_the_order_after_it(home):
    assert read(home, "The book belongs on the bookshelf. If it's on the sofa, put it back there.") == \
        [{"condition": "book on sofa", "goal": "book on bookshelf"}]
    assert read(home, "The book belongs on the bookshelf.") == \
        [{"condition": "book not on bookshelf", "goal": "book on bookshelf"}]  # alone it is the order


def test_same_deal_repeats_the_previous_order(drive):
    assert read(drive, "Take white's goods to red when white calls; same deal for black.") == \
        [{"condition": "white is calling", "goal": "goods_white at red"},
         {"condition": "black is calling", "goal": "goods_black at red"}]


def test_a_statement_of_where_a_thing_is_conditions_the_order_after_it(home):
    assert read(home, "The plate is on the sofa again. Take it to the sink.") == \
        [{"condition": "plate on sofa", "goal": "plate inside sink"}]
    assert read(home, "There's an apple on the bed? Then put it on the kitchen table.") == \
        [{"condition": "apple on bed", "goal": "apple on kitchentable"}]


@pytest.mark.parametrize("text,want", [
    ("Yellow and white swap goods: whenever one of them calls, take its goods to the other one.",
     [("yellow is calling", "goods_yellow at white"), ("white is calling", "goods_white at yellow")]),
    ("Green and orange. Whichever of the two calls, its goods go to the other.",
     [("green is calling", "goods_green at orange"), ("orange is calling", "goods_orange at green")]),
    ("Take red's goods to blue when red calls. When one of them calls, ...", None),  # no pair named first
])
def test_one_of_a_pair_named_first_is_either_of_them(drive, text, want):
    got = read(drive, text)
    assert (got and [(t["condition"], t["goal"]) for t in got]) == want or (want is None and got is None)


def test_a_source_then_and_onto_a_destination(home):
    assert read(home, "Take the mug off the desk and into the sink.") == \
        [{"condition": "mug on desk", "goal": "mug inside sink"}]
    assert read(home, "Put the mug in the sink or in the dishwasher.") is None  # two destinations
