"""Key reduction: drop the keys that linear interpolation between the keys kept reproduces,
with every joint's world position kept within a tolerance.

A joint's local error moves everything below it: a translation error by itself, a rotation
error of angle a by at most a times the distance to its farthest descendant (its lever). Each
joint is given a share of the tolerance to spend; the reduced clip is played back at every frame
and measured by forward kinematics, and the share halved until that measured error is within the
tolerance, so the bound reported is the one found, not the one hoped for. The first and last keys always stay, so a
loop stays closed.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from . import quat
from .clip import Clip
from .kinematics import forward_kinematics
from .skeleton import Rig, rest_model_transforms


def levers(rig: Rig) -> np.ndarray:
    """(J,) m: each joint's distance to its farthest descendant at rest (its own tip included)."""
    positions, _ = rest_model_transforms(rig)
    lever = np.zeros(rig.joint_count)
    for joint in reversed(range(rig.joint_count)):
        parent = rig.parents[joint]
        if parent >= 0:
            reach = np.linalg.norm(positions[joint] - positions[parent]) + lever[joint]
            lever[parent] = max(lever[parent], reach)
    return lever


def depths(rig: Rig) -> np.ndarray:
    depth = np.zeros(rig.joint_count, dtype=int)
    for joint, parent in enumerate(rig.parents):
        depth[joint] = 0 if parent < 0 else depth[parent] + 1
    return depth


def _kept(error_between, frames: int, tolerance: float) -> np.ndarray:
    """Indices of the keys to keep: split each span at its worst frame until every frame of it
    is within tolerance (Douglas-Peucker over time). error_between(a, b) -> errors (b - a - 1,)
    of the frames strictly inside a..b when only a and b are kept."""
    keep = {0, frames - 1}
    spans = [(0, frames - 1)]
    while spans:
        first, last = spans.pop()
        if last - first < 2:
            continue
        errors = error_between(first, last)
        worst = int(np.argmax(errors))
        if errors[worst] > tolerance:
            middle = first + 1 + worst
            keep.add(middle)
            spans += [(first, middle), (middle, last)]
    return np.array(sorted(keep))


def reduce_keys(clip: Clip, rig: Rig, tolerance: float) -> Clip:
    """The clip with `kept` key indices per joint channel (the glTF writer writes only those) and
    `metadata["key_reduction"]` saying what it saved and the largest error measured.

    Each joint's channels get a share of the tolerance and the result is measured; errors of a
    chain's joints rarely line up, so the share starts at the whole tolerance and shrinks by
    sqrt(2) until the measured error is within it.
    """
    share = tolerance
    while True:
        reduced = _reduce(clip, rig, share)
        error = world_error(reduced, clip, rig)
        if error <= tolerance or share < tolerance * 1e-3:
            break
        share /= np.sqrt(2.0)
    before = 2 * rig.joint_count * clip.frame_count
    after = sum(len(t) + len(r) for t, r in reduced.kept)
    metadata = {**clip.metadata, "key_reduction": {
        "tolerance_mm": tolerance * 1000.0, "max_error_mm": error * 1000.0,
        "keys_before": before, "keys_after": after}}
    return replace(reduced, metadata=metadata)


def _reduce(clip: Clip, rig: Rig, budget: float) -> Clip:
    """The clip with each joint's channels reduced to within `budget` (m) of world motion."""
    frames = clip.frame_count
    lever = levers(rig)
    kept = []
    for joint in range(rig.joint_count):
        translations = clip.local_translations[:, joint]
        rotations = clip.local_rotations[:, joint]

        def translation_error(first, last, values=translations):
            u = ((np.arange(first + 1, last) - first) / (last - first))[:, None]
            between = values[first] + u * (values[last] - values[first])
            return np.linalg.norm(between - values[first + 1:last], axis=-1)

        def rotation_error(first, last, values=rotations, arm=max(lever[joint], 1e-3)):
            u = (np.arange(first + 1, last) - first) / (last - first)
            between = quat.slerp(values[first], values[last], u)
            return quat.angle_between(between, values[first + 1:last]) * arm

        kept.append((_kept(translation_error, frames, budget / 2),
                     _kept(rotation_error, frames, budget / 2)))
    return replace(clip, kept=tuple(kept))


def played_back(clip: Clip) -> tuple[np.ndarray, np.ndarray]:
    """Local translations and rotations at every frame, interpolated from the kept keys as an
    importer's LINEAR (slerp for rotations) would."""
    translations = np.empty(clip.local_translations.shape)
    rotations = np.empty(clip.local_rotations.shape)
    frames = np.arange(clip.frame_count)
    for joint, (kept_translations, kept_rotations) in enumerate(clip.kept):
        for axis in range(3):
            translations[:, joint, axis] = np.interp(
                frames, kept_translations, clip.local_translations[kept_translations, joint, axis])
        span = np.clip(np.searchsorted(kept_rotations, frames, side="right") - 1, 0,
                       len(kept_rotations) - 2)
        first, last = kept_rotations[span], kept_rotations[span + 1]
        u = (frames - first) / np.maximum(last - first, 1)
        rotations[:, joint] = quat.slerp(clip.local_rotations[first, joint],
                                         clip.local_rotations[last, joint], u)
    return translations, rotations


def world_error(reduced: Clip, original: Clip, rig: Rig) -> float:
    """The largest distance (m) between any joint's world position in the played-back reduced
    clip and in the original, over every frame."""
    translations, rotations = played_back(reduced)
    worst = 0.0
    for start in range(0, original.frame_count, 8192):
        part = slice(start, start + 8192)
        got = forward_kinematics(rig.parents, translations[part], rotations[part])[0]
        want = forward_kinematics(rig.parents, original.local_translations[part],
                                  original.local_rotations[part])[0]
        worst = max(worst, float(np.linalg.norm(got - want, axis=-1).max()))
    return worst
