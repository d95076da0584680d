"""The pipeline: gait spec + skeleton + settings -> Clip and what the bake measured.

    stride phase (clip.py) -> body oscillations (gait.py, eq. 1, 2, 4) -> body FK
    -> leg cycle and toe targets (gait.py) -> leg IK and hoof FK (kinematics.py) -> Clip
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from . import gait, metrics, quat
from .clip import Clip, frozen, loop_timing
from .kinematics import forward_kinematics, solve_legs
from .skeleton import LEG_NAMES, Skeleton, rest_model_transforms
from .spec import GaitSpec


@dataclass(frozen=True)
class Settings:
    """How to sample: frames per second, strides in the clip, and root motion."""

    fps: int = 30
    cycles: int = 1
    in_place: bool = False  # True: the root stays at the origin; the speed goes in the metadata


@dataclass(frozen=True)
class Pose:
    """Local transforms over frames, plus what the IK could not reach.

    local_translations (F, J, 3) m, local_rotations (F, J, 4), unreached (F, L) bool.
    """

    local_translations: np.ndarray
    local_rotations: np.ndarray
    unreached: np.ndarray


def pose(spec: GaitSpec, skeleton: Skeleton, stride_phase: np.ndarray) -> Pose:
    """The travelling pose at each stride phase (F,): every frame independent of the others."""
    frames = len(stride_phase)
    joints = skeleton.joint_count
    translations = np.broadcast_to(skeleton.rest_translations, (frames, joints, 3)).copy()
    rotations = np.broadcast_to(skeleton.rest_rotations, (frames, joints, 4)).copy()

    def turn(joint: int, rotation: np.ndarray) -> None:
        rotations[:, joint] = quat.multiply(rotations[:, joint], rotation)

    # Root motion: the body travels stride_length per stride toward +Z.
    translations[:, 0, 2] += spec.stride_length * stride_phase
    translations[:, skeleton.pelvis, 1] += spec.trunk_height + gait.trunk_bounce(spec,
                                                                                  stride_phase)
    turn(skeleton.pelvis, quat.about_x(gait.trunk_pitch(spec, stride_phase)))
    flex = quat.about_x(gait.spine_flex(spec, stride_phase))
    for joint, yaw in zip(skeleton.spine,
                          gait.spine_swing(spec, stride_phase, len(skeleton.spine)).T):
        turn(joint, quat.multiply(flex, quat.about_y(yaw)))
    translations[:, skeleton.spine[-1], 2] += gait.sternum_offset(spec, stride_phase)
    # Positive about X tips a joint's forward-pointing bone down: the neck rises by minus its
    # angle, the tail (pointing back) by plus.
    turn(skeleton.neck[0], quat.about_x(np.full(frames, -(spec.high + spec.head_high))))
    nod = gait.head_nod(spec, stride_phase) / len(skeleton.neck)
    for joint in skeleton.neck:
        turn(joint, quat.about_x(nod))
    turn(skeleton.head, quat.about_x(np.full(frames, -spec.head_pos)))
    turn(skeleton.tail[0], quat.about_x(np.full(frames, spec.high)))
    for joint, yaw in zip(skeleton.tail, gait.tail_swing(spec, stride_phase,
                                                           len(skeleton.tail)).T):
        turn(joint, quat.about_y(yaw))

    body_positions, body_rotations = forward_kinematics(skeleton.parents, translations, rotations)
    rest_positions, _ = rest_model_transforms(skeleton)
    cycle = gait.leg_cycle(spec, stride_phase)
    is_fore = np.array([leg.is_fore for leg in skeleton.legs])
    leg_rotations, unreached = solve_legs(
        skeleton, body_positions, body_rotations,
        toe_targets=gait.toe_targets(spec, cycle, rest_positions[skeleton.hoof_joints]),
        hoof_pitch=gait.hoof_pitch(spec, cycle),
        carpus_flex=gait.carpus_flex(spec, cycle, is_fore),
        coffin_flex=gait.coffin_flex(spec, cycle))
    for joint, rotation in leg_rotations.items():
        rotations[:, joint] = rotation
    return Pose(translations, quat.normalize(rotations), unreached)


@dataclass(frozen=True)
class Bake:
    clip: Clip
    report: dict


def bake(spec: GaitSpec, skeleton: Skeleton, settings: Settings) -> Bake:
    """Sample the gait into a looping clip and measure what came out."""
    timing = loop_timing(spec.stride_frequency, settings.fps, settings.cycles)
    # The rounded stride keeps the asked speed; the stride length follows.
    spec = replace(spec, stride_frequency=timing.stride_frequency)
    result = pose(spec, skeleton, timing.stride_phase())
    translations = result.local_translations
    if settings.in_place:
        translations[:, 0] = skeleton.rest_translations[0]
    metadata = {
        "generator": "quadbake",
        "gait": spec.name,
        "root_motion": "in_place" if settings.in_place else "travel",
        "speed_m_s": spec.speed,
        "stride_frequency_hz": timing.stride_frequency,
        "stride_length_m": spec.stride_length,
        "fps": settings.fps,
        "strides": settings.cycles,
    }
    clip = Clip(name=spec.name, fps=settings.fps, times=frozen(timing.key_times()),
                local_translations=frozen(translations),
                local_rotations=frozen(quat.hemisphere_continuous(result.local_rotations)),
                metadata=metadata)
    report = _report(spec, skeleton, clip, timing.frames_per_stride, result.unreached)
    return Bake(clip, report)


def _report(spec: GaitSpec, skeleton: Skeleton, clip: Clip, frames_per_stride: int,
            unreached: np.ndarray) -> dict:
    """What the bake asked for, beside what metrics measured of the clip it made."""
    measured = metrics.measure(clip, skeleton)
    for index, name in enumerate(LEG_NAMES):
        measured["legs"][name]["unreached_ik_frames"] = int(unreached[:, index].sum())
    return {
        "gait": spec.name,
        "source": spec.source,
        "skeleton": skeleton.name,
        "fps": clip.fps,
        "frames": clip.frame_count,
        "frames_per_stride": frames_per_stride,
        "root_motion": clip.metadata["root_motion"],
        "asked": {"stride_frequency_hz": spec.stride_frequency, "speed_m_s": spec.speed,
                  "stride_length_m": spec.stride_length},
        **measured,
    }
