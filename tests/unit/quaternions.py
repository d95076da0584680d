"""Random rotations and a scalar reference for the quaternion and kinematics tests."""

from __future__ import annotations

import numpy as np

from quadbake.rig import quat

RNG = np.random.default_rng(7)


def random_quats(count: int) -> np.ndarray:
    return quat.normalize(RNG.normal(size=(count, 4)))


def matrix_of(q) -> np.ndarray:
    """Scalar reference: the rotation matrix of one (x, y, z, w) quaternion, written out."""
    x, y, z, w = (float(v) for v in q)
    return np.array([[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]])
