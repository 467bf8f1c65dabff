import pytest

from exrap_drive.core.interpreter import GrammarInterpreter
from exrap_drive.core.retrieval import LexicalEncoder
from exrap_drive.core.types import Fact
from exrap_drive.errors import GroundingError
from home_sim.catalog import ALFRED_INSTRUCTIONS, VIRTUALHOME_INSTRUCTIONS

F = Fact
# Table 6, in order: (condition, goal) as this project grounds them.
VH_EXPECTED = [
    (F("tv", "is", "off"), F("tv", "is", "on")),
    (F("apple", "on", "desk", True), F("apple", "on", "desk")),
    (F("book", "on", "sofa", True), F("book", "on", "sofa")),
    (F("dishwasher", "is", "closed"), F("dishwasher", "is", "open")),
    (F("microwave", "is", "closed"), F("microwave", "is", "open")),
    (F("stove", "is", "closed"), F("stove", "is", "open")),
    (F("mug", "on", "coffeetable", True), F("mug", "on", "coffeetable")),
    (F("plate", "inside", "microwave", True), F("plate", "inside", "microwave")),
    (F("towel", "inside", "washingmachine", True), F("towel", "inside", "washingmachine")),
    (F("towel", "inside", "closet", True), F("towel", "inside", "closet")),
    (F("computer", "is", "off"), F("computer", "is", "on")),
    (F("cabinet", "is", "open"), F("cabinet", "is", "closed")),
    (F("book", "on", "bookshelf", True), F("book", "on", "bookshelf")),
    (F("stove", "is", "off"), F("stove", "is", "on")),
    (F("paper", "inside", "cabinet", True), F("paper", "inside", "cabinet")),
    (F("mug", "inside", "microwave", True), F("mug", "inside", "microwave")),
    (F("radio", "is", "off"), F("radio", "is", "on")),
    (F("plate", "inside", "dishwasher", True), F("plate", "inside", "dishwasher")),
    (F("microwave", "is", "off"), F("microwave", "is", "on")),
]
ALFRED_EXPECTED = {
    "If your computer stays on, turn it off.": (F("computer", "is", "on"), F("computer", "is", "off")),
    "If your microwave is on and spinning, turn it off.": (F("microwave", "is", "on"), F("microwave", "is", "off")),
    "If the alarmclock is on alone, turn it off": (F("alarmclock", "is", "on"), F("alarmclock", "is", "off")),
    "If you see towels, put them in the sink.": (F("towel", "inside", "sink", True), F("towel", "inside", "sink")),
    "If you have an apple somewhere, bring it to your coffeetable.":
        (F("apple", "on", "coffeetable", True), F("apple", "on", "coffeetable")),
}


@pytest.fixture
def interp(vocab):
    return GrammarInterpreter(vocab, LexicalEncoder([f"{e} {d}" for e, d in vocab.descriptions.items()]))


@pytest.mark.parametrize("sentence,expected", list(zip(VIRTUALHOME_INSTRUCTIONS, VH_EXPECTED)))
def test_table6_sentence_wise(interp, sentence, expected):
    ((cond, goal),) = interp.parse(sentence)
    assert (cond, goal[0]) == expected


@pytest.mark.parametrize("sentence", ALFRED_INSTRUCTIONS)
def test_table7_grounds(interp, sentence):
    pairs = interp.parse(sentence)
    assert len(pairs) == 1
    if sentence in ALFRED_EXPECTED:
        cond, goal = pairs[0]
        assert (cond, goal[0]) == ALFRED_EXPECTED[sentence]


def test_summarized_instructions(interp):
    pairs = interp.parse("If the TV is off, turn it on, and if the radio is off, turn it on too.")
    assert [(c, g[0]) for c, g in pairs] == [(F("tv", "is", "off"), F("tv", "is", "on")),
                                             (F("radio", "is", "off"), F("radio", "is", "on"))]
    pairs = interp.parse("If the TV or the radio is off, turn them on.")
    assert [(c, g[0]) for c, g in pairs] == [(F("tv", "is", "off"), F("tv", "is", "on")),
                                             (F("radio", "is", "off"), F("radio", "is", "on"))]
    result = interp.interpret(["Always leave the stove open; the mug should always be on the coffeetable."])
    assert [e.goal[0] for e in result.executions] == [F("stove", "is", "open"), F("mug", "on", "coffeetable")]
    assert [q.index for q in result.queries] == [0, 1]  # C(q_j) = e_j


def test_object_ambiguation(interp):
    ((cond, goal),) = interp.parse("If you see something to read lying around, bring it to the sofa.")
    assert goal[0] == F("book", "on", "sofa")


def test_ungroundable_instruction_names_it(interp):
    with pytest.raises(GroundingError) as err:
        interp.parse("If the unicorn sings, dance a little.")
    assert "If the unicorn sings, dance a little." in str(err.value)
    assert "action" in str(err.value)
    with pytest.raises(GroundingError):
        interp.parse("   ")


def test_drive_style_delivery():
    from exrap_drive.core.types import Vocabulary

    v = Vocabulary(agent="ego", entities=("green", "red"), exclusive_groups=(frozenset({"calling", "idle"}),),
                   object_types={"green building": "green", "red building": "red"},
                   state_words={"calls": "calling"}, place_relation={"green": "at", "red": "at"},
                   cargo_of={"green": "goods_green", "red": "goods_red"},
                   location_relations={"at": "source"})
    ((cond, goal),) = GrammarInterpreter(v).parse(
        "If the green building calls, load the goods from the green building to the red building")
    assert cond == F("green", "is", "calling") and goal[0] == F("goods_green", "at", "red")
