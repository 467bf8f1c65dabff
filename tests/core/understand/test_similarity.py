"""Stage 5: the encoder only where no word list knows the words, and never loaded otherwise."""

from __future__ import annotations

import numpy as np
import pytest

from exrap_drive.core.understand import InstructionInterpreter, similarity
from exrap_drive.core.understand.refusals import Refuse
from exrap_drive.core.understand.similarity import ACTION_PROTOTYPES, OTHER_ACTIONS
from tests.core.instruction_set import world


class Fake:
    """An encoder that puts a phrase next to the prototype it was told to."""

    name = "minilm"

    def __init__(self, near: dict[str, str]):
        self.near, self.calls = near, 0

    def encode(self, texts):
        self.calls += 1
        keys = sorted({t for v in ACTION_PROTOTYPES.values() for t in v} | set(OTHER_ACTIONS) | set(self.near))
        out = []
        for t in texts:
            v = np.zeros(len(keys) + 1)
            target = self.near.get(t, t)
            v[keys.index(target) if target in keys else -1] = 1.0
            out.append(v)
        return out


@pytest.fixture(autouse=True)
def own_vectors(monkeypatch):
    """The fake's vectors must not meet the real encoder's in the process-wide cache."""
    monkeypatch.setattr(similarity, "_VECTORS", {})


def test_no_encoder_for_sentences_the_lists_read():
    enc = Fake({})
    home = InstructionInterpreter(world("home"), encoder=enc)
    for s in ("If the telly is on, silence it.", "Wehn the fridge is opne, close it.",
              "Put any cups you find on the sofa into the sink."):
        home.parse(s)
    assert enc.calls == 0


def test_the_fallback_takes_a_clear_reading_and_refuses_an_unclear_one():
    enc = Fake({"hush it": "turn it off", "tidy it": "clean it"})
    sim = InstructionInterpreter(world("home"), encoder=enc).similarity
    assert sim.fallback("radio", "hush it", ACTION_PROTOTYPES, frozenset({"on", "off"}), "action") == "off"
    with pytest.raises(Refuse, match="not a way this world knows"):
        sim.fallback("radio", "tidy it", ACTION_PROTOTYPES, frozenset({"on", "off"}), "action")
    assert enc.calls == 2
