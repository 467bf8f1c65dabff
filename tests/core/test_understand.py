"""The embedded interpreter: the sentence set, the pinned readings, refusals and speed."""

from __future__ import annotations

import json

import pytest

from exrap_drive.core.types import Fact
from exrap_drive.core.understand import InstructionInterpreter, Refusal
from exrap_drive.envs.sumo.delivery import DRIVE_INSTRUCTION_SETS
from home_sim.catalog import ALFRED_INSTRUCTIONS, VIRTUALHOME_INSTRUCTIONS
from tests.core.instruction_set import (
    DATA,
    bench,
    interpreters,
    load,
    load_contradictions,
    read,
    score,
    score_contradictions,
    world,
)

PINNED = json.loads((DATA / "pinned_interpretations.json").read_text())


@pytest.fixture(scope="module")
def interps():
    return interpreters()


def test_the_sentence_set_is_what_was_asked_for():
    rows = load()
    assert len(rows) >= 150
    assert sum(bool(r.get("refuse")) for r in rows) >= 20
    assert {"home", "drive"} <= {r["world"] for r in rows}
    test, tune = load("test"), load("tune")
    assert len(test) + len(tune) == len(rows) and len(test) >= 100 and len(tune) >= 100
    assert sum(bool(r.get("refuse")) for r in test) >= 20
    assert not {r["instruction"] for r in test} & {r["instruction"] for r in tune}
    # a paraphrase (another sentence) of every built-in instruction
    readings: dict[tuple, set[str]] = {}
    for r in rows:
        for t in r.get("tasks", ()):
            readings.setdefault((r["world"].split("-")[0], t["condition"], t["goal"]), set()).add(r["instruction"])
    for name, pinned in PINNED.items():
        w = "drive" if name == "drive" else "home"
        for p in pinned:
            (t,) = p["tasks"]
            others = readings.get((w, t["condition"], t["goal"]), set()) - {p["instruction"]}
            assert others, f"no paraphrase of {p['instruction']!r} in the set"


@pytest.mark.slow
def test_test_half_accuracy_and_no_silent_misread(interps):
    s = score(load("test"), interps)
    wrong = [(r["instruction"], got) for r, got in s["wrong"]]
    print(f"test half: {s['right']}/{s['n']} right ({100 * s['accuracy']:.1f}%), {len(s['misread'])} misread")
    assert not s["misread"], wrong
    assert s["accuracy"] >= 0.95, wrong


def test_the_new_set_is_what_was_asked_for():
    rows = load("new")
    assert len(rows) >= 150 and {r["split"] for r in rows} == {"new"}
    assert sum(bool(r.get("refuse")) for r in rows) >= 20 and {"home", "drive"} <= {r["world"] for r in rows}
    assert not {r["instruction"] for r in rows} & {r["instruction"] for r in load("all")}
    pairs = load_contradictions()
    assert sum(r["contradiction"] for r in pairs) >= 5 and sum(not r["contradiction"] for r in pairs) >= 5


@pytest.mark.slow
def test_new_set_accuracy_and_no_silent_misread(interps):
    """Issue 22's set (synonyms, typos, polite, passive, ellipsis, context, places as conditions,
    modifiers, unobservable conditions): 117/271 on first sight, 253/271 after."""
    s = score(load("new"), interps)
    wrong = [(r["instruction"], got) for r, got in s["wrong"]]
    assert not s["misread"], [(r["instruction"], got) for r, got in s["misread"]]
    assert s["accuracy"] >= 0.9, wrong


@pytest.mark.slow
def test_a_set_written_after_the_changes_reads_without_a_silent_misread(interps):
    """149 sentences written blind after issue 22's changes, by someone who had read neither the
    interpreter nor the earlier sets (a 150th, already in the new set, left out): 125/149 (83.9%)
    and 3 silent misreads on first sight; the fixes it prompted are general rules (see the
    commits), not its sentences."""
    rows = load("held26")
    assert len(rows) == 149 and {r["split"] for r in rows} == {"held26"}
    assert not {r["instruction"] for r in rows} & {r["instruction"] for r in load("all") + load("new")
                                                   if r["split"] != "held26"}
    s = score(rows, interps)
    assert not s["misread"], [(r["instruction"], got) for r, got in s["misread"]]
    assert s["accuracy"] >= 0.88, [(r["instruction"], got) for r, got in s["wrong"]]


@pytest.mark.slow
def test_a_fourth_blind_set_reads_without_a_silent_misread(interps):
    """150 harder sentences (chat style, typos, telegraphic orders, two or three phenomena at
    once; 56 to refuse) written blind in session 11 by someone who had read neither the
    interpreter nor the earlier sets: 104/150 (69.3%) and 12 silent misreads on first sight
    (105 and 11 under the sets' convention of one task for one condition's goals, to which three
    rows were relabelled; see their "revised")."""
    rows = load("held27")
    assert len(rows) == 150 and {r["split"] for r in rows} == {"held27"}
    assert not {r["instruction"] for r in rows} & {r["instruction"] for r in load("every") if r["split"] != "held27"}
    s = score(rows, interps)
    assert not s["misread"], [(r["instruction"], got) for r, got in s["misread"]]
    assert s["accuracy"] >= 0.9, [(r["instruction"], got) for r, got in s["wrong"]]


@pytest.mark.slow
def test_a_fifth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences (phone, dictation, notes, emails; 53 to refuse) written blind in session 11
    after the fourth set's changes, by someone who had read neither the interpreter nor the sets:
    110/150 (73.3%) and 7 silent misreads on first sight; the fixes it prompted are general rules."""
    rows = load("held28")
    assert len(rows) == 150 and {r["split"] for r in rows} == {"held28"}
    assert not {r["instruction"] for r in rows} & {r["instruction"] for r in load("every") if r["split"] != "held28"}
    s = score(rows, interps)
    assert not s["misread"], [(r["instruction"], got) for r, got in s["misread"]]
    assert s["accuracy"] >= 0.88, [(r["instruction"], got) for r, got in s["wrong"]]


def _blind(split: str, n: int, interps, floor: float) -> None:
    rows = load(split)
    assert len(rows) == n and {r["split"] for r in rows} == {split}
    assert not {r["instruction"] for r in rows} & {r["instruction"] for r in load("every") if r["split"] != split}
    s = score(rows, interps)
    assert not s["misread"], [(r["instruction"], got) for r, got in s["misread"]]
    assert s["accuracy"] >= floor, [(r["instruction"], got) for r, got in s["wrong"]]


@pytest.mark.slow
def test_a_sixth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences (speech-to-text, non-native English, idioms, hedges, run-ons) written blind in
    session 12: 100/150 (66.7%), 5 silent misreads on first sight (at f6838c5)."""
    _blind("held29", 150, interps, 0.85)


@pytest.mark.slow
def test_a_seventh_blind_set_reads_without_a_silent_misread(interps):
    """Notes, lists, arrows, abbreviations, emoji, written blind in session 12: 111/150 (74.0%), 7
    silent misreads and a crash on first sight (at f6838c5); three rows that repeat held29 removed."""
    _blind("held30", 147, interps, 0.95)


@pytest.mark.slow
def test_an_eighth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of every style, 45 to refuse, written blind in session 13: 114/150 (76.0%), 8
    silent misreads on first sight (at 7fe5296)."""
    _blind("held31", 150, interps, 0.91)


@pytest.mark.slow
def test_a_ninth_blind_set_reads_without_a_silent_misread(interps):
    """120 sentences, many of them traps, written blind in session 13: 81/120 (67.5%), 3 silent
    misreads on first sight (at 0e3dbb5); four rows that repeat earlier sets removed."""
    _blind("held32", 116, interps, 0.84)


@pytest.mark.slow
def test_a_tenth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of every style, 42 to refuse, written blind in session 14: 102/150 (68.0%), 2
    silent misreads on first sight (at 7962996); 106/146 (72.6%) after eight no-call deliveries were
    relabelled to the sets' refusal and four rows that repeat earlier sets were removed."""
    _blind("held33", 146, interps, 0.91)


@pytest.mark.slow
def test_an_eleventh_blind_set_reads_without_a_silent_misread(interps):
    """120 harder sentences (rambling, carried subjects, restarts, vice versa, homophones, no
    spaces, dialect), 35 to refuse, written blind in session 14 after held33's changes: 69/119
    (58.0%), 3 silent misreads on first sight (at 8eb8430); one row that repeats the first set
    removed."""
    _blind("held34", 119, interps, 0.75)


@pytest.mark.slow
def test_a_twelfth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of the issue's kinds, 45 to refuse, written blind in session 15: 124/150
    (82.7%), 2 silent misreads on first sight (at 08e3401); two rows that repeat earlier sets
    removed (122/148 on first sight)."""
    _blind("held35", 148, interps, 0.97)


@pytest.mark.slow
def test_a_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of the issue's kinds by a varied crowd of writers, 45 to refuse, written blind
    at the start of session 15 and kept sealed until its end: 113/150 (75.3%), 3 silent misreads
    before the session (08e3401), 117/150 (78.0%), 4 silent misreads on first sight of the
    session's rules (7717429); eight rows that repeat earlier sets removed (105/142 and 109/142)."""
    _blind("held36", 142, interps, 0.83)


@pytest.mark.slow
def test_a_thirteenth_blind_set_reads_without_a_silent_misread(interps):
    """150 harder sentences (rushed, chatty, unsure, non-native; tempting refusals), 46 to refuse,
    written blind in session 15 after held35's changes: 109/150 (72.7%), 3 silent misreads on first
    sight (at fec51bb); 110/150 and 2 after one row was relabelled to the issue's set ("blaring" is
    on)."""
    _blind("held37", 150, interps, 0.90)


def test_no_contradiction_is_accepted(interps):
    s = score_contradictions(load_contradictions(), interps)
    assert not s["misread"], [r["instructions"] for r, _ in s["misread"]]
    assert s["right"] >= s["n"] - 2


@pytest.mark.slow
def test_tuning_half_has_no_silent_misread(interps):
    s = score(load("tune"), interps)
    assert not s["misread"], [(r["instruction"], got) for r, got in s["misread"]]


@pytest.mark.parametrize("table,instructions", [("virtualhome", VIRTUALHOME_INSTRUCTIONS),
                                                ("alfred", ALFRED_INSTRUCTIONS),
                                                ("drive", DRIVE_INSTRUCTION_SETS["drive"])])
def test_paper_and_builtin_instructions_read_as_before(table, instructions):
    """Tables 6 and 7 and the 16 delivery instructions, recorded before the interpreter changed."""
    pinned = PINNED[table]
    assert [p["instruction"] for p in pinned] == list(instructions)
    interp = InstructionInterpreter(world("drive" if table == "drive" else "home"))
    for p in pinned:
        assert read(interp, p["instruction"]) == p["tasks"], p["instruction"]


def test_the_issue_examples():
    home, drive = InstructionInterpreter(world("home")), InstructionInterpreter(world("drive"))
    F = Fact
    assert drive.parse("Should the green building call, bring its goods over to the blue building.") == \
        [(F("green", "is", "calling"), (F("goods_green", "at", "blue"),))]
    assert drive.parse("Whenever the blue building is calling, pick up its goods and drop them at the "
                       "yellow building.") == [(F("blue", "is", "calling"), (F("goods_blue", "at", "yellow"),))]
    assert home.parse("Switch the radio on whenever it is off.") == \
        [(F("radio", "is", "off"), (F("radio", "is", "on"),))]
    assert home.parse("Make sure the cupboard is shut if someone leaves it open.") == \
        [(F("cabinet", "is", "open"), (F("cabinet", "is", "closed"),))]
    assert home.parse("Don't ever turn the TV on.") == [(F("tv", "is", "on"), (F("tv", "is", "off"),))]
    assert drive.parse("If the orange building requests a pickup, deliver its goods to the green building.") == \
        [(F("orange", "is", "calling"), (F("goods_orange", "at", "green"),))]
    assert drive.parse("Once the black building calls, haul the goods from black to orange.") == \
        [(F("black", "is", "calling"), (F("goods_black", "at", "orange"),))]
    assert drive.parse("If the green or the red building calls, bring its goods to the blue building.") == \
        [(F("green", "is", "calling"), (F("goods_green", "at", "blue"),)),
         (F("red", "is", "calling"), (F("goods_red", "at", "blue"),))]


@pytest.mark.slow
@pytest.mark.parametrize("sentence,needle", [
    ("If the green building calls, ignore it.", "no action"),
    ("Should the green building call, move the green building to the blue building.", "cannot be moved"),
    ("Make the red building call.", "calls on its own"),
    ("Whenever the purple building calls, drive to the purple building.", "not a task"),
])
def test_refusals_say_why_and_show_the_closest_readings(sentence, needle):
    with pytest.raises(Refusal) as err:
        InstructionInterpreter(world("drive")).parse(sentence)
    assert needle in str(err.value) and sentence in str(err.value)
    assert "did you mean" in str(err.value) and err.value.suggestions
    if "blue" in sentence:
        assert (Fact("green", "is", "calling"), (Fact("goods_green", "at", "blue"),)) in err.value.suggestions


@pytest.mark.slow
def test_refusing_the_impossible_in_the_household():
    home = InstructionInterpreter(world("home"))
    for sentence, needle in [("Open the TV.", "tv cannot be open"), ("Put the fridge on the bed.", "cannot be carried"),
                             ("If the TV is on, leave it on.", "nothing to do"),
                             ("Feed the cat.", "names 'cat', which is not in this world")]:
        with pytest.raises(Refusal, match=needle):
            home.parse(sentence)


def test_a_network_with_other_building_names():
    d = InstructionInterpreter(world("drive-colours"))
    assert read(d, "Whenever crimson rings, haul its cargo to gold.") == \
        [{"condition": "crimson is calling", "goal": "goods_crimson at gold"}]
    assert read(d, "If the green building calls, take its goods to gold.") is None


def test_the_lm_path_falls_back_to_the_embedded_reading_of_the_words_people_use(tmp_path):
    """--lm with a model whose JSON does not ground: the embedded interpreter reads the sentence."""
    from exrap_drive.reasoners.cache import CallCache
    from exrap_drive.reasoners.lm import LMReasoner

    class Answers:
        backend, model = "test", "no-json"

        def generate(self, prompt, max_new_tokens):
            return "I would rather not say.", 1

    r = LMReasoner(Answers(), world("home"), CallCache(tmp_path / "c.sqlite"))
    q = r.interpret(["Wehn the telly's been left on, would you mind switching it off?"])
    assert q.queries[0].fact == Fact("tv", "is", "on") and q.executions[0].goal == (Fact("tv", "is", "off"),)


def test_lm_readings_are_checked_against_the_skills():
    d = InstructionInterpreter(world("drive"))
    d.check("x", Fact("green", "is", "calling"), (Fact("goods_green", "at", "red"),))
    with pytest.raises(Refusal, match="no skill makes green calling"):
        d.check("x", Fact("green", "is", "idle"), (Fact("green", "is", "calling"),))
    with pytest.raises(Refusal):
        d.check("x", Fact("blue", "is", "calling"), (Fact("blue", "at", "yellow"),))


@pytest.mark.slow
def test_twenty_instructions_embed_few_texts():
    """The time of 20 instructions is the encoder's: `python -m tests.core.instruction_set bench`
    prints it. What this pins is what decides it, and does not flake: from an empty vector cache
    a spread of the test half (refusals, whose suggestions cost the most, included) embeds few
    texts (101, all alone, before the prototypes shipped and the suggestions were cut to 12
    ranked in one batch)."""
    dt, alone, batched = bench()
    print(f"20 instructions interpreted in {dt:.3f} s; texts embedded: {alone} alone, {batched} in batches")
    assert alone <= 20 and alone + batched <= 50


@pytest.mark.slow
def test_a_fourteenth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences by a dozen kinds of writer (a parent, a teenager, a dispatcher, a learner of
    English, dictation, ...), 45 to refuse, written blind at the start of session 16: 115/150
    (76.7%), 1 silent misread on first sight (at 9ea32b7); seven rows that repeat earlier sets
    removed (108/143)."""
    _blind("held38", 143, interps, 0.93)


@pytest.mark.slow
def test_a_fifteenth_blind_set_reads_without_a_silent_misread(interps):
    """150 short everyday messages, 47 to refuse, written blind at the start of session 16:
    121/150 (80.7%), 2 silent misreads on first sight (at 9ea32b7); eight rows that repeat earlier
    sets removed (113/142)."""
    _blind("held39", 142, interps, 0.95)


@pytest.mark.slow
def test_a_sixteenth_blind_set_reads_without_a_silent_misread(interps):
    """150 messages by busy, annoyed, chatty or formal writers, many of several sentences, 46 to
    refuse, written blind in session 16 after held38's and held39's changes: 112/150 (74.7%), 1
    silent misread on first sight (at 81c3023); seventeen rows that repeat earlier sets removed
    (95/133)."""
    _blind("held41", 133, interps, 0.83)


@pytest.mark.slow
def test_a_second_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of the issue's kinds, 45 to refuse, written blind at the start of session 16
    and kept sealed until its rules were done: 126/150 (84.0%), 2 silent misreads before the session
    (9ea32b7), 131/150 (87.3%), 2 silent misreads on first sight of the session's rules (ea8bde9);
    eight rows that repeat earlier sets removed (118/142 and 123/142). Its two misreads ('it' after
    two callers, a skill the van lacks before the delivery) were fixed after it was scored."""
    _blind("held40", 142, interps, 0.87)


@pytest.mark.slow
def test_a_seventeenth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences by a dozen kinds of writer, 45 to refuse, written blind at the start of session
    17: 118/150 (78.7%), 1 silent misread on first sight (at 3d806b9); ten rows that repeat earlier
    sets removed (108/140)."""
    _blind("held42", 140, interps, 0.87)


@pytest.mark.slow
def test_an_eighteenth_blind_set_reads_without_a_silent_misread(interps):
    """150 messages of two to five sentences as left in a shared app (context, remarks, questions,
    corrections), 45 to refuse, written blind at the start of session 17: 111/150 (74.0%), 1 silent
    misread on first sight (at 3d806b9); nine rows that repeat earlier sets removed (102/141)."""
    _blind("held43", 141, interps, 0.80)


@pytest.mark.slow
def test_a_nineteenth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of the issue's kinds, 45 to refuse, written blind in session 17 after the first
    rules of the session: 133/150 (88.7%), 2 silent misreads on first sight (the same at 3d806b9);
    eleven rows that repeat earlier sets removed (122/139)."""
    _blind("held45", 139, interps, 0.91)


@pytest.mark.slow
def test_a_third_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of the issue's kinds, 45 to refuse, written blind at the start of session 17 and
    kept sealed until its rules were done: 137/150 (91.3%), 1 silent misread, the same before the
    session (3d806b9) and on first sight of its rules; twelve rows that repeat earlier sets removed
    (125/138). Its misread ('from the table': which table?) was fixed after it was scored."""
    _blind("held44", 138, interps, 0.90)


@pytest.mark.slow
def test_a_fourth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of the issue's kinds, half one line and half two or three sentences, 45 to
    refuse, written blind in session 17 and kept sealed until its rules were done: 112/150 (74.7%)
    before the session (3d806b9), 116/150 (77.3%) on first sight of its rules, 2 silent misreads
    both times; six rows that repeat earlier sets removed (106/144 and 110/144). Its misreads ('make
    me a cup of tea', goods 'ready by noon') were fixed after it was scored."""
    _blind("held46", 144, interps, 0.77)


@pytest.mark.slow
def test_a_twentieth_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences of the issue's kinds, 46 to refuse, written blind at the start of session 18:
    128/150 (85.3%), 2 silent misreads on first sight (f1697b3); 22 rows that repeat earlier sets
    removed (106/128). One row relabelled ('Sorry, I meant green.' after a delivery replaces its
    destination, as eleven rows of earlier sets have it), its other misread ('the phone and the
    remote from the sofa') fixed."""
    _blind("held47", 128, interps, 0.91)


@pytest.mark.slow
def test_a_fifth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences, half one line and half messages of two to four sentences (a question the writer
    answers, a condition or a limit in a later sentence, a correction with its reason, non-native
    word order), 44 to refuse, written blind at the start of session 18 and kept sealed until its
    rules were done: 104/150 (69.3%) before the session (f1697b3), 107/150 (71.3%) on first sight of
    its rules, 1 silent misread both times ('The kids left the towel on the bed again. Can you put
    it back ...': the place was lost); nine rows that repeat earlier sets removed (95/141 at
    f1697b3). The misread was fixed after the set was scored."""
    _blind("held48", 141, interps, 0.71)


@pytest.mark.slow
def test_a_set_of_orders_changed_after_they_are_given_reads_without_a_silent_misread(interps):
    """150 sentences, two thirds messages of two to five sentences whose order changes after it is
    given (a partial retraction, a change of plan, 'leave X, the other one ...', a narrowing, a
    question answered, a remark naming another thing or building), 45 to refuse, written blind at
    the start of session 19: 98/150 (65.3%), 2 silent misreads on first sight (at d5dfd17: '... (not
    by me lol) so could you shut it', 'cud you put the book ... . and the apple ...'); eight rows
    that repeat earlier sets removed (90/142 at d5dfd17)."""
    _blind("held49", 142, interps, 0.81)


@pytest.mark.slow
def test_a_sixth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences, a held-out exam of every kind (one-line orders with slang and slips; polite,
    passive, elliptical and list orders; messages where context matters), 48 to refuse, written
    blind at the start of session 19 and kept sealed until its rules were done: 125/150 (83.3%)
    before the session (d5dfd17), 124/150 (82.7%) on first sight of its rules, 2 silent misreads
    both times ('Put the towel back and the other one on the desk': both to the desk; 'About the
    book: it's on the kitchen table again. Put it back.': the place lost); thirteen rows that
    repeat earlier sets removed. The misreads and the one row the rules broke ('The red building is
    the one by the river. When it calls, ...') were fixed after the set was scored."""
    _blind("held50", 137, interps, 0.82)


@pytest.mark.slow
def test_a_seventh_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 sentences, a held-out exam of every kind written as different people would (a tired
    parent, a teenager, a dispatcher, an elderly user, a non-native speaker, a programmer), 47 to
    refuse, written blind at the start of session 20 and kept sealed until its rules were done:
    121/150 (80.7%) with one silent misread before the session (77cd054: 'When the tv is on, close
    the fridge; same with the cabinet.' read as two tasks, not one task of two goals), 122/150
    (81.3%) and no misread on the session's rules; eleven rows that repeat earlier sets removed
    (110/139 before, 111/139 on the rules, 112/139 after a last fix)."""
    _blind("held51", 139, interps, 0.79)


@pytest.mark.slow
def test_an_eighth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 messages from real situations (a parent texting from work, a grandparent dictating, a
    dispatcher's shift notes), the order among greetings, reasons, times and counts said in
    passing, 45 to refuse, written blind at the start of session 21: 125/150 (83.3%) with two
    silent misreads before the session (b0cc95d: a scene's place lost, 'Anyway the remote is on
    the sofa. Stick it back ...' and 'Please robot, the plate it is on the sofa. ...'); its refusals
    were then read and their kinds made general; eleven rows that repeat earlier sets removed
    (115/139 before the session, 131/139 after)."""
    _blind("held52", 139, interps, 0.93)


@pytest.mark.slow
def test_a_ninth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 rows written blind in session 21 after held52's rules (an even exam in many voices, 31
    traps that look readable): 116/150 (77.3%) and no misread on first sight (f1087b2; 114/150 with
    one misread at the session start, b0cc95d); fifteen rows that repeat earlier sets removed
    (99/135 at the session start, 120/135 after its refusals' kinds were made general)."""
    _blind("held53", 135, interps, 0.88)


@pytest.mark.slow
def test_a_tenth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 messages as they really arrive (voice transcripts with fillers, a teenager's texts, a
    non-native speaker, an elderly writer, shift notes, forwarded notes, small talk before the
    order), 46 to refuse, written blind at the start of session 22: 103/150 (68.7%) with three
    silent misreads at the session start (3ed0e43: a story's place lost, 'turn on the radio wait no
    the tv turn on the tv' read as both, 'the heavy boxes' read as all the goods); one row that
    repeats an earlier set removed (102/149 at the session start, 136/149 after its refusals' kinds
    were made general)."""
    _blind("held54", 149, interps, 0.91)


@pytest.mark.slow
def test_an_eleventh_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 rows of an even exam of how people say things (synonyms, typos, politeness, passives,
    ellipsis, pronouns, 'the other one', corrections, lists), 46 to refuse, written blind at the
    start of session 22: 122/150 (81.3%) with five misreads at the session start (3ed0e43), three of
    them real (an em-dash correction read as both orders, 'Bring me the remote, I'm on the couch'
    read as a move to the sofa, 'when black calls and the parcels are light' with the condition
    dropped) and two the labels' conventions, relabelled to the sets' ones (an elliptical 'and the radio too' under a
    condition repeats the clause for the radio, its condition included; the buildings' tasks in the
    world's order); eight rows that repeat earlier sets removed (116/142 at the session start,
    135/142 after)."""
    _blind("held55", 142, interps, 0.95)


@pytest.mark.slow
def test_a_twelfth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 messages of one week in a household and a delivery firm (ten people, each with a way of
    writing: a grandparent who dictates, a lodger learning English, a formal manager, a dispatcher's
    mentor), 46 to refuse, written blind in session 22 and scored once, after the session's first
    rules (2bbc22a's, uncommitted then) and at its start (3ed0e43): 88/150 (58.7%) with two silent
    misreads both times ('the remote control is on the bed again I keep losing it put it where it
    lives please' read as a move to the bed; a correction with its reason, '— no hang on, it's clean,
    put it in the cupboard', dropped); one row that repeats an earlier set removed (87/149 at the
    start, 118/149 after its refusals' kinds were made general)."""
    _blind("held56", 149, interps, 0.79)


@pytest.mark.slow
def test_a_thirteenth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 rows of words the robot was never told (regional names, slang, descriptions, group
    words, misspellings, a learner's words; for drive the ways a building calls and its goods are
    named), 47 to refuse, written blind at the start of session 23: 102/150 (68.0%) with two
    misreads at the session start (0c2d494), both the labels' conventions, relabelled to the sets'
    ones ('the dishes' is the plate; something read is the book); two rows that repeat earlier sets
    removed (130/148 after its refusals' kinds were made general)."""
    _blind("held57", 148, interps, 0.87)


@pytest.mark.slow
def test_a_fourteenth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 rows of the grammar of longer instructions (conditions first or last, 'unless', 'as soon
    as', chains of 'then', 'after that', 'before you', several things in one order, pronouns across
    sentences, 'both', 'each', passives, ellipsis, rules for drive in one message), 45 to refuse,
    written blind at the start of session 23: 104/150 (69.3%) with two silent misreads at the
    session start (0c2d494: an unknown colour in a list of callers dropped, 'its' after two callers
    joined by 'and' read for each); three rows that repeat earlier sets removed (129/147 after its
    refusals' kinds were made general)."""
    _blind("held58", 147, interps, 0.87)


@pytest.mark.slow
def test_a_fifteenth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 rows as 75 near twins (a word, a negation, a correction, a colour, a call condition, an
    'it' that differs between the two), 46 to refuse, written blind at the start of session 23:
    138/150 (92.0%) with four misreads at the session start (0c2d494), one real (a building's own
    goods while it is not calling, read) and three the labels' conventions, relabelled to the sets'
    ones (an alarm clock that rings is on; the buildings' tasks in the world's order); three rows
    that repeat earlier sets removed (147/147 after)."""
    _blind("held59", 147, interps, 0.99)


@pytest.mark.slow
def test_a_sixteenth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 rows of the exam a careful reviewer would set (synonyms, misspellings, politeness,
    passives, ellipsis, pronouns, two goals on one thing, where a thing is, several orders; refusals
    with one clear cause each), 45 to refuse, written blind in session 23 after its first rules and
    scored once on them (36f5bc3): 134/150 (89.3%) with one silent misread ('Close everything that's
    open: the fridge, ...' read as opening them), the same count as at the session start (0c2d494);
    eight rows that repeat earlier sets removed (126/142 on first sight, 133/142 after)."""
    _blind("held60", 142, interps, 0.93)


@pytest.mark.slow
def test_a_seventeenth_sealed_blind_set_reads_without_a_silent_misread(interps):
    """150 messages of a month in a retired couple's flat (their children, a carer's shift notes, a
    grandchild, a neighbour) and a market-town courier (its owner, shopkeepers, an accountant who
    writes formally), 46 to refuse, written blind in session 23 and scored once at 36f5bc3: 122/150
    (81.3%) with one silent misread (a carer's note 'towel left in sink.' lost as the condition),
    121/150 at the session start; three rows that repeat earlier sets removed (119/147 on first sight,
    131/147 after)."""
    _blind("held61", 147, interps, 0.89)
