"""Key reduction: as few keys as keep every joint's world position within a tolerance when an
importer interpolates them linearly (slerp for rotations).

Three steps, each cheap and each measured rather than trusted:

1. Select. Each joint channel alone keeps the keys that bound its own world motion error by
   SELECT_SHARE times the tolerance (Douglas-Peucker over time). A rotation error of angle a
   moves the joint's descendants by at most a times the distance to its farthest one (its lever).
2. Fit. A key need not hold the baked sample: the kept keys' values move to the least-squares
   fit of every frame of the channel. Between two samples on a curve the chord errs to one side
   only; the fitted line errs to both and less far (0.7x on a sine keyed every 5 frames), so
   the same keys reach further.
3. Repair. The clip is played back and every joint's world position measured by forward
   kinematics. At each frame where some joint is off by more than the tolerance, the ancestor
   channel that moves that joint most there is made exact at that frame (a key holding the
   sample); repeated until none is off. Errors of a chain's joints rarely line up, so this adds
   keys only where they do, where shrinking every channel's share would add them everywhere.

The first and last keys of every channel hold their samples, so a loop stays closed.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from . import quat
from .clip import Clip, frozen
from .kinematics import forward_kinematics
from .skeleton import Rig, rest_model_transforms

# Each channel is selected alone within this many tolerances: the fit brings its error to about
# half, and the repair pays where a chain's errors add up. Measured on the 10 s, 60 fps trot at
# 1 mm: 1.0 gives 3.99x fewer keys, 1.5 gives 4.09x, 2.0 gives 4.06x.
SELECT_SHARE = 1.5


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


def reduce_keys(clip: Clip, rig: Rig, tolerance: float) -> Clip:
    """The clip with `kept` key frames per joint channel (the glTF writer writes only those, with
    the values the clip holds at them, fitted) and `metadata["key_reduction"]` saying what it
    saved and the largest world error (m -> mm) measured by playing it back."""
    translations = np.array(clip.local_translations)
    rotations = np.array(clip.local_rotations)
    kept_translations, kept_rotations = _select(clip, rig, SELECT_SHARE * tolerance)
    for joint in range(rig.joint_count):
        translations[:, joint] = _fitted_translations(translations[:, joint],
                                                      kept_translations[:, joint])
        rotations[:, joint] = _fitted_rotations(rotations[:, joint], kept_rotations[:, joint])
    error = _repair(clip, rig, tolerance, translations, rotations, kept_translations,
                    kept_rotations)
    kept = tuple((np.flatnonzero(kept_translations[:, joint]),
                  np.flatnonzero(kept_rotations[:, joint])) for joint in range(rig.joint_count))
    metadata = {**clip.metadata, "key_reduction": {
        "tolerance_mm": tolerance * 1000.0, "max_error_mm": error * 1000.0,
        "keys_before": 2 * rig.joint_count * clip.frame_count,
        "keys_after": int(kept_translations.sum() + kept_rotations.sum())}}
    return replace(clip, local_translations=frozen(translations),
                   local_rotations=frozen(rotations), kept=kept, metadata=metadata)


def _select(clip: Clip, rig: Rig, share: float) -> tuple[np.ndarray, np.ndarray]:
    """Key masks (F, J) of translations and rotations, each channel within `share` (m)."""
    frames = clip.frame_count
    lever = np.maximum(levers(rig), 1e-3)
    kept_translations = np.zeros((frames, rig.joint_count), dtype=bool)
    kept_rotations = np.zeros((frames, rig.joint_count), dtype=bool)
    for joint in range(rig.joint_count):
        translations = clip.local_translations[:, joint]
        rotations = clip.local_rotations[:, joint]

        def translation_error(first, last, values=translations):
            u = ((np.arange(first + 1, last) - first) / (last - first))[:, None]
            between = values[first] + u * (values[last] - values[first])
            return np.linalg.norm(between - values[first + 1:last], axis=-1)

        def rotation_error(first, last, values=rotations, arm=lever[joint]):
            u = (np.arange(first + 1, last) - first) / (last - first)
            between = quat.slerp(values[first], values[last], u)
            return quat.angle_between(between, values[first + 1:last]) * arm

        kept_translations[_douglas_peucker(translation_error, frames, share), joint] = True
        kept_rotations[_douglas_peucker(rotation_error, frames, share), joint] = True
    return kept_translations, kept_rotations


def _douglas_peucker(error_between, frames: int, tolerance: float) -> list[int]:
    """The frames to keep: split each span at its worst frame until every frame of it is within
    tolerance. error_between(a, b) -> errors (b - a - 1,) of the frames strictly inside a..b
    when only a and b are kept."""
    keep = [0, frames - 1]
    spans = [(0, frames - 1)]
    while spans:
        first, last = spans.pop()
        if last - first < 2:
            continue
        errors = error_between(first, last)
        worst = int(np.argmax(errors))
        if errors[worst] > tolerance:
            middle = first + 1 + worst
            keep.append(middle)
            spans += [(first, middle), (middle, last)]
    return keep


def _spans(kept: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For a key mask (F,): the key frames (K,), and for every frame the span it lies in (F,)
    (keys s and s + 1) and how far along it (F,), 0 at key s and 1 at key s + 1."""
    keys = np.flatnonzero(kept)
    frames = np.arange(len(kept))
    span = np.clip(np.searchsorted(keys, frames, side="right") - 1, 0, len(keys) - 2)
    along = (frames - keys[span]) / (keys[span + 1] - keys[span])
    return keys, span, along


def _played(values: np.ndarray, kept: np.ndarray, rotation: bool) -> np.ndarray:
    """Every frame (F, C) of a channel interpolated from its values at the kept frames."""
    keys, span, along = _spans(kept)
    first, last = values[keys[span]], values[keys[span + 1]]
    if rotation:
        return quat.slerp(first, last, along)
    return first + along[:, None] * (last - first)


def _offsets(residuals: np.ndarray, kept: np.ndarray) -> np.ndarray:
    """(K, 3): the changes to the key values whose linear interpolation best fits `residuals`
    (F, 3), the samples less the chord between the kept samples, in the least-squares sense,
    the first and last key held. The normal equations of the hat basis are tridiagonal."""
    keys, span, along = _spans(kept)
    count = len(keys)
    before, after = 1.0 - along, along
    diagonal = (np.bincount(span, before * before, count)
                + np.bincount(span + 1, after * after, count))
    coupling = np.bincount(span, before * after, count - 1)
    right = np.stack([np.bincount(span, before * residuals[:, axis], count)
                      + np.bincount(span + 1, after * residuals[:, axis], count)
                      for axis in range(3)], axis=-1)
    diagonal[[0, -1]] = 1.0
    coupling[[0, -1]] = 0.0
    right[[0, -1]] = 0.0
    return _solve_tridiagonal(coupling, diagonal, right)


def _solve_tridiagonal(coupling: np.ndarray, diagonal: np.ndarray,
                       right: np.ndarray) -> np.ndarray:
    """x (K, 3) with coupling[k-1] x[k-1] + diagonal[k] x[k] + coupling[k] x[k+1] = right[k]
    (the Thomas algorithm; the matrix is symmetric and diagonally dominant)."""
    count = len(diagonal)
    scale = np.empty(count)
    solution = np.empty(right.shape)
    scale[0] = diagonal[0]
    solution[0] = right[0]
    for k in range(1, count):
        factor = coupling[k - 1] / scale[k - 1]
        scale[k] = diagonal[k] - factor * coupling[k - 1]
        solution[k] = right[k] - factor * solution[k - 1]
    solution[-1] /= scale[-1]
    for k in range(count - 2, -1, -1):
        solution[k] = (solution[k] - coupling[k] * solution[k + 1]) / scale[k]
    return solution


def _fitted_translations(values: np.ndarray, kept: np.ndarray) -> np.ndarray:
    """(F, 3) the channel with its kept frames moved to the least-squares fit."""
    if kept.sum() < 3:
        return values
    residuals = values - _played(values, kept, rotation=False)
    fitted = values.copy()
    fitted[kept] += _offsets(residuals, kept)
    return fitted


def _fitted_rotations(values: np.ndarray, kept: np.ndarray) -> np.ndarray:
    """(F, 4) the channel with its kept frames turned to the least-squares fit. The residual of
    a frame is the small rotation (a rotation vector, rad) from the slerped chord to its
    sample; a key turned by a small rotation moves the slerp next to it by about that rotation
    times the hat weight (to first order), so the fit is linear in rotation vectors."""
    if kept.sum() < 3:
        return values
    chord = _played(values, kept, rotation=True)
    residuals = _rotation_vectors(quat.multiply(quat.conjugate(chord), values))
    offsets = _offsets(residuals, kept)
    angle = np.linalg.norm(offsets, axis=-1)
    axis = offsets / np.maximum(angle, 1e-300)[:, None]
    fitted = values.copy()
    fitted[kept] = quat.multiply(values[kept], quat.about_axis(axis, angle))
    return fitted


def _rotation_vectors(q: np.ndarray) -> np.ndarray:
    """(..., 3) axis times angle (rad, -pi..pi) of unit quaternions (..., 4)."""
    q = np.where((q[..., 3] < 0)[..., None], -q, q)
    length = np.linalg.norm(q[..., :3], axis=-1)
    angle = 2.0 * np.arctan2(length, q[..., 3])
    return q[..., :3] * (angle / np.maximum(length, 1e-300))[..., None]


def _repair(clip: Clip, rig: Rig, tolerance: float, translations: np.ndarray,
            rotations: np.ndarray, kept_translations: np.ndarray,
            kept_rotations: np.ndarray) -> float:
    """Make channels exact at frames where some joint is off by more than `tolerance` (m), in
    place, until none is; returns the largest error (m) left. Per pass, only the frames where
    the error peaks are repaired: a key there also pulls in the frames around it."""
    parents = rig.parents
    above = np.eye(rig.joint_count, dtype=bool)  # above[k, a]: a is k or one of its ancestors
    for joint, parent in enumerate(parents):
        if parent >= 0:
            above[joint] |= above[parent]
    lever = np.maximum(levers(rig), 1e-3)
    want = forward_kinematics(parents, clip.local_translations, clip.local_rotations)[0]
    while True:
        played_translations, played_rotations = played_back(
            clip, translations, rotations, kept_translations, kept_rotations)
        got = forward_kinematics(parents, played_translations, played_rotations)[0]
        errors = np.linalg.norm(got - want, axis=-1)  # (F, J) m
        worst = errors.max(axis=1)
        padded = np.concatenate([[0.0], worst, [0.0]])
        peaks = np.flatnonzero((worst > tolerance) & (worst >= padded[:-2])
                               & (worst >= padded[2:]))
        if len(peaks) == 0:
            return float(worst.max())
        joint = errors[peaks].argmax(axis=1)
        # What each channel moves that joint at that frame: a translation error by itself, a
        # rotation error by its angle times the distance from the turning joint.
        moved_by_translation = (np.linalg.norm(played_translations[peaks]
                                               - clip.local_translations[peaks], axis=-1)
                                * above[joint])
        distance = np.linalg.norm(want[peaks, joint][:, None] - want[peaks], axis=-1)
        moved_by_rotation = (quat.angle_between(played_rotations[peaks],
                                                clip.local_rotations[peaks])
                             * np.minimum(distance, lever) * above[joint])
        by_rotation = moved_by_rotation.max(axis=1) >= moved_by_translation.max(axis=1)
        for chosen, values, kept, exact, moved in (
                (by_rotation, rotations, kept_rotations, clip.local_rotations, moved_by_rotation),
                (~by_rotation, translations, kept_translations, clip.local_translations,
                 moved_by_translation)):
            frames = peaks[chosen]
            channels = moved[chosen].argmax(axis=1)
            values[frames, channels] = exact[frames, channels]
            kept[frames, channels] = True


def played_back(clip: Clip, translations: np.ndarray | None = None,
                rotations: np.ndarray | None = None, kept_translations: np.ndarray | None = None,
                kept_rotations: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Local translations (F, J, 3) and rotations (F, J, 4) at every frame, interpolated from the
    key values at the kept frames as an importer's LINEAR would: of a reduced clip by default,
    or of the values and (F, J) key masks given."""
    if translations is None:
        translations, rotations = clip.local_translations, clip.local_rotations
        kept_translations = np.zeros(translations.shape[:2], dtype=bool)
        kept_rotations = np.zeros(translations.shape[:2], dtype=bool)
        for joint, (translation_frames, rotation_frames) in enumerate(clip.kept):
            kept_translations[translation_frames, joint] = True
            kept_rotations[rotation_frames, joint] = True
    played_translations = np.empty(translations.shape)
    played_rotations = np.empty(rotations.shape)
    for joint in range(translations.shape[1]):
        played_translations[:, joint] = _played(translations[:, joint],
                                                kept_translations[:, joint], rotation=False)
        played_rotations[:, joint] = _played(rotations[:, joint], kept_rotations[:, joint],
                                             rotation=True)
    return played_translations, played_rotations
