import numpy as np

from home_sim.world import House, HouseState, make_house


def _house(profile="virtualhome"):
    rooms = ["kitchen", "livingroom", "bedroom"]
    adj = [("kitchen", "livingroom"), ("livingroom", "bedroom")]
    furn = {"tv": "livingroom", "sofa": "livingroom", "cabinet": "kitchen", "desk": "bedroom",
            "kitchentable": "kitchen"}
    h = House(rooms, adj, furn, profile)
    s = HouseState("kitchen", power={"tv": "off"}, door={"cabinet": "closed"},
                   place={"apple": ("on", "kitchentable"), "mug": ("inside", "cabinet")})
    return h, s


def test_walk_only_to_adjacent_rooms_and_objects_in_the_room():
    h, s = _house()
    assert h.admissible(s, "walk livingroom")
    assert not h.admissible(s, "walk bedroom")
    assert h.admissible(s, "walk apple") and not h.admissible(s, "walk tv")
    assert not h.admissible(s, "grab apple")  # not near it yet


def test_container_must_be_open_to_grab_from_it():
    h, s = _house()
    s = h.apply(s, "walk mug")
    assert not h.admissible(s, "grab mug")
    assert h.admissible(s, "open cabinet")  # near an object in the cabinet is at the cabinet
    s = h.apply(s, "open cabinet")
    assert h.admissible(s, "grab mug")


def test_cost_to_go_equals_the_shortest_plan():
    h, s = _house()
    # tv on: walk livingroom, walk tv, switch tv
    assert h.cost_to_go(s, ("tv", "is", "on", False)) == 3
    # apple to desk: walk apple, grab, walk livingroom, walk bedroom, walk desk, put
    assert h.cost_to_go(s, ("apple", "on", "desk", False)) == 6
    plan = ["walk apple", "grab apple", "walk livingroom", "walk bedroom", "walk desk", "put desk"]
    for skill in plan:
        assert h.admissible(s, skill), skill
        s = h.apply(s, skill)
    assert h.holds(s, ("apple", "on", "desk", False))
    assert h.cost_to_go(s, ("apple", "on", "desk", False)) == 0


def test_observation_is_the_current_room():
    h, s = _house()
    triples, covers = h.observe(s)
    assert ("apple", "on", "kitchentable") in triples and ("mug", "inside", "cabinet") in triples
    assert not any(t[0] == "tv" for t in triples)
    assert covers == ["kitchen", "cabinet", "kitchentable"]


def test_resident_sets_facts_and_cannot_take_from_the_agent():
    h, s = _house()
    rng = np.random.default_rng(0)
    assert h.set_fact(s, ("tv", "is", "off", False), False, rng) and s.power["tv"] == "on"
    assert h.set_fact(s, ("apple", "on", "desk", True), False, rng) and s.place["apple"] == ("on", "desk")
    assert h.set_fact(s, ("apple", "on", "desk", True), True, rng) and s.place["apple"][1] != "desk"
    s.holding = "apple"
    del s.place["apple"]
    assert not h.set_fact(s, ("apple", "on", "desk", True), False, rng)


def test_settings_are_deterministic_and_distinct():
    a = make_house(3)
    b = make_house(3)
    assert a[0].adjacency == b[0].adjacency and a[1] == b[1]
    layouts = {tuple(make_house(s)[0].adjacency) for s in range(10)}
    assert len(layouts) >= 8
    assert make_house(0)[0].skills == make_house(1000)[0].skills  # one skill table
