"""Means and 95% intervals over seeds, with scipy.stats.

- Any metric: the Student-t interval of the mean over seeds (seeds are the replicates: each one
  draws its own instructions, world and traffic). `mean_ci95` gives the half-width.
- SR, a proportion: the same t interval clipped to [0, 1] and widened to cover the Wilson
  score interval of the pooled task instances (completed / instances over all seeds). Clipping
  keeps it on the scale without losing coverage (SR cannot leave [0, 1]); the Wilson floor
  keeps one seed, or seeds that agree (random at 0%), from claiming a zero-width interval.
  `sr_interval95` gives it, as fractions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

SR_INTERVAL = ("Student-t over seeds, clipped to [0, 100]% and widened to cover the Wilson "
               "interval of the pooled task instances")
FEW_SEEDS = 5  # below this, tables warn that intervals are wide and bold only separated cells


def t_quantile(df: int, q: float = 0.975) -> float:
    """The q quantile of Student's t with df degrees of freedom (nan for df < 1)."""
    if df < 1:
        return float("nan")
    from scipy import stats

    return float(stats.t.ppf(q, df))


def t975(df: int) -> float:
    """The two-sided 95% quantile of Student's t."""
    return t_quantile(df, 0.975)


def _clean(values: Sequence[float | None]) -> list[float]:
    return [float(v) for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]


def mean_ci95(values: Sequence[float | None]) -> tuple[float | None, float | None]:
    """Mean and half-width of the Student-t 95% interval; None values (undefined metrics) are
    left out; the half-width is None below two values."""
    xs = _clean(values)
    if not xs:
        return None, None
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, None
    var = sum((x - m) ** 2 for x in xs) / (len(xs) - 1)
    return m, t975(len(xs) - 1) * math.sqrt(var / len(xs))


def interval95(values: Sequence[float | None], lo: float | None = None,
               hi: float | None = None) -> tuple[float | None, float | None, float | None, float | None]:
    """(mean, half-width, low, high) of the t interval, the ends clipped to [lo, hi] where the
    metric cannot go beyond them. Ends are None where there is no interval (under two values)."""
    m, half = mean_ci95(values)
    if m is None or half is None:
        return m, half, None, None
    a, b = m - half, m + half
    if lo is not None:
        a = max(a, lo)
    if hi is not None:
        b = min(b, hi)
    return m, half, a, b


def wilson95(successes: float, trials: float) -> tuple[float | None, float | None]:
    """The Wilson score 95% interval of a binomial proportion (None, None without trials)."""
    if trials <= 0:
        return None, None
    from scipy import stats

    z = float(stats.norm.ppf(0.975))
    p = successes / trials
    denom = 1 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denom
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denom
    return max(0.0, centre - half), min(1.0, centre + half)


def sr_interval95(srs: Sequence[float | None], completed: Sequence[float | None] = (),
                  instances: Sequence[float | None] = ()) -> tuple[float | None, float | None,
                                                                      float | None, float | None]:
    """SR over seeds: (mean, t half-width, low, high), low and high fractions in [0, 1]: the t
    interval clipped to [0, 1], widened to cover the Wilson interval of the pooled instances
    (`completed` and `instances` per episode; left out when not given)."""
    m, half, a, b = interval95(srs, 0.0, 1.0)
    if m is None:
        return None, None, None, None
    pairs = [(float(c), float(n)) for c, n in zip(completed, instances) if c is not None and n is not None]
    wl, wh = wilson95(sum(c for c, _ in pairs), sum(n for _, n in pairs)) if pairs else (None, None)
    if wl is not None:
        a = wl if a is None else min(a, wl)
        b = wh if b is None else max(b, wh)
    if a is not None:
        a, b = min(a, m), max(b, m)  # the mean over seeds always lies inside
    return m, half, a, b


def separated(a: tuple[float | None, float | None], b: tuple[float | None, float | None]) -> bool:
    """True when two intervals (low, high) do not overlap; False when either is missing."""
    if None in a or None in b:
        return False
    return a[0] > b[1] or b[0] > a[1]
