"""What a clip does, measured from the clip alone: joint world positions by forward kinematics,
never the model's own intentions.
"""

from __future__ import annotations

import numpy as np

from .clip import Clip
from .kinematics import forward_kinematics
from .skeleton import LEG_NAMES, Skeleton

GRAVITY = 9.81  # m/s^2
# A hoof whose toe is lower than this is on the ground (m). Swing arcs rise well above it within
# a frame of lift-off.
CONTACT_HEIGHT = 1e-3


def hoof_world_positions(clip: Clip, skeleton: Skeleton, added_speed: float = 0.0) -> np.ndarray:
    """(F, L, 3) world positions of the hoof joints; added_speed (m/s, +Z) carries an in-place
    clip forward."""
    positions, _ = forward_kinematics(skeleton.parents, clip.local_translations,
                                      clip.local_rotations)
    hooves = positions[:, skeleton.hoof_joints].copy()
    hooves[..., 2] += added_speed * clip.times[:, None]
    return hooves


def contact_runs(on_ground: np.ndarray) -> list[tuple[int, int]]:
    """[(first, last)] frame ranges of consecutive True values in (F,)."""
    padded = np.concatenate([[False], on_ground, [False]])
    edges = np.flatnonzero(np.diff(padded.astype(np.int8)))
    return [(int(start), int(stop) - 1) for start, stop in zip(edges[::2], edges[1::2])]


def measure(clip: Clip, skeleton: Skeleton, frames_per_stride: int,
            added_speed: float = 0.0) -> dict:
    """Per leg: duty factor, touchdown phase (stride fraction), max stance slip (m, world),
    lowest toe height (m); and the loop seam error (m, model space)."""
    hooves = hoof_world_positions(clip, skeleton, added_speed)
    # The last key repeats the first pose: measure over whole strides only.
    strides = hooves[:-1]
    on_ground = strides[..., 1] < CONTACT_HEIGHT
    result: dict = {}
    for index, name in enumerate(LEG_NAMES):
        runs = contact_runs(on_ground[:, index])
        slips = [np.max(np.linalg.norm(strides[first:last + 1, index]
                                       - strides[first, index], axis=-1))
                 for first, last in runs]
        touchdowns = [first for first, _ in runs if first > 0 or not on_ground[-1, index]]
        result[name] = {
            "duty_factor": float(on_ground[:, index].mean()),
            "touchdown_phase": (touchdowns[0] % frames_per_stride) / frames_per_stride
            if touchdowns else None,
            "max_stance_slip_m": float(max(slips)) if slips else 0.0,
            "lowest_toe_height_m": float(hooves[:, index, 1].min()),
        }
    result["loop_seam_error_m"] = loop_seam_error(clip, skeleton)
    return result


def loop_seam_error(clip: Clip, skeleton: Skeleton) -> float:
    """Largest distance (m) between any joint's first and last pose, relative to the root."""
    positions, _ = forward_kinematics(skeleton.parents, clip.local_translations[[0, -1]],
                                      clip.local_rotations[[0, -1]])
    relative = positions - positions[:, :1]
    return float(np.max(np.linalg.norm(relative[1] - relative[0], axis=-1)))
