import math

import numpy as np
import pytest

from exrap_drive.core.retrieval import LexicalEncoder, Retriever, tokens
from exrap_drive.core.types import Quad


class FixedEncoder:
    """Vectors by table, so similarities are known exactly."""

    name = "fixed"

    def __init__(self, table):
        self.table = table

    def encode(self, texts):
        return np.array([self.table[t] for t in texts], dtype=np.float32)


def _retriever(k=2, temperature=0.1):
    table = {
        "tv is off": [1.0, 0.0],
        "tv is on": [0.9, math.sqrt(1 - 0.81)],  # cosine 0.9 with the directive
        "apple on desk": [0.0, 1.0],  # cosine 0.0
        "radio is off": [0.8, 0.6],  # cosine 0.8
    }
    return Retriever(FixedEncoder(table), ["tv is off"], k=k, temperature=temperature)


def test_softmax_of_highest_similarity_by_hand():
    r = _retriever()
    quads = [Quad("tv", "is", "on", 1), Quad("radio", "is", "off", 2), Quad("apple", "on", "desk", 3)]
    p = r.softmax(quads, [0])
    z = np.exp(np.array([0.9, 0.8, 0.0]) / 0.1)
    assert p == pytest.approx(z / z.sum(), rel=1e-5)
    # e^9 / (e^9 + e^8 + 1) = 0.7310
    assert p[0] == pytest.approx(0.7310, abs=1e-3)


def test_sample_without_replacement_and_seeded():
    r = _retriever(k=2)
    quads = [Quad("tv", "is", "on", 1), Quad("radio", "is", "off", 2), Quad("apple", "on", "desk", 3)]
    a = r.sample(quads, [0], (1, 2, 3))
    assert len(set(a)) == 2
    assert a == r.sample(quads, [0], (1, 2, 3))


def test_first_draw_follows_the_softmax():
    r = _retriever(k=1, temperature=0.1)
    quads = [Quad("tv", "is", "on", 1), Quad("radio", "is", "off", 2), Quad("apple", "on", "desk", 3)]
    firsts = [r.sample(quads, [0], (s,))[0].source for s in range(4000)]
    share = firsts.count("tv") / len(firsts)
    assert share == pytest.approx(0.7310, abs=0.03)


def test_the_order_of_the_memory_does_not_change_a_draw():
    r = _retriever(k=1, temperature=10.0)  # nearly uniform, so the noise decides
    base = [Quad("tv", "is", "on", 1), Quad("radio", "is", "off", 2)]
    for seed in range(50):
        assert r.sample(base, [0], (seed,)) == r.sample(list(reversed(base)), [0], (seed,))  # ids do


@pytest.mark.parametrize("k", [1, 2])
def test_adding_a_quadruple_changes_a_draw_only_where_the_memories_differ(k):
    """Common random numbers: with one quadruple added, a draw either is the old draw, or holds
    the new quadruple in place of the old draw's last (never another old one)."""
    r = _retriever(k=k, temperature=10.0)
    base = [Quad("tv", "is", "on", 1), Quad("radio", "is", "off", 2), Quad("apple", "on", "desk", 3)]
    extra = Quad("tv", "is", "off", 4)
    r.prepare(base + [extra])  # the same ids for both memories
    same = changed = 0
    for seed in range(200):
        a = r.sample(base, [0], (seed,))
        b = r.sample(base + [extra], [0], (seed,))
        if extra in b:
            changed += 1
            assert [q for q in b if q != extra] == [q for q in a if q in b]  # the rest kept, in order
            assert set(a) - set(b) <= {a[-1]}  # only the old draw's last made room
        else:
            same += 1
            assert b == a
    assert same > 20 and changed > 20  # both happen, so both branches were checked


def test_lexical_encoder_cosine_by_hand():
    enc = LexicalEncoder(["tv", "radio"])
    v = enc.encode(["tv is off", "tv is on"])
    # shared tokens "tv", "is"; tf-idf weights: idf(tv)=log(3/2)+1, idf(is)=idf(off)=idf(on)=log 3 + 1
    a, b = math.log(3 / 2) + 1, math.log(3) + 1
    expected = (a * a + b * b) / (a * a + 2 * b * b)
    assert float(v[0] @ v[1]) == pytest.approx(expected, abs=1e-5)


def test_tokens_strip_plurals():
    assert tokens("Towels, plates and glass") == ["towel", "plate", "and", "glass"]


def test_minilm_loads_offline_and_grounds_vague_mentions(vocab):
    from exrap_drive.core.interpreter import GrammarInterpreter
    from exrap_drive.core.retrieval import MiniLMEncoder

    enc = MiniLMEncoder()
    v = enc.encode(["tv is off", "tv is off", "apple on desk"])
    assert v.shape == (3, 384) and float(v[0] @ v[1]) == pytest.approx(1.0, abs=1e-5)
    assert float(v[0] @ v[2]) < 0.6
    ((_, goal),) = GrammarInterpreter(vocab, enc).parse("Put something to read on the sofa.")
    assert goal[0].subject == "book"



def test_a_memory_led_by_the_fixed_prefix_gets_the_ids_it_would_get_read_whole():
    """Retriever.fix_prefix skips a TEKG's static facts when building candidates; the ids (so
    every draw) must be those of reading the memory whole, also once a static fact has been
    observed again (its quadruple is no longer the prefix's, so the memory is read whole)."""
    from exrap_drive.core.memory import TEKG
    from exrap_drive.core.types import Triple, Vocabulary

    vocab = Vocabulary(agent="me", entities=("tv", "radio", "desk", "apple"),
                       exclusive_groups=(frozenset({"on", "off"}),), state_relation="is",
                       location_relations={"on": "source"}, graph_relations=frozenset({"on"}))
    static = [Triple("radio", "is", "off"), Triple("apple", "on", "desk")]
    whole, fixed = _retriever(k=3), _retriever(k=3)
    g = TEKG(vocab, static)
    for r in (whole, fixed):
        r.prepare(list(g.current))
    fixed.fix_prefix(g.static_quads())
    g.update([Triple("tv", "is", "on")], 1)
    for quads in (g.quads(), g.history_quads()):
        assert fixed.candidates(quads).quads[:2] == fixed._prefix[0]  # the prefix is used
        assert list(fixed.candidates(quads).ids) == list(whole.candidates(quads).ids)
        assert fixed.sample(quads, [0], (4,)) == whole.sample(quads, [0], (4,))
    g.update([Triple("apple", "on", "desk")], 2)  # a static fact seen again: t = 2 now
    for quads in (g.quads(), g.history_quads()):
        assert list(fixed.candidates(quads).ids) == list(whole.candidates(quads).ids)


def _exact_draw(r, quads, directive, key):
    """The draw as the module docstring defines it: Generator.gumbel noise on every triple id."""
    cands = r.candidates(quads)
    score = cands.scores(directive) / r.temperature
    keyed = score + np.random.default_rng(list(key)).gumbel(size=cands.max_id + 1)[cands.ids]
    order = sorted(range(len(keyed)), key=lambda i: -keyed[i])[: min(r.k, len(keyed))]
    return tuple(cands.quads[i] for i in order)


@pytest.mark.parametrize("temperature", [0.05, 1.0, 50.0])
def test_the_vectorised_noise_draws_what_the_gumbel_noise_draws(temperature):
    """Beyond FAST_NOISE_FROM triple ids, Retriever.sample computes the Gumbel noise over the
    whole array at once (retrieval._fast_top); it must draw the same k quadruples in the same
    order as Generator.gumbel noise, for peaked and flat scores and memories that skip ids."""
    from exrap_drive.core import retrieval

    rng = np.random.default_rng(3)
    n_all = 3 * retrieval.FAST_NOISE_FROM
    texts = {f"thing{i} is state{i % 7}": v / np.linalg.norm(v)
             for i, v in enumerate(rng.normal(size=(n_all, 6)))}
    texts |= {f"goal {j}": v / np.linalg.norm(v) for j, v in enumerate(rng.normal(size=(3, 6)))}
    r = Retriever(FixedEncoder(texts), [f"goal {j}" for j in range(3)], k=12, temperature=temperature)
    quads_all = [Quad(f"thing{i}", "is", f"state{i % 7}", i % 11) for i in range(n_all)]
    r.prepare([q.triple for q in quads_all])
    for trial in range(300):
        n = int(rng.integers(1, n_all))
        quads = [quads_all[i] for i in sorted(rng.choice(n_all, size=n, replace=False))]
        if trial % 10 == 0:
            quads = list(quads_all)  # every id, in id order: the noise needs no gather
            assert r.candidates(quads).dense
        directive = [int(rng.integers(3))] if trial % 3 else [0, 2]
        assert r.sample(quads, directive, (trial, 5, 1)) == _exact_draw(r, quads, directive, (trial, 5, 1))


def test_a_near_tie_is_left_to_the_exact_noise():
    """Two keyed values closer than SETTLED: the fast path declines, the exact noise decides."""
    from exrap_drive.core import retrieval

    class Dense:  # the Candidates a memory of ids 0..n-1 gives
        max_id = retrieval.FAST_NOISE_FROM - 1

        @staticmethod
        def noise_at(noise):
            return noise

    n = Dense.max_id + 1
    u = np.random.default_rng([1]).random(n)
    g = -np.log(-np.log(1.0 - u))
    a, b = np.argsort(-g)[:2]
    score = np.zeros(n)
    score[b] = g[a] - g[b]  # a and b now tie, to the last bit or nearly
    assert retrieval._fast_top(score, Dense, (1,), 1) is None
    assert retrieval._fast_top(np.zeros(n), Dense, (1,), 1) is not None


def test_the_fast_path_declines_what_its_gap_check_cannot_vouch_for():
    """Found in review: a NaN made the gap check pass (NaN <= x is False), and at huge keyed
    values (a tiny retrieval temperature) one ulp of the sum exceeds any fixed tolerance. Both
    must go to the exact noise."""
    from exrap_drive.core import retrieval

    class Dense:
        max_id = retrieval.FAST_NOISE_FROM - 1

        @staticmethod
        def noise_at(noise):
            return noise

    n = Dense.max_id + 1
    nan = np.full(n, np.nan)
    nan[:2] = 0.0
    assert retrieval._fast_top(nan, Dense, (1,), 2) is None
    u = np.random.default_rng([1]).random(n)
    g = -np.log(-np.log(1.0 - u))
    a, b = np.argsort(-g)[:2]
    huge = np.full(n, -1e300)
    huge[a], huge[b] = 2.0**30, 2.0**30 - g[b] + g[a] + 2 * np.spacing(2.0**30)  # 2 ulps apart
    assert retrieval._fast_top(huge, Dense, (1,), 1) is None
    assert retrieval._fast_top(np.zeros(n), Dense, (1,), 1) is not None
