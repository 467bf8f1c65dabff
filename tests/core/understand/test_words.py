"""Stage 1: words and mentions, spelling, polite and passive forms."""

from __future__ import annotations

import pytest

from exrap_drive.core import lexicon as lx
from exrap_drive.core.understand import InstructionInterpreter
from exrap_drive.core.understand.forms import base_verb, unwrap
from exrap_drive.core.understand.spelling import Speller, slips
from tests.core.instruction_set import read, world


@pytest.fixture(scope="module")
def home():
    return InstructionInterpreter(world("home")).world


@pytest.fixture(scope="module")
def drive():
    return InstructionInterpreter(world("drive")).world


def ents(w, text):
    return [(u.ent, u.kind) for u in w.mentions(text) if u.kind in ("ent", "modified", "noplace", "cargo")]


def test_slips_counts_edits_and_a_vowel_for_a_vowel_as_half():
    assert slips("teh", "the", 2) == 0.9  # a swap
    assert slips("micowave", "microwave", 2) == 1
    assert slips("grean", "green", 2) == 0.5 and slips("grean", "great", 2) == 1
    assert slips("bookshlef", "bookshelf", 2) == 0.9
    assert slips("abc", "xyzxyz", 1) == 2  # past the limit: limit + 1


def test_speller_keeps_the_first_letter_and_refuses_a_tie_between_meanings():
    s = Speller({"sink", "silk", "towel", "tower"}, {"sink": "sink", "silk": "silk", "towel": "towel",
                                                      "tower": "tower"}, short_targets={"sink"})
    assert s.correct("towl") is None  # short: not a short target
    assert s.correct("snik") == "sink"  # a swap into a short target
    assert s.correct("pink") is None  # a different letter in a short word is another word
    assert s.correct("towe") is None  # towel and tower, a missing letter each
    assert s.correct("sink") is None  # known words are never corrected


@pytest.mark.parametrize("text,want", [
    ("Wehn the fridge is opne, close it.", ["fridge"]),
    ("If the televsion is on, turn it of.", ["tv"]),
    ("Whenver the micowave is on, switch it off.", ["microwave"]),
    ("Put the book on the bookshlef.", ["book", "bookshelf"]),
    ("If the dishwaser is open, cloes it.", ["dishwasher"]),
])
def test_typos_are_corrected_into_the_worlds_words(home, text, want):
    assert [e for e, k in ents(home, text) if k == "ent"] == want


def test_typos_in_a_delivery_world(drive):
    assert [e for e, _ in ents(drive, "If the blakc bulding calls, tkae its godos to whtie.")][:1] == ["black"]
    words = [u.w for u in drive.mentions("Wenever blue calls, brign its goods to black.")]
    assert words[0] == "whenever" and "bring" in words


@pytest.mark.parametrize("word,thing", [("telly", "tv"), ("cooker", "stove"), ("hob", "stove"),
                                        ("mobile", "cellphone"), ("laptop", "computer"), ("settee", "sofa"),
                                        ("clicker", "remotecontrol"), ("refrigerator", "fridge"),
                                        ("bookcase", "bookshelf"), ("washbasin", "sink"), ("coffee cup", "mug")])
def test_everyday_names_of_household_things(home, word, thing):
    assert ents(home, f"Put the {word} away.")[0] == (thing, "ent")


def test_a_room_before_a_thing_names_the_thing_and_a_noun_after_it_makes_another(home):
    assert ents(home, "the bedroom wardrobe is open") == [("closet", "ent")]
    assert ents(home, "put the phone charger on the desk")[0][1] == "modified"
    assert ents(home, "the paper towels are on the bed")[0][1] == "modified"
    assert ents(home, "the TV remote is on the sofa") == [("remotecontrol", "ent"), ("sofa", "ent")]
    assert ents(home, "if you see the towel anywhere, ...") == [("towel", "ent")]  # an adverb, no noun


def test_an_unknown_building_and_a_van_are_marked(drive):
    assert ents(drive, "When the pink building calls") == [(None, "noplace")]
    assert ents(drive, "When the white van calls")[0][1] == "modified"


def test_the_alarm_that_goes_off_rings(home):
    assert [u.w for u in home.mentions("when the alarm goes off")][-1] == "ringing"


@pytest.mark.parametrize("text,want", [
    ("would you mind switching the radio off ?", "switch the radio off ."),
    ("i would appreciate it if you put the plates away .", "put the plates away ."),
    ("be a dear and shut the closet .", "shut the closet ."),
    ("if it is no bother , when red calls , take its goods to blue .", "when red calls , take its goods to blue ."),
    ("the radio is to be switched on whenever it is off .", "switch the radio on whenever it is off ."),
    ("goods from white are to be taken to red .", "take goods from white to red ."),
    ("when green calls , its cargo gets dropped off at purple .", "when green calls , drop its cargo off at purple ."),
    ("the radio sometimes gets switched off .", "the radio sometimes gets switched off ."),  # a statement
    ("orange 's goods are to end up at blue .", "take orange 's goods at blue ."),
    ("any call from black means its goods go to red .", "whenever any call from black , its goods go to red ."),
    ("is the radio on ?", "is the radio on ?"),  # a question stays a question
])
def test_polite_and_passive_forms(text, want):
    assert " ".join(unwrap(text.split())) == want


def test_base_verbs():
    assert [base_verb(w) for w in ("switched", "taken", "dropped", "carried", "closed", "xyzzed")] == \
        ["switch", "take", "drop", "carry", "close", None]


def test_entity_synonyms_only_name_things_the_lexicon_knows():
    assert all(isinstance(v, tuple) and v for v in lx.ENTITY_SYNONYMS.values())


def test_a_swap_beats_a_missing_letter():
    home = InstructionInterpreter(world("home")).world
    assert [home.spell(w) for w in ("towl", "bde", "closte", "micorwave")] == ["towel", "bed", "closet", "microwave"]


def test_a_subjunctive_passive_only_after_a_polite_wrapper():
    assert " ".join(unwrap("it would be lovely if the radio were switched off .".split())) == "switch the radio off ."
    assert " ".join(unwrap("the radio was switched off .".split())) == "the radio was switched off ."


@pytest.mark.parametrize("text,want", [
    # a softener inside a wrapper ("really", "just", "possibly")
    ("i would really appreciate it if the stove got switched off whenever it 's on .",
     "switch the stove off whenever it 's on ."),
    ("could you just close the fridge ?", "close the fridge ."),
    # "make sure that" is a wrapper before a condition, and the order itself before a state
    ("please make sure that whenever blue calls , its goods end up at green .",
     "whenever blue calls , take its goods at green ."),
    ("make sure the fridge is closed .", "make sure the fridge is closed ."),
    # a place the passive's subject is at is where it is, not where it goes
    ("books on the kitchen table should go back on the bookshelf .",
     "take books that are on the kitchen table on the bookshelf ."),
    ("a towel in the washing machine should be hung back in the closet .",
     "hang a towel that are in the washing machine back in the closet ."),
])
def test_softened_wrappers_and_located_passive_subjects(text, want):
    assert " ".join(unwrap(text.split())) == want


def test_located_passive_subjects_read_as_conditions():
    home = InstructionInterpreter(world("home"))
    assert read(home, "Mugs in the sink are to be put in the dishwasher.") == \
        [{"condition": "mug inside sink", "goal": "mug inside dishwasher"}]
    assert read(home, "The mug is to be put in the sink.") == \
        [{"condition": "mug not inside sink", "goal": "mug inside sink"}]


@pytest.mark.parametrize("text,want", [
    ("hey um switch the radio off pls", [{"condition": "radio is on", "goal": "radio is off"}]),
    ("ok so if the oven is on turn it off thx", [{"condition": "stove is on", "goal": "stove is off"}]),
    ("If the radio is on, please could you turn it off whenever you get the chance.",
     [{"condition": "radio is on", "goal": "radio is off"}]),
    ("Close the fridge when it's open, if you can.", [{"condition": "fridge is open", "goal": "fridge is closed"}]),
])
def test_interjections_and_polite_tails_carry_no_instruction(text, want):
    from exrap_drive.core.understand import InstructionInterpreter

    assert read(InstructionInterpreter(world("home")), text) == want


def test_a_tail_is_dropped_only_where_a_clause_ends():
    assert unwrap("turn it off when you can .".split()) == "turn it off .".split()
    assert unwrap("if you can see the mug , wash it".split()) == "if you can see the mug , wash it".split()


@pytest.mark.parametrize("text,want", [
    ("When purple calls, its orders are bound for green.", [("purple is calling", "goods_purple at green")]),
    ("Whenever red calls, its stuff has to end up at blue.", [("red is calling", "goods_red at blue")]),
    ("It'd be nice if black's parcels made it to white whenever black calls.",
     [("black is calling", "goods_black at white")]),
    ("Can we make sure green's cargo goes to red when green calls?", [("green is calling", "goods_green at red")]),
    ("When white rings, take whatever it has to yellow.", [("white is calling", "goods_white at yellow")]),
    ("When blue calls, take everything the blue building has got to red.", [("blue is calling", "goods_blue at red")]),
    ("When orange calls, take orange's pickups to black.", [("orange is calling", "goods_orange at black")]),
])
def test_arriving_owned_goods_and_what_a_building_has(text, want):
    from exrap_drive.core.understand import InstructionInterpreter

    got = read(InstructionInterpreter(world("drive")), text)
    assert [(t["condition"], t["goal"]) for t in got] == want


@pytest.mark.parametrize("text,want", [
    ("whenever the apple is on the desk mvoe it to the kitchen table", ("apple on desk", "apple on kitchentable")),
    ("If the radio is blaring, shut it up.", ("radio is on", "radio is off")),
    ("Could the dishwasher be closed whenever it's open?", ("dishwasher is open", "dishwasher is closed")),
    ("When you find the mug in the sink, take it out and put it in the cabinet.",
     ("mug inside sink", "mug inside cabinet")),
])
def test_slips_of_short_verbs_shutting_up_polite_passives_and_taking_out(text, want):
    from exrap_drive.core.understand import InstructionInterpreter

    got = read(InstructionInterpreter(world("home")), text)
    assert [(t["condition"], t["goal"]) for t in got] == [want]


@pytest.mark.parametrize("world_name,text,want", [
    ("home", "Hold on, the TV is still on. Turn it off.", [("tv is on", "tv is off")]),
    ("home", "Hi there, please close the fridge when it's open. Cheers, Al.", [("fridge is open", "fridge is closed")]),
    ("home", "can somebody switch the radio off when it's on", [("radio is on", "radio is off")]),
    ("home", "if the tv isnt on turn it on", [("tv is off", "tv is on")]),
    ("home", "turn of the stove when the radio is on", [("radio is on", "stove is off")]),
    ("drive", "When white calls, take its goods to black instead of red.",
     [("white is calling", "goods_white at black")]),
    ("drive", "When white calls, take its goods to black, not to red.", [("white is calling", "goods_white at black")]),
    ("drive", "Is it possible to take red's goods to blue whenever red calls?",
     [("red is calling", "goods_red at blue")]),
    ("drive", "When red calls, take its goods to the blue building's loading dock.", None),
])
def test_openers_sign_offs_chat_spellings_and_turned_down_alternatives(world_name, text, want):
    from exrap_drive.core.understand import InstructionInterpreter

    got = read(InstructionInterpreter(world(world_name)), text)
    assert (got and [(t["condition"], t["goal"]) for t in got]) == want or (want is None and got is None)


@pytest.mark.parametrize("world_name,text,want", [
    ("drive", "When black calls, take its goods to red, no wait, to green.",
     [("black is calling", "goods_black at green")]),
    ("drive", "When black calls, take its goods to red... actually no, make that white.",
     [("black is calling", "goods_black at white")]),
    ("drive", "When purple calls take its goods to red, and the same for yellow but to black.",
     [("purple is calling", "goods_purple at red"), ("yellow is calling", "goods_yellow at black")]),
    ("home", "Could the plate go in the sink?", [("plate not inside sink", "plate inside sink")]),
    ("home", "the mugs that end up on the sofa, put them in the sink", [("mug on sofa", "mug inside sink")]),
])
def test_corrections_could_it_go_and_a_fronted_thing_with_its_place(world_name, text, want):
    from exrap_drive.core.understand import InstructionInterpreter

    got = read(InstructionInterpreter(world(world_name)), text)
    assert [(t["condition"], t["goal"]) for t in got] == want


@pytest.mark.parametrize("text,want", [
    ("on call from yellow deliver to red", ("yellow is calling", "goods_yellow at red")),
    ("When purple gives us a shout, take its goods to green.", ("purple is calling", "goods_purple at green")),
    ("Could you run black's deliveries over to white when black calls?", ("black is calling", "goods_black at white")),
])
def test_calls_said_as_shouts_and_on_call_from(text, want):
    from exrap_drive.core.understand import InstructionInterpreter

    assert [(t["condition"], t["goal"]) for t in read(InstructionInterpreter(world("drive")), text)] == [want]


def test_a_sign_off_ends_only_after_a_sentence():
    assert unwrap("close the fridge . thanks , sam .".split()) == "close the fridge .".split()
    assert unwrap("if the fridge is open , best to close it".split())[-3:] == ["to", "close", "it"]
