from exrap_drive.core.memory import NOT, TEKG, contradicts
from exrap_drive.core.types import Triple as T


def test_opposite_states_contradict(vocab):
    assert contradicts(T("tv", "is", "on"), T("tv", "is", "off"), vocab)
    assert not contradicts(T("tv", "is", "on"), T("tv", "is", "closed"), vocab)  # other group
    assert not contradicts(T("tv", "is", "on"), T("radio", "is", "off"), vocab)
    assert not contradicts(T("tv", "is", "on"), T("tv", "is", "on"), vocab)


def test_one_object_in_two_places_contradicts(vocab):
    assert contradicts(T("apple", "on", "desk"), T("apple", "inside", "fridge"), vocab)
    # held by the agent is a place too: ("agent", "holds", x) locates x
    assert contradicts(T("apple", "on", "desk"), T("agent", "holds", "apple"), vocab)
    assert not contradicts(T("apple", "on", "desk"), T("book", "on", "desk"), vocab)


def test_agent_quadruples_keep_only_the_latest(vocab):
    assert contradicts(T("agent", "in", "kitchen"), T("agent", "near", "tv"), vocab)
    assert not contradicts(T("agent", "in", "kitchen"), T("tv", "in", "kitchen"), vocab)


def test_update_drops_older_and_keeps_history(vocab):
    g = TEKG(vocab, static=[T("tv", "in", "livingroom")])
    g.update([T("agent", "in", "livingroom"), T("tv", "is", "off")], t=7)
    g.update([T("agent", "in", "livingroom"), T("tv", "is", "on")], t=9)
    g.update([T("agent", "in", "kitchen")], t=20)
    g.update([T("agent", "in", "livingroom"), T("tv", "is", "off")], t=27)
    assert g.current == {T("tv", "in", "livingroom"): 0, T("agent", "in", "livingroom"): 27,
                         T("tv", "is", "off"): 27}
    # the history keeps every triple with its latest time: off at 27, on at 9
    assert g.history[T("tv", "is", "on")] == 9
    assert g.history[T("tv", "is", "off")] == 27
    assert T("agent", "in", "kitchen") in g.history


def test_covered_place_drops_missing_object_and_records_absence(vocab):
    g = TEKG(vocab, static=[T("desk", "in", "office")])
    g.update([T("agent", "in", "office"), T("apple", "on", "desk")], t=3)
    rep = g.update([T("agent", "in", "office")], t=10, covers=["office", "desk"])
    assert T("apple", "on", "desk") not in g.current
    assert T("apple", NOT + "on", "desk") in g.history and g.history[T("apple", "not on", "desk")] == 10
    assert "apple" in rep.changes
    assert T("desk", "in", "office") in g.current  # static facts are never dropped


def test_change_and_exposure_report(vocab):
    g = TEKG(vocab)
    g.update([T("tv", "is", "off")], t=2)
    rep = g.update([T("tv", "is", "on")], t=12)
    assert rep.changes == {"tv"}
    assert rep.exposure == {"tv": 10}


def test_history_quadruples_follow_the_history_as_it_changes(vocab):
    """The quadruple view is kept up to date, not rebuilt: after random observations (moves,
    states, absences) it is the history, in the history's order, with each latest time."""
    import random

    from exrap_drive.core.types import Quad

    rng = random.Random(4)
    g = TEKG(vocab, static=[T("desk", "in", "office"), T("tv", "in", "livingroom")])
    rooms, states = ["office", "kitchen", "livingroom"], ["on", "off"]
    for t in range(1, 80):
        obs = [T("agent", "in", rng.choice(rooms)), T("tv", "is", rng.choice(states))]
        if rng.random() < 0.5:
            obs.append(T("apple", "on", "desk"))
        if rng.random() < 0.2:
            obs.append(T("desk", "in", "office"))  # a static fact seen again
        g.update(obs, t, covers=["desk"] if rng.random() < 0.5 else [])
        assert g.history_quads() == [Quad(*tr, when) for tr, when in g.history.items()]
        assert g.quads() == [Quad(*tr, when) for tr, when in g.current.items()]
        # G_t without the static facts, in G_t's order
        assert list(g.observed.items()) == [(tr, w) for tr, w in g.current.items() if tr not in g.static]
    assert any(tr.relation.startswith(NOT) for tr in g.history)
