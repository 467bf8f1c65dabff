"""Binary entropy and the projection used when no sample meets eq. 6."""

from __future__ import annotations

import math


def entropy(p: float) -> float:
    """H(p) in bits for a yes/no answer with P(yes) = p."""
    if p <= 0.0 or p >= 1.0:
        return 0.0
    return -(p * math.log2(p) + (1.0 - p) * math.log2(1.0 - p))


def project_to_entropy(p: float, target: float) -> float:
    """The probability on p's side of 1/2 whose entropy is `target` (bisection).

    Used for the temporal-consistency fallback: when none of the sampled priors is more
    uncertain than the previous estimate, the prior becomes the previous estimate moved toward
    maximum entropy just enough to satisfy H(R) > H(P) (the paper leaves this case open).
    """
    target = min(max(target, 0.0), 1.0)
    if p == 0.5 or target >= 1.0:
        return 0.5
    lo, hi = (0.5, p) if p > 0.5 else (p, 0.5)  # entropy falls monotonically away from 1/2
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        h = entropy(mid)
        if p > 0.5:
            lo, hi = (mid, hi) if h > target else (lo, mid)
        else:
            lo, hi = (lo, mid) if h > target else (mid, hi)
    return 0.5 * (lo + hi)
