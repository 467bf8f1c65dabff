"""A symbolic household simulator: rooms, furniture, objects, a resident who changes things.

It stands in for VirtualHome and ALFRED. It knows nothing of ExRAP: it speaks in triples
(source, relation, target) and skills as strings ("walk kitchen", "grab apple").
"""

from home_sim.world import HouseState, House, make_house

__all__ = ["House", "HouseState", "make_house"]
