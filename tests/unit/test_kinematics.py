"""Forward kinematics and the two-segment leg IK (quadbake/rig/kinematics.py) against slow
scalar references and degenerate cases."""

from __future__ import annotations

import math

import numpy as np
import pytest

from quadbake.rig import kinematics

from quaternions import RNG, random_quats, matrix_of


def fk_reference(parents, translations, rotations):
    """Scalar reference FK: 4x4 matrices, one frame and joint at a time."""
    frames, joints = translations.shape[:2]
    out = np.zeros((frames, joints, 3))
    for f in range(frames):
        world = []
        for j in range(joints):
            local = np.eye(4)
            local[:3, :3] = matrix_of(rotations[f, j])
            local[:3, 3] = translations[f, j]
            world.append(local if parents[j] < 0 else world[parents[j]] @ local)
            out[f, j] = world[j][:3, 3]
    return out


def test_forward_kinematics_matches_the_matrix_reference():
    parents = np.array([-1, 0, 1, 1, 3])
    translations = RNG.normal(size=(6, 5, 3))
    rotations = random_quats(30).reshape(6, 5, 4)
    positions, _ = kinematics.forward_kinematics(parents, translations, rotations)
    assert np.allclose(positions, fk_reference(parents, translations, rotations))


def test_forward_kinematics_gives_the_floats_of_quats_joint_by_joint():
    # Its products written out over whole rows are quat.rotate's and quat.multiply's, term for
    # term: every bake's files depend on these very floats.
    from quadbake.rig import quat
    parents = np.array([-1, 0, 1, 1, 3, 0, 5])
    translations = RNG.normal(size=(50, 7, 3))
    rotations = random_quats(350).reshape(50, 7, 4)
    positions, turns = kinematics.forward_kinematics(parents, translations, rotations)
    want_positions, want_turns = np.empty_like(positions), np.empty_like(turns)
    for joint, parent in enumerate(parents):
        if parent < 0:
            want_positions[:, joint] = translations[:, joint]
            want_turns[:, joint] = rotations[:, joint]
            continue
        want_positions[:, joint] = want_positions[:, parent] + quat.rotate(
            want_turns[:, parent], translations[:, joint])
        want_turns[:, joint] = quat.multiply(want_turns[:, parent], rotations[:, joint])
    assert positions.tobytes() == want_positions.tobytes()
    assert turns.tobytes() == want_turns.tobytes()


def two_segment_reference(upper: complex, lower: complex, target: complex, sign: float):
    """Scalar reference: search the bend angle on a fine grid, then point the chain."""
    best = None
    for bend in np.linspace(-math.pi, math.pi, 200001):
        reach = abs(upper + np.exp(1j * bend) * lower)
        interior = kinematics.wrap(np.angle(lower) - np.angle(upper) + bend)
        if np.sign(interior) != sign:
            continue
        error = abs(reach - abs(target))
        if best is None or error < best[0]:
            best = (error, bend)
    return best


@pytest.mark.parametrize("upper, lower, target, sign", [
    (-0.3 - 0.2j, -0.7 + 0.02j, -0.8 + 0.3j, -1.0),
    (-0.74 + 0.19j, -0.33 - 0.3j, -0.9 - 0.4j, 1.0),
    (-0.5 + 0.0j, -0.5 + 0.1j, -0.2 + 0.5j, 1.0),
])
def test_two_segment_solve_reaches_reachable_targets(upper, lower, target, sign):
    root, bend, reached = kinematics.solve_two_segment(
        np.array([upper]), np.array([lower]), np.array([target]), np.array([sign]))
    end = np.exp(1j * root[0]) * (upper + np.exp(1j * bend[0]) * lower)
    assert reached[0]
    assert abs(end - target) < 1e-12
    error, reference_bend = two_segment_reference(upper, lower, target, sign)
    assert abs(kinematics.wrap(bend[0] - reference_bend)) < 1e-3


def test_two_segment_solve_clamps_unreachable_and_degenerate_targets():
    upper = np.full(4, -0.5 + 0j)
    lower = np.full(4, -0.5 + 0.05j)
    targets = np.array([-3.0 + 0j, 0j, 1e-9 + 0j, 0.4 + 0.4j])
    root, bend, reached = kinematics.solve_two_segment(upper, lower, targets, np.ones(4))
    assert np.all(np.isfinite(root)) and np.all(np.isfinite(bend))
    assert list(reached) == [False, False, False, True]
    end = np.exp(1j * root[0]) * (upper[0] + np.exp(1j * bend[0]) * lower[0])
    assert abs(np.angle(end) - np.angle(targets[0])) < 1e-12  # points at what it cannot reach
    a, b = abs(upper[0]), abs(lower[0])  # stretched as far as the bend limit allows
    assert abs(end) == pytest.approx(math.sqrt(a * a + b * b + 2 * a * b * math.cos(
        kinematics.MIN_BEND)), rel=1e-12)
