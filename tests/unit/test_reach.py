"""A rig's trunk lowered so its legs reach the ends of the gait's stances (rig/reach.py)."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake.rig import reach


def test_the_drop_is_what_lets_the_straightest_leg_reach_its_stances_ends():
    # Two legs: a root 1.0 m over its fetlock, the fetlock straight below, a reach of 1.0 m; and
    # a root 0.5 m up, the fetlock 0.1 m behind, a reach of 0.65 m.
    legs = np.array([[1.0, 0.0, 1.0], [0.5, -0.1, 0.65]])
    # Half stances 0.6 m and 0.2 m: the first leg's root must come down to 0.8 m (a 3-4-5
    # triangle), the second to sqrt(0.65^2 - 0.3^2) = 0.5766 m (already lower: no drop).
    assert reach.drop(legs, 0.0, np.array([0.6, 0.2])) == pytest.approx(0.2)
    # The gait's own lowering counts: 5 cm asked leaves 15 cm to drop.
    assert reach.drop(legs, -0.05, np.array([0.6, 0.2])) == pytest.approx(0.15)
    # Short stances need none, and a drop is never negative.
    assert reach.drop(legs, 0.0, np.array([0.0, 0.1])) == 0.0
    # A stance longer than the leg: the root comes down to the fetlock, no lower.
    assert reach.drop(legs, 0.0, np.array([1.5, 0.0])) == pytest.approx(1.0)
