"""Shapes that were once misread (a silent wrong task) or dropped: each is now read as a person
reads it, or refused. Every sentence here is made up for the test, none is from a sentence set."""

from __future__ import annotations

import pytest

from tests.core.instruction_set import pairs


@pytest.mark.parametrize("text,want", [
    ("switch off the computer no wait the radio", [("radio is on", "radio is off")]),
    ("put the mug on the desk, sorry I meant the kitchen table", [("mug not on kitchentable", "mug on kitchentable")]),
    ("open the fridge, oops, the closet", [("closet is closed", "closet is open")]),
    ("turn the tv on. no, the radio", [("radio is off", "radio is on")]),  # the particle after the thing stays
    ("switch the radio on no wait tv", [("tv is off", "tv is on")]),
    ("put the mug in the sink, no, sofa", [("mug not on sofa", "mug on sofa")]),
    ("Put the book on the desk. Sorry, on the bookshelf.", [("book not on bookshelf", "book on bookshelf")]),
    ("put the mug in the sink no wait the dishwasher and close the fridge",
     [("mug not inside dishwasher", "mug inside dishwasher"), ("fridge is open", "fridge is closed")]),
    # a new sentence after "sorry" is no correction
    ("Close the fridge. Sorry, could you also turn off the radio?",
     [("fridge is open", "fridge is closed"), ("radio is on", "radio is off")]),
])
def test_a_correction_replaces_the_thing_or_place_it_takes_back(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text,want", [
    ("when white calls take its goods to red no wait black", [("white is calling", "goods_white at black")]),
    ("if green calls bring the goods to blue, sorry, to yellow", [("green is calling", "goods_green at yellow")]),
    ("when orange calls take its goods to purple, actually make it white",
     [("orange is calling", "goods_orange at white")]),
    ("When blue calls, deliver to green. No sorry, to black.", [("blue is calling", "goods_blue at black")]),
])
def test_a_correction_replaces_the_destination(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "The TV. Switch it off. That's all, thanks!",
    "Switch the TV off. Thank you so much!",
    "Switch the TV off. That is it.",
])
def test_a_closing_sentence_is_no_order(home, text):
    assert pairs(home, text) == [("tv is on", "tv is off")]


@pytest.mark.parametrize("text", [
    "when the fridge and the closet are open, turn on the alarm clock",
    "if the tv and the computer are both on, switch the radio off",
])
def test_a_condition_on_two_things_at_once_is_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("If the TV or the radio is on, close the fridge.", [("tv is on", "fridge is closed"),
                                                         ("radio is on", "fridge is closed")]),
    ("if the mug and the plate are on the sofa, put them in the sink",
     [("mug on sofa", "mug inside sink"), ("plate on sofa", "plate inside sink")]),
    ("If the TV and the radio are on, turn them off.", [("tv is on", "tv is off"), ("radio is on", "radio is off")]),
])
def test_either_thing_or_each_thing_of_a_condition_still_reads(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "close the dishwasher and keep it open",
    "switch the tv off and leave it on",
    "Turn on the radio, then turn it off again.",
])
def test_two_orders_of_one_instruction_that_fight_are_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text", [
    "when yellow calls take green's goods to red",
    "If black calls, take its goods and white's goods to blue.",
])
def test_goods_of_a_building_that_is_not_calling_are_refused(drive, text):
    assert pairs(drive, text) is None


def test_otherwise_is_refused_never_dropped(home):
    assert pairs(home, "if the radio is on, leave it, otherwise turn it on") is None
    assert pairs(home, "if someone is using the computer leave it, otherwise switch it off") is None


@pytest.mark.parametrize("text,want", [
    ("Close the fridge because it is open.", [("fridge is open", "fridge is closed")]),
    ("close the fridge since it has been left open", [("fridge is open", "fridge is closed")]),
    ("Close the fridge, it is open.", [("fridge is open", "fridge is closed")]),
    ("shut the closet, its been open for ages", [("closet is open", "closet is closed")]),
    ("close the dishwasher as it is open", [("dishwasher is open", "dishwasher is closed")]),
    ("open the closet b/c the towels need airing", [("closet is closed", "closet is open")]),
    ("put the mugs in the sink, they are dirty", [("mug not inside sink", "mug inside sink")]),
    ("If the TV is on, switch it off, it is too loud.", [("tv is on", "tv is off")]),
])
def test_a_reason_or_remark_after_an_order_is_no_goal(home, text, want):
    assert pairs(home, text) == want


def test_a_statement_of_what_has_been_is_no_order(home):
    assert pairs(home, "close the fridge. it has been open for ages.") is None  # "has" is no "has to"
    assert pairs(home, "The radio has to be off.") == [("radio is on", "radio is off")]


def test_a_refused_order_with_a_condition_is_never_taken_for_a_scene(drive):
    # "bldg" is a building; before it was, the first clause vanished and the second was read alone
    assert pairs(drive, "When the green bldg calls, deliver to red & when red calls, deliver to green.") == [
        ("green is calling", "goods_green at red"), ("red is calling", "goods_red at green")]
    assert pairs(drive, "When green blorps, deliver to red. When red calls, deliver to green.") is None


@pytest.mark.parametrize("text,want", [
    ("ok so first close the fridge then put the book on the desk and uh if the tv is on turn it off",
     [("fridge is open", "fridge is closed"), ("book not on desk", "book on desk"), ("tv is on", "tv is off")]),
    ("Turn off the radio and if the fridge is open close it.",
     [("radio is on", "radio is off"), ("fridge is open", "fridge is closed")]),
])
def test_and_if_after_an_order_starts_a_new_clause(home, text, want):
    assert pairs(home, text) == want


def test_an_object_joined_without_a_comma_shares_the_condition(home):
    assert pairs(home, "if the stove is on turn it off and the radio as well") == [
        ("stove is on", "stove is off and radio is off")]
    assert pairs(home, "If the stove is on, turn it off, and the radio as well.") == [
        ("stove is on", "stove is off"), ("radio is on", "radio is off")]


@pytest.mark.parametrize("text,want", [
    ("whenever orange gives me a ring, haul them over to purple", [("orange is calling", "goods_orange at purple")]),
    ("if yellow shouts out, bring them to red", [("yellow is calling", "goods_yellow at red")]),
    ("when black calls, send theirs to white", [("black is calling", "goods_black at white")]),
    ("every time blue hits us up, their load goes to orange", [("blue is calling", "goods_blue at orange")]),
])
def test_them_after_a_move_verb_is_the_calling_buildings_goods(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text,want", [
    ("if red calls, bring it to blue", [("red is calling", "goods_red at blue")]),
    ("when red or white calls move it to blue", [("red is calling", "goods_red at blue"),
                                                 ("white is calling", "goods_white at blue")]),
    ("if red calls it goes to blue", [("red is calling", "goods_red at blue")]),
])
def test_it_after_a_call_is_the_callers_goods_a_building_cannot_move(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", ["when red calls, move the red building to blue", "bring it to blue",
                                  "when red calls pick up a passenger and take them to blue"])
def test_a_building_itself_or_a_thing_the_world_lacks_is_never_carried(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("so a couple of things, if white calls their stuff goes to red, if red calls it goes to white",
     [("white is calling", "goods_white at red"), ("red is calling", "goods_red at white")]),
    ("when white calls its goods go to red, when red calls take them to white",
     [("white is calling", "goods_white at red"), ("red is calling", "goods_red at white")]),
])
def test_a_second_condition_after_a_whole_clause_opens_a_clause_of_its_own(drive, text, want):
    assert pairs(drive, text) == want


def test_a_refused_conditional_order_is_never_dropped_as_a_scene(drive):
    # the first sentence cannot be read (two conditions); the second must not stand alone for the message
    text = "so, if white calls, when red calls, their stuff goes to blue. when black calls take it to white"
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text", ["put three mugs in the sink", "close the fridge two times",
                                  "put a few plates in the dishwasher"])
def test_a_count_is_refused_never_dropped(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("radio off pls", [("radio is on", "radio is off")]),
    ("the computer on please", [("computer is off", "computer is on")]),
    ("three things: close the fridge, fridge shut, and the radio off",
     [("fridge is open", "fridge is closed"), ("radio is on", "radio is off")]),
])
def test_a_note_of_the_state_wanted_is_an_order(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", [
    "when red calls take their goods to blue, and when it calls take them to green",
    "when red calls, take its goods to blue and when red calls take its goods to white",
])
def test_an_instruction_that_contradicts_itself_is_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text", [
    "maybe when white calls you could take their goods to red?",
    "when white calls maybe you could take their goods to red",
    "i reckon you could carry white's goods to red whenever white calls",
    "remember, when white calls take their stuff to red",
    "do not forget to take white's goods to red when white calls",
])
def test_a_hedged_request_is_a_request(drive, text):
    assert pairs(drive, text) == [("white is calling", "goods_white at red")]


@pytest.mark.parametrize("text", ["If the tv is on, maybe turn it off.", "maybe the tv is on"])
def test_a_bare_maybe_is_still_a_doubt(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("white and black both go to green when they call",
     [("white is calling", "goods_white at green"), ("black is calling", "goods_black at green")]),
    ("Yellow, white or orange: whenever one of them rings, haul the cargo to red",
     [("yellow is calling", "goods_yellow at red"), ("white is calling", "goods_white at red"),
      ("orange is calling", "goods_orange at red")]),
    ("white and black, when they call: both to green.",
     [("white is calling", "goods_white at green"), ("black is calling", "goods_black at green")]),
    ("Bring to purple whatever the blue and white buildings have, each time they call.",
     [("blue is calling", "goods_blue at purple"), ("white is calling", "goods_white at purple")]),
])
def test_they_call_is_a_call_by_either_of_the_buildings_named(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "white and black: when they call take white's goods to green",  # black's call, white's goods
    "white calls a lot and so does black; when they call take their goods to green",  # not only white
    "when they call, take their goods to green",  # nobody named
])
def test_they_call_that_points_at_no_one_group_is_refused(drive, text):
    assert pairs(drive, text) is None


def test_they_call_after_one_building_is_that_building(drive):
    assert pairs(drive, "Black is a regular. Whenever they call, take their goods to red.") == \
        [("black is calling", "goods_black at red")]


def test_things_that_keep_ending_up_somewhere_is_a_statement_not_an_order(home):
    assert pairs(home, "The book and the paper keep ending up on the bed. When they do, put them on the desk.") == \
        [("book on bed", "book on desk"), ("paper on bed", "paper on desk")]


@pytest.mark.parametrize("text", [
    "put the plate in the cabinet if it's dry",  # a state of the plate this world does not observe
    "if the book is torn, put it on the desk",
    "put the towel on the stove",  # on the hob: the stove holds things inside it
    "put the plate on top of the microwave",
    "put both towels in the closet",  # a count
    "close the closet after breakfast",  # a time
    "if the closet has been open for ages, shut it",  # a duration
    "turn the radio off in a while",
])
def test_what_the_world_cannot_say_is_refused_never_dropped(home, text):
    assert pairs(home, text) is None


def test_a_thing_that_always_ends_up_somewhere_is_a_statement(home):
    assert pairs(home, "The paper always ends up on the bed.") is None
    assert pairs(home, "The paper always ends up on the bed. When it does, put it back where it belongs.") == \
        [("paper on bed", "paper on desk")]


def test_or_actually_takes_back_the_destination(drive):
    assert pairs(drive, "If white calls, take its goods to red, or actually, make that green.") == \
        [("white is calling", "goods_white at green")]


def test_nobody_watching_the_tv_is_the_tvs_own_condition_as_in_the_paper(home):
    # the paper's "If no one is watching the TV, turn it on." (pinned): no one's watching = the goal's default
    assert pairs(home, "If nobody is watching the TV, switch it off.") == [("tv is on", "tv is off")]


@pytest.mark.parametrize("text,want", [
    ("open the closet and put the towel in it", [("closet is closed", "closet is open"),
                                                 ("towel not inside closet", "towel inside closet")]),
    ("put the plate in the microwave and switch it on", [("plate not inside microwave", "plate inside microwave"),
                                                         ("microwave is off", "microwave is on")]),
])
def test_it_after_a_place_is_the_place_when_the_thing_cannot_be_it(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text,want", [
    ("the closet is open again can you shut it", [("closet is open", "closet is closed")]),
    ("ok can you switch the radio off", [("radio is on", "radio is off")]),
    ("if the radio is on can you turn it off", [("radio is on", "radio is off")]),
])
def test_a_request_run_on_after_a_statement_or_an_opener(home, text, want):
    assert pairs(home, text) == want


def test_a_refused_condition_is_never_lost_when_its_thing_is_lent(home):
    # the first sentence is a condition with no action: the second must not keep 'it' and drop the
    # condition (the stop only cuts the condition off from its action: read as one)
    assert pairs(home, "if there's a towel on the bed. put it in the closet.") == [("towel on bed",
                                                                                  "towel inside closet")]


@pytest.mark.parametrize("text,want", [
    ("Put the towel in the closet and the paper on the desk.",
     [("towel not inside closet", "towel inside closet"), ("paper not on desk", "paper on desk")]),
    # once read as towel -> closet and mug -> fridge, the apple dropped
    ("put the towel in the closet, the mug in the sink and the apple in the fridge",
     [("towel not inside closet", "towel inside closet"), ("mug not inside sink", "mug inside sink"),
      ("apple not inside fridge", "apple inside fridge")]),
    ("if the computer is on, put the phone and the paper on the desk",
     [("computer is on", "cellphone on desk and paper on desk")]),
])
def test_a_second_thing_and_its_place_is_a_second_order(home, text, want):
    assert pairs(home, text) == want


def test_each_ellipsis_repeats_the_clause_it_follows_not_the_last_fragment(home):
    assert pairs(home, "switch the tv off, the radio too and the computer as well") == \
        [("tv is on", "tv is off"), ("radio is on", "radio is off"), ("computer is on", "computer is off")]


@pytest.mark.parametrize("text,want", [
    ("put the book back on the bookshelf lol someone left it on the sofa again",
     [("book not on bookshelf", "book on bookshelf")]),
    ("Put the mug back in the cupboard. Somebody forgot it on the desk.",
     [("mug not inside cabinet", "mug inside cabinet")]),
])
def test_what_someone_did_after_the_order_is_a_remark(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text", ["The third time white calls, take its goods to red.",
                                  "the first time white calls take its goods to red",
                                  "when white calls take its goods to red just once"])
def test_an_order_for_one_occurrence_is_refused(drive, text):
    assert pairs(drive, text) is None


@pytest.mark.parametrize("text,want", [
    ("Orange calls, take to white. White calls, take to orange.",
     [("orange is calling", "goods_orange at white"), ("white is calling", "goods_white at orange")]),
    ("if orange calls take it to white if white calls take it to orange",
     [("orange is calling", "goods_orange at white"), ("white is calling", "goods_white at orange")]),
    ("Hi,\n\nI hope you are well. Going forward, whenever orange calls, could you take its goods to white?\n\n"
     "Kind regards,\nSam", [("orange is calling", "goods_orange at white")]),
])
def test_terse_run_on_and_letter_forms_in_the_delivery_world(drive, text, want):
    assert pairs(drive, text) == want


def test_a_verb_with_no_object_is_no_delivery_when_it_only_drives(drive):
    assert pairs(drive, "when orange calls drive to white") is None


@pytest.mark.parametrize("text", [
    # found by a reviewer of this session's rules; each was once a silent wrong reading
    "the towel is in the closet and the book on the desk",  # a statement, not two orders
    "I left the towel in the closet and the book on the desk",
    "if the book is on the bed, put it on the desk and the paper on the bookshelf",  # no condition for the paper
    "Not allowed:\n- book on the bed",
    "Never:\n- leave the radio on\n- put the book on the bed",
    "towel, book -> closet",
    "the closet was open could you close the fridge",
    "perhaps you could shut the closet or leave it",
    "remember, the closet was open",
])
def test_shapes_a_reviewer_found_are_refused(home, text):
    assert pairs(home, text) is None


@pytest.mark.parametrize("text,want", [
    ("When the radio is on:\n- switch off the tv\n- close the closet",
     [("radio is on", "tv is off and closet is closed")]),
    ("Avoid:\n- radio on", [("radio is on", "radio is off")]),
    ("When the radio is on\nswitch off the tv\nclose the closet", [("radio is on", "tv is off and closet is closed")]),
    ("the towel is on the bed can you put the book on the desk", [("book not on desk", "book on desk")]),
])
def test_a_condition_over_its_lines_and_a_statement_about_another_thing(home, text, want):
    assert pairs(home, text) == want


def test_it_after_a_vehicle_is_the_vehicle_not_the_goods(drive):
    assert pairs(drive, "when white calls, take the truck and drive it to red") is None
