"""Sealing the world's truth while an agent that may not know it decides.

Only `oracle` reads the true state; every other agent sees its observations and the static
facts. Replacing `env.truth` would catch one channel only: an agent (or a world model) that held
a reference to the environment or to its state object would still read it. So, while such an
agent acts, every object named here is swapped, in place, to a subclass whose attribute reads
raise TruthLeakError; a reference taken earlier sees the same object and raises too. The swap
is undone on the way out, whatever happens inside. The cost is two class assignments per
object and step; nothing else changes, so a sealed episode is the unsealed one bit for bit.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from exrap_drive.errors import TruthLeakError

_SEALED: dict[type, type] = {}


def _sealed_class(cls: type) -> type:
    got = _SEALED.get(cls)
    if got is None:
        def __getattribute__(self, name):  # noqa: N807 (the hook itself)
            raise TruthLeakError(f"{cls.__name__}.{name} was read while an agent that may not know "
                                 "the true state acted")

        got = _SEALED[cls] = type(f"Sealed{cls.__name__}", (cls,), {"__getattribute__": __getattribute__,
                                                                      "__module__": cls.__module__})
    return got


@contextlib.contextmanager
def sealed(*objects: object) -> Iterator[None]:
    """Inside the block, reading any attribute of `objects` (methods included: `env.truth()`,
    `env.holds(...)`, `env.state.calls`) raises TruthLeakError. None entries are skipped."""
    objs = list({id(o): o for o in objects if o is not None}.values())  # states are unhashable
    classes = [type(o) for o in objs]
    done = []
    try:
        for o, cls in zip(objs, classes):
            o.__class__ = _sealed_class(cls)
            done.append((o, cls))
        yield
    finally:
        for o, cls in done:
            object.__setattr__(o, "__class__", cls)
