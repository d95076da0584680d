"""The ground under a winding, climbing way (rig/ground.WindingGround): level across the way,
rising along it, read by the nearest point of the way, the lap a point is on found where the
way winds over itself (a spiral ramp)."""

from __future__ import annotations

import numpy as np

from quadbake.rig import ground

RADIUS, RISE = 3.0, np.tan(np.radians(8.0))  # m; m a m along the way


def spiral(s: np.ndarray, lateral: np.ndarray, up: np.ndarray) -> np.ndarray:
    """Points `lateral` m to the left of a left-turning way of RADIUS at travel s, `up` m above
    its ground (which rises RISE a metre of travel)."""
    angle = s / RADIUS
    x = RADIUS * (1.0 - np.cos(angle)) + lateral * np.cos(angle)
    z = RADIUS * np.sin(angle) - lateral * np.sin(angle)
    return np.stack([x, RISE * s + up, z], axis=-1)


def test_a_spiral_ramps_ground_is_read_on_the_lap_each_point_is_on():
    travel = np.linspace(0.0, 30.0, 6001)  # 1.6 laps: the way passes over itself
    way = spiral(travel, np.zeros_like(travel), np.zeros_like(travel))
    under = ground.along_winding_way(way[:, 0], way[:, 2], way[:, 1])
    rng = np.random.default_rng(7)
    s = rng.uniform(0.3, 29.7, 20000)
    lateral = rng.uniform(-0.6, 0.6, 20000)
    on_it = spiral(s, lateral, np.zeros_like(s))
    assert np.abs(under.heights(on_it)).max() < 0.5e-3
    lifted = rng.uniform(0.0, 0.3, 20000)  # a swinging hoof's height above it
    assert np.abs(under.heights(spiral(s, lateral, lifted)) - lifted).max() < 2e-3


def test_past_its_ends_the_way_goes_on_straight():
    travel = np.linspace(0.0, 10.0, 2001)
    way = np.stack([np.zeros_like(travel), RISE * travel, travel], axis=-1)
    turned = ground.along_winding_way(way[:, 0], way[:, 2], way[:, 1])
    ahead = np.array([[0.2, 0.0, 11.0], [-0.3, 0.0, -1.5]])
    assert np.allclose(turned.under(ahead), RISE * ahead[:, 2], atol=1e-9)


def test_a_level_way_is_level():
    travel = np.linspace(0.0, 5.0, 101)
    assert ground.along_winding_way(np.sin(travel), travel, np.zeros_like(travel)) is \
        ground.LEVEL
