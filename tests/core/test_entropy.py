import math

import pytest

from exrap_drive.core.entropy import entropy, project_to_entropy


def test_entropy_by_hand():
    assert entropy(0.5) == pytest.approx(1.0)
    # H(0.25) = -(0.25 log2 0.25 + 0.75 log2 0.75) = 0.5 + 0.311278 = 0.811278
    assert entropy(0.25) == pytest.approx(0.811278, abs=1e-6)
    assert entropy(0.0) == 0.0 and entropy(1.0) == 0.0


@pytest.mark.parametrize("p", [0.9, 0.1, 0.99, 0.3])
def test_projection_keeps_the_side_and_hits_the_target(p):
    target = entropy(p) + 0.01
    r = project_to_entropy(p, target)
    assert entropy(r) == pytest.approx(target, abs=1e-9)
    assert (r > 0.5) == (p > 0.5)
    assert abs(r - 0.5) < abs(p - 0.5)


def test_projection_at_maximum_entropy():
    assert project_to_entropy(0.5, 1.2) == 0.5
    assert project_to_entropy(0.8, 1.0) == 0.5
    assert math.isfinite(project_to_entropy(0.999999, 0.5))
