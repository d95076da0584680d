"""Quaternion maths (quadbake/rig/quat.py) against slow scalar references: products, rotations,
axis rotations, hemisphere continuity, and the Euler decomposition behind BVH files (exact,
continuous through gimbal lock and whole turns, the same in pieces as at once)."""

from __future__ import annotations

import math

import numpy as np

from quadbake.rig import quat

from quaternions import RNG, random_quats, matrix_of


def test_multiply_and_rotate_match_matrices():
    a, b = random_quats(50), random_quats(50)
    vectors = RNG.normal(size=(50, 3))
    product = quat.multiply(a, b)
    for i in range(50):
        assert np.allclose(matrix_of(product[i]), matrix_of(a[i]) @ matrix_of(b[i]))
        assert np.allclose(quat.rotate(a[i], vectors[i]), matrix_of(a[i]) @ vectors[i])
        assert np.allclose(quat.to_matrix(a[i]), matrix_of(a[i]))
    assert np.allclose(quat.multiply(a, quat.conjugate(a)), quat.IDENTITY)


def test_axis_rotations_follow_the_right_hand_rule():
    quarter = math.pi / 2
    assert np.allclose(quat.rotate(quat.about_x(quarter), [0, 1, 0]), [0, 0, 1])
    assert np.allclose(quat.rotate(quat.about_y(quarter), [0, 0, 1]), [1, 0, 0])
    assert np.allclose(quat.rotate(quat.about_z(quarter), [1, 0, 0]), [0, 1, 0])
    angles = np.radians([10.0, 20.0, 30.0])
    expected = (matrix_of(quat.about_z(angles[2])) @ matrix_of(quat.about_y(angles[1]))
                @ matrix_of(quat.about_x(angles[0])))
    assert np.allclose(matrix_of(quat.from_euler_xyz(angles)), expected)


def test_hemisphere_continuity_keeps_rotations_and_removes_sign_flips():
    keys = quat.about_y(np.linspace(0, 6 * math.pi, 200))  # wraps past 2 pi: signs flip
    keys[50:] *= -1
    continuous = quat.hemisphere_continuous(keys)
    assert np.all(np.sum(continuous[1:] * continuous[:-1], axis=-1) > 0)
    assert np.allclose(np.abs(np.sum(continuous * keys, axis=-1)), 1.0)


def test_euler_angles_recompose_exactly_and_stay_continuous():
    rng = np.random.default_rng(3)
    rotations = quat.normalize(rng.normal(size=(300, 4)))
    angles = quat.euler_zyx_continuous(rotations)
    assert np.allclose(np.abs(np.sum(quat.from_euler_xyz(angles) * rotations, -1)), 1.0)
    # Through gimbal lock: y sweeps past 90 degrees while x and z wander.
    t = np.linspace(0.0, 1.0, 500)
    path = np.stack([0.3 * np.sin(5 * t), math.pi * t, 0.2 * np.cos(3 * t)], axis=-1)
    rotations = quat.from_euler_xyz(path)
    angles = quat.euler_zyx_continuous(rotations)
    assert np.allclose(np.abs(np.sum(quat.from_euler_xyz(angles) * rotations, -1)), 1.0)
    assert np.abs(np.diff(angles, axis=0)).max() < 0.02
    # Exactly locked frames, first and later: finite, recomposing, continuous.
    locked = quat.from_euler_xyz(np.array([[0.4, math.pi / 2, 0.1], [0.4, math.pi / 2, 0.2],
                                           [0.4, -math.pi / 2, 0.2]]))
    angles = quat.euler_zyx_continuous(locked)
    assert np.all(np.isfinite(angles))
    assert np.allclose(np.abs(np.sum(quat.from_euler_xyz(angles) * locked, -1)), 1.0)


def test_a_long_spin_unwraps_past_whole_turns():
    spin = quat.about_y(np.linspace(0, 6 * math.pi, 600))[:, None]
    angles = quat.euler_zyx_continuous(spin)
    assert np.abs(np.diff(angles, axis=0)).max() < 0.05
    assert np.allclose(np.abs(np.sum(quat.from_euler_xyz(angles) * spin, -1)), 1.0)


def test_euler_angles_in_pieces_equal_angles_at_once(monkeypatch):
    spin = quat.from_euler_xyz(np.stack([np.linspace(0, 7, 900), np.linspace(0, 4, 900),
                                         np.linspace(0, -9, 900)], axis=-1))[:, None]
    whole = quat.euler_zyx_continuous(spin)
    pieces = []
    previous = None
    for start in range(0, 900, 128):
        pieces.append(quat.euler_zyx_continuous(spin[start:start + 128], previous))
        previous = pieces[-1][-1]
    assert np.allclose(np.concatenate(pieces), whole, atol=1e-9)
