"""Jotted messages (notes.py): lists, headings, labels and arrows, read as the sentences they
stand for. Every message here is made up for the test, none is from a sentence set."""

from __future__ import annotations

import pytest

from exrap_drive.core.understand.notes import unnote
from tests.core.understand.test_misreads import pairs


@pytest.mark.parametrize("text,want", [
    ("a plain sentence, left alone", "a plain sentence, left alone"),
    ("Chores:\n- close the closet\n- radio -> off", "close the closet. radio off."),
    ("1) close the closet\n2)\n3. mug -> dishwasher", "close the closet. mug to dishwasher."),
    ("Condition: the radio is on\nAction: switch it off", "when the radio is on, switch it off."),
    ("Radio: off", "make Radio off"),
])
def test_a_note_is_written_out_as_sentences(home, text, want):
    assert unnote(text, home.world) == want


@pytest.mark.parametrize("text,want", [
    ("cup -> dishwasher", [("mug not inside dishwasher", "mug inside dishwasher")]),
    ("the towel \u2192 washing machine please", [("towel not inside washingmachine", "towel inside washingmachine")]),
    ("paper on the sofa -> desk", [("paper on sofa", "paper on desk")]),
    ("radio -> off", [("radio is on", "radio is off")]),
    ("computer on => radio off", [("computer is on", "radio is off")]),
    ("if the closet is open -> close it", [("closet is open", "closet is closed")]),
])
def test_an_arrow_is_to_between_a_thing_and_a_place_and_then_after_a_condition(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text,want", [
    ("white calls -> red", [("white is calling", "goods_white at red")]),
    ("white -> red (on call)", [("white is calling", "goods_white at red")]),
    ("when white calls: white's goods -> red", [("white is calling", "goods_white at red")]),
])
def test_an_arrow_in_the_delivery_world(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text,want", [
    ("Chores:\n* computer off\n* closet shut\n* cup -> sink",
     [("computer is on", "computer is off"), ("closet is open", "closet is closed"),
      ("mug not inside sink", "mug inside sink")]),
    ("Bedroom:\n- computer: off\n- closet: closed",
     [("computer is on", "computer is off"), ("closet is open", "closet is closed")]),
    ("if the computer is on\nswitch the radio off", [("computer is on", "radio is off")]),
])
def test_a_list_of_lines(home, text, want):
    assert pairs(home, text) == want


@pytest.mark.parametrize("text,want", [
    ("jobs:\n1. white -> red (on call)\n2. when black calls -> green",
     [("white is calling", "goods_white at red"), ("black is calling", "goods_black at green")]),
    ("trigger: orange calls\naction: take orange's goods -> blue", [("orange is calling", "goods_orange at blue")]),
])
def test_a_list_of_deliveries(drive, text, want):
    assert pairs(drive, text) == want


@pytest.mark.parametrize("text", [
    "radio -> sofa",  # a fixed thing cannot be carried
    "never: cup -> sofa",  # never dropped with its label
    "Bedroom: close the closet. turn off the computer.",  # a label no statement, never dropped as a scene
    "cup -> sink -> dishwasher",
    "cup -> sink?",
    "Evening:\n- computer off\n- closet shut",  # a heading that says when is no heading to drop
])
def test_notes_that_cannot_be_read_are_refused(home, text):
    assert pairs(home, text) is None


def test_a_state_said_after_another_is_its_own_not_a_repeat(home):
    # "the radio on" after "... off" was once read as a second "off"
    assert pairs(home, "turn off the computer, and the radio on") == \
        [("computer is on", "computer is off"), ("radio is off", "radio is on")]
    assert pairs(home, "computer off. radio on.") == [("computer is on", "computer is off"),
                                                      ("radio is off", "radio is on")]
