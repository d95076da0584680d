"""The pipeline: a gait (or a sequence of gaits) + skeleton + settings -> clips and what the bake
measured.

    track of values over time (model/timeline.py) -> stride phase, travel, oscillator cycles
    -> body oscillations (model/procedural.py, eq. 1, 2, 4)
    -> the animator's layer on the body (model/layers.py) -> body FK
    -> leg cycle and toe targets (model/procedural.py) -> leg IK and hoof FK (rig/kinematics.py)
    -> the animator's layer on the legs -> root motion mode -> Clip
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path

import numpy as np

from .errors import QuadbakeError
from .model import layers, procedural
from .model.spec import GaitSpec, Keys, Sequence
from .model.timeline import Track, every_value, spun, stands_turning, track_of
from .rig import quat
from .rig.clip import Clip, frozen, loop_timing
from .rig.compose import compose
from .rig.kinematics import forward_kinematics, solve_legs, wrap
from .rig.legs import LEG_NAMES, foot_carrier
from .rig.ground import LEVEL
from .rig.playback import hoof_strays
from .rig.retarget import Retargeted, to_rig
from .rig.skeleton import Skeleton, hip_height, rest_model_transforms
from .rig.soles import pitch_of, rolled
from .settings import Settings


@dataclass(frozen=True)
class Pose:
    """Local transforms over frames, plus what the IK could not reach.

    local_translations (F, J, 3) m, local_rotations (F, J, 4), unreached (F, L) bool; the root
    travels toward +Z.
    """

    local_translations: np.ndarray
    local_rotations: np.ndarray
    unreached: np.ndarray


def trunk_length(skeleton: Skeleton) -> float:
    """Metres from the sacrum (pelvis) forward to the withers (the last spine joint), at rest."""
    positions, _ = rest_model_transforms(skeleton)
    return float(positions[skeleton.spine[-1], 2] - positions[skeleton.pelvis, 2])


def pose(track: Track, skeleton: Skeleton, times: np.ndarray, with_layer: bool = True) -> Pose:
    """The travelling pose at `times` (F,) s: each frame depends only on its own time."""
    values = track.values(times)
    stride_phase = track.stride_phase(times)
    frames, joints = len(times), skeleton.joint_count
    translations = np.broadcast_to(skeleton.rest_translations, (frames, joints, 3)).copy()
    rotations = np.broadcast_to(skeleton.rest_rotations, (frames, joints, 4)).copy()

    def turn(joint: int, rotation: np.ndarray) -> None:
        rotations[:, joint] = quat.multiply(rotations[:, joint], rotation)

    def cycles(harmonic: str) -> np.ndarray:
        return track.cycles(harmonic, times)

    travel = track.travel(times)
    path = track.path
    if path is None:
        translations[:, 0, 2] += travel
    else:  # the root on the way, heading along it
        way_x, way_height, way_z, heading, slope = path.at(travel)
        translations[:, 0] += np.stack([way_x, way_height, way_z], axis=-1)
        rotations[:, 0] = quat.multiply(quat.about_y(heading), rotations[:, 0])
    pitch = procedural.trunk_pitch(values, cycles("pitches_per_stride"))
    # Pitching about a point `pitch_pivot` of the way from sacrum to withers: the pelvis rises
    # as the nose goes down (positive pitch) by the pivot's distance times the sine. (The
    # pivot's fore-aft shift, its distance times 1 - cos, is under a millimetre at these
    # angles and left out, so the pelvis's own travel stays the body's.)
    pivot = values.pitch_pivot * trunk_length(skeleton)
    translations[:, skeleton.pelvis, 1] += values.trunk_height + procedural.trunk_bounce(
        values, cycles("bounces_per_stride")) + pivot * np.sin(pitch)
    turn(skeleton.pelvis, quat.about_x(pitch))
    flex = quat.about_x(procedural.spine_flex(values, cycles("spine_flexes_per_stride")))
    swing = procedural.spine_swing(values, cycles("spine_c_error"), len(skeleton.spine))
    for joint, yaw in zip(skeleton.spine, swing.T):
        turn(joint, quat.multiply(flex, quat.about_y(yaw)))
    translations[:, skeleton.spine[-1], 2] += procedural.sternum_offset(
        values, stride_phase) + procedural.spine_stretch(values, cycles("spine_flexes_per_stride"))
    # Positive about X tips a joint's forward-pointing bone down: the neck rises by minus its
    # angle, the tail (pointing back) by plus.
    turn(skeleton.neck[0], quat.about_x(-(values.high + values.head_high)))
    nod = procedural.head_nod(values, cycles("head_oscillation")) / len(skeleton.neck)
    for joint in skeleton.neck:
        turn(joint, quat.about_x(nod))
    turn(skeleton.head, quat.about_x(-values.head_pos))
    if skeleton.tail:  # a template may have none (a bobtail, a rig without one)
        turn(skeleton.tail[0], quat.about_x(values.high + values.tail_carriage))
    tail = procedural.tail_swing(values, cycles("tail_swing"), len(skeleton.tail))
    for joint, yaw in zip(skeleton.tail, tail.T):
        turn(joint, quat.about_y(yaw))

    if path is not None:
        curvature = procedural.body_curvature(values, trunk_length(skeleton))
        # On the spot the body has no speed to lean with (its speed is its hooves' round it).
        leaning = np.zeros(len(times)) if track.pivot else procedural.turn_lean(values)
        crest = _crest_drop(skeleton, values, path, travel, way_height, slope)
        body_yaw = _on_the_way(skeleton, values, curvature, slope, leaning, translations,
                               rotations, crest)

    body_layer, leg_layer = layers.split(track.layer(times) if with_layer else [], skeleton,
                                         skeleton.layer_aliases)
    compose(body_layer, skeleton, translations, rotations)
    body_positions, body_rotations = forward_kinematics(skeleton.parents, translations, rotations)
    rest_positions, _ = rest_model_transforms(skeleton)
    cycle = procedural.leg_cycle(track.events, times)
    is_fore = np.array([leg.is_fore for leg in skeleton.legs])
    rest_toes = rest_positions[skeleton.hoof_joints]
    toes = procedural.toe_targets(values, cycle, rest_toes)
    hoof_pitch = procedural.hoof_pitch(values, cycle, is_fore)
    coffin_flex = procedural.coffin_flex(values, cycle, is_fore)
    if skeleton.soles is not None:  # a rig's feet roll on their soles, not about a point
        toes = _on_soles(skeleton, toes, hoof_pitch + coffin_flex, None, pitched=True)
    aimed_toes, aimed_pitch = procedural.blade_aim(
        values, cycle, rest_toes, skeleton.rest_translations[0, 2] + travel, toes, hoof_pitch)
    hoof_yaw = aimed_yaw = twist = None
    if path is not None:
        # The straight way's hooves laid on the path: each keeps its spot, turned to the way's
        # heading there and flat on its slope; each leg turns about its own length at the hip
        # or shoulder by as much as its hoof's heading differs from its girdle's.
        *_, hoof_yaw, toe_slope = path.at(toes[..., 2])
        *_, aimed_yaw, aimed_slope = path.at(aimed_toes[..., 2])
        rest_along = np.broadcast_to(rest_toes[:, 2] - rest_positions[0, 2], toes.shape[:2])
        toes, aimed_toes = path.place(toes, rest_along), path.place(aimed_toes, rest_along)
        hoof_pitch, aimed_pitch = hoof_pitch - toe_slope, aimed_pitch - aimed_slope
        if skeleton.soles is not None:  # over a crest or a hollow, a sole's far end too
            toes = _above_ground(skeleton, toes, quat.multiply(
                quat.about_y(hoof_yaw), quat.about_x(hoof_pitch + coffin_flex)), path.ground(),
                pitched=True)
        girdles = [skeleton.parents[leg.joint("scapula" if leg.is_fore else "femur")]
                   for leg in skeleton.legs]
        twist = wrap(hoof_yaw - heading[:, None] - body_yaw[:, girdles])
    def solved(toes: np.ndarray) -> tuple[dict[int, np.ndarray], np.ndarray]:
        return solve_legs(
            skeleton, body_positions, body_rotations, toe_targets=toes, hoof_pitch=hoof_pitch,
            blade_aim=(aimed_toes, aimed_pitch, aimed_yaw),
            carpus_flex=procedural.carpus_flex(values, cycle, is_fore),
            coffin_flex=coffin_flex, hoof_yaw=hoof_yaw, leg_twist=twist,
            hock_extension=procedural.hock_extension(values, cycle, is_fore))

    leg_rotations, unreached = solved(toes)
    rolling = skeleton.soles is not None and any(leg.two_bone for leg in skeleton.legs)
    for _ in range(ROLL_SOLVES if rolling else 0):
        # A 2-bone leg's foot turns with its lower bone, which the solve sets: rolled as far as
        # it turned, the bone turns a little less (its target moves by millimetres against a
        # bone of decimetres), and is solved again, the roll taken from the planted targets.
        turns = world_turns = np.stack([
            _world_turn(skeleton, body_rotations, leg_rotations, leg.joint(foot_carrier(leg)))
            for leg in skeleton.legs], axis=1)
        if path is not None and hoof_yaw is not None:  # relative to the ground under the foot
            turns = quat.multiply(quat.about_x(toe_slope), quat.multiply(
                quat.conjugate(quat.about_y(hoof_yaw)), turns))
        rolled_toes = _on_soles(skeleton, toes, pitch_of(turns), hoof_yaw, pitched=False)
        if path is not None:
            rolled_toes = _above_ground(skeleton, rolled_toes, world_turns, path.ground(),
                                        pitched=False)
        leg_rotations, unreached = solved(rolled_toes)
    for joint, rotation in leg_rotations.items():
        rotations[:, joint] = rotation
    compose(leg_layer, skeleton, translations, rotations)
    return Pose(translations, quat.normalize(rotations), unreached)


# Solves of a rig with 2-bone legs after its first, each rolling the feet as the last turned
# them: on the test toy (hip 0.3 m, round feet) the third leaves 0.1 mm of sink at the keys.
ROLL_SOLVES = 3


def _on_soles(skeleton: Skeleton, toes: np.ndarray, pitch: np.ndarray,
              heading: np.ndarray | None, pitched: bool) -> np.ndarray:
    """Toe targets (F, L, 3) m moved so that each foot rolls on its sole (Skeleton.soles,
    rig/soles.py) at `pitch` (F, L) rad relative to the ground: of the feet that turn with the
    contact's joint (`pitched`), or of the 2-bone legs' feet. Raised above the ground, and
    carried ahead along each hoof's heading (F, L) rad, left of +Z, or +Z (None). The height
    above the ground is the targets' own y (before a path places them; after, on slopes of
    some degrees, the ground's normal is within a per cent of it)."""
    assert skeleton.soles is not None
    moved = toes.copy()
    for index, (leg, sole) in enumerate(zip(skeleton.legs, skeleton.soles)):
        if leg.two_bone == pitched:
            continue
        lift, roll = rolled(sole, pitch[:, index])
        yaw = 0.0 if heading is None else heading[:, index]
        moved[:, index] += np.stack([roll * np.sin(yaw), lift, roll * np.cos(yaw)], axis=-1)
    return moved


def _above_ground(skeleton: Skeleton, toes: np.ndarray, turns: np.ndarray, ground,
                  pitched: bool) -> np.ndarray:
    """Toe targets (F, L, 3) world m raised where a point of a foot's sole, the foot turned by
    `turns` (F, L, 4) world, would be below `ground` (a Ground or WindingGround): a sole
    straddling a crest, which its pitch over the slope under the contact does not see. Of the
    feet that turn with the contact's joint (`pitched`), or of the 2-bone legs' feet."""
    assert skeleton.soles is not None
    raised = toes.copy()
    for index, (leg, sole) in enumerate(zip(skeleton.legs, skeleton.soles)):
        if leg.two_bone == pitched or not len(sole.support):
            continue
        points = toes[:, index, None] + quat.rotate(turns[:, index, None], sole.support[None])
        below = np.broadcast_to(ground.under(points), points.shape[:-1]) - points[..., 1]
        raised[:, index, 1] += np.maximum(below.max(axis=1), 0.0)
    return raised


def _world_turn(skeleton: Skeleton, body_rotations: np.ndarray,
                leg_rotations: dict[int, np.ndarray], joint: int) -> np.ndarray:
    """(F, 4) the world rotation of a leg joint of a canonical skeleton (no rest rotations):
    the body's above the leg, then each solved joint's down to it."""
    chain = []
    while joint in leg_rotations:
        chain.append(joint)
        joint = int(skeleton.parents[joint])
    world = body_rotations[:, joint]
    for below in reversed(chain):
        world = quat.multiply(world, leg_rotations[below])
    return world


def _crest_drop(skeleton: Skeleton, values, path, travel: np.ndarray, height: np.ndarray,
                slope: np.ndarray) -> np.ndarray:
    """How far (F,) m the ground where the legs reach falls below the trunk's line over a
    crest, where the way turns from uphill to down: the trunk pitches with the ground beneath
    its root, so a hind hoof leaving behind on the climb, or a fore hoof landing ahead down
    the far side, would be out of reach by that much. Read at each girdle's reach along the way
    (its distance from the root and procedural.stance_reach, as slope_crouch); 0 on straight
    slopes and in hollows. height, slope (F,): the way's at the root's `travel` (path.at)."""
    rest_positions, _ = rest_model_transforms(skeleton)
    girdles = [leg.joint("scapula" if leg.is_fore else "femur") for leg in skeleton.legs]
    along = rest_positions[girdles, 2] - rest_positions[0, 2]
    reach = procedural.stance_reach(values)
    drops = [np.zeros(len(travel))]
    for ahead in (along.max() + reach, along.min() - reach):
        _, there, _, _, _ = path.at(travel + ahead)
        drops.append(height + ahead * np.sin(slope) - there)
    return np.max(drops, axis=0)


def _on_the_way(skeleton: Skeleton, values, curvature: np.ndarray, slope: np.ndarray,
                leaning: np.ndarray, translations: np.ndarray,
                rotations: np.ndarray, crest: np.ndarray) -> np.ndarray:
    """Bend the body along an arc of `curvature` (F,) 1/m through the root, lean it `leaning`
    (F,) rad into the turn and pitch its trunk with the ground's `slope` (F,) rad, carried
    `crest` (F,) m lower over a crest (_crest_drop), in place on the pose's
    local (F, J, 3) translations and (F, J, 4) rotations. Returns each joint's yaw (F, J) rad
    off the root's heading (0 off the body's midline): the body's heading at each girdle.

    Each midline joint (pelvis, spine, neck, head, tail) turns to the arc's heading at the
    middle of its bone, so the spine, neck and tail bend into the turn and the head looks along
    it. The whole body leans about the line on the ground of its outside hooves; the trunk
    pitches about its middle (above the root), so the legs stay upright and the hips and
    withers keep their height over the ground beneath them; head and neck take back the slope's
    pitch, half each, so the head is carried as on the level."""
    rest_positions, _ = rest_model_transforms(skeleton)
    along = rest_positions[:, 2] - rest_positions[0, 2]  # m ahead of the root, at rest
    yaw = np.zeros((len(curvature), skeleton.joint_count))
    # Forward from the pelvis to the head, and back along the tail: each joint takes the arc's
    # heading at the middle of its bone (at the joint itself, for the head and the tail's tip).
    for chain in ((skeleton.pelvis, *skeleton.spine, *skeleton.neck, skeleton.head),
                  skeleton.tail):
        for joint, after in zip(chain, chain[1:] + (None,)):
            place = along[joint] if after is None else 0.5 * (along[joint] + along[after])
            yaw[:, joint] = curvature * place
            if joint != skeleton.pelvis:
                rotations[:, joint] = quat.multiply(rotations[:, joint], quat.about_y(
                    yaw[:, joint] - yaw[:, skeleton.parents[joint]]))
    pelvis = skeleton.pelvis
    translations[:, pelvis, 1] -= procedural.slope_crouch(values, slope) + crest
    left, ahead = procedural.arc_point(curvature,
                                       rest_positions[pelvis, 2] - rest_positions[0, 2])
    offset = translations[:, pelvis] + np.stack([left, np.zeros_like(left), ahead], axis=-1)
    behind = offset[:, 2].copy()
    offset[:, 1] += behind * np.sin(slope)
    offset[:, 2] = behind * np.cos(slope)
    # About +Z by minus the lean tips the body's top toward +X, its left. It leans about the
    # line of its outside hooves, which so keep their legs' length (about the middle, the
    # outside legs would have to grow by the track's half-width times the lean's sine).
    lean = quat.about_z(-leaning)
    track_half_width = np.mean(np.abs(rest_positions[skeleton.hoof_joints, 0]))
    pivot = np.zeros_like(offset)
    pivot[:, 0] = -np.sign(leaning) * track_half_width
    translations[:, pelvis] = quat.rotate(lean, offset - pivot) + pivot
    rotations[:, pelvis] = quat.multiply(
        quat.multiply(lean, quat.about_x(-slope)),
        quat.multiply(quat.about_y(yaw[:, pelvis]), rotations[:, pelvis]))
    for joint in (skeleton.neck[0], skeleton.head):
        rotations[:, joint] = quat.multiply(rotations[:, joint], quat.about_x(0.5 * slope))
    return yaw


@dataclass(frozen=True)
class BakeResult:
    """What a bake made: the clip, the procedural base alone (where Settings.base_layer asked),
    and what the bake measured of them.

    clip, base: Clip (key times (K,) s: every frame, and keys between frames where the hooves
    need them; local translations (K, J, 3) m, local rotations (K, J, 4) (x, y, z, w)).
    skeleton: the Skeleton they animate. track: the gait's values over time.
    frames_per_stride: of a looping clip, else None. unreached: (F, L) bool, the frames whose
    hoof target a leg could not reach (clamped, never NaN). between_keys_m: the most a hoof
    strays between the clip's keys where the bake checked them.
    """

    clip: Clip
    base: Clip | None
    track: Track
    skeleton: Skeleton
    frames_per_stride: int | None
    unreached: np.ndarray
    between_keys_m: float = 0.0
    # Of a retargeted skeleton (rig/retarget.py): the bake on its canonical skeleton, which the
    # clip was carried from. It is what is measured: its legs end at their ground contacts.
    played: BakeResult | None = None

    def warnings(self, frames_only: bool = False) -> list[str]:
        """One line per problem the bake measured (analysis/trouble.py): legs out of reach,
        slip, toes below the ground, duty factors off the published ones, an open loop,
        hooves straying between keys (between whole frames alone where `frames_only`: BVH);
        first, what the rig's file read says of it (its size: inputs/rig_file.UserRig.notes)."""
        notes = list(getattr(getattr(self.skeleton, "rig_file", None), "notes", ()))
        if self.played is not None:
            return notes + self.played.warnings(frames_only) + [
                f"{self.clip.name}: {line}" for line in self._soles[1]]
        from .analysis.trouble import bake_trouble
        return bake_trouble(self.clip, self.skeleton, self.unreached, self.between_keys_m,
                            self.frames_per_stride, frames_only)

    @cached_property
    def report(self) -> dict:
        """The `--report` entry of this clip: asked beside measured (analysis/report.py).
        Measured when first read: measuring costs more than baking."""
        if self.played is not None:
            report = {**self.played.report, "skeleton": self.skeleton.name}
            lowest, _ = self._soles
            if lowest:  # a rig file's feet: how low their mesh goes, not their contacts
                report["legs"] = {name: {**leg, "lowest_toe_height_m": lowest[name]}
                                  for name, leg in report["legs"].items()}
                report["lowest_hoof_height_m"] = min(lowest.values())
            return report
        from .analysis.report import bake_report
        return bake_report(self.track, self.skeleton, self.clip, self.frames_per_stride,
                           self.unreached)

    @cached_property
    def _soles(self) -> tuple[dict[str, float], list[str]]:
        """Of a bake onto a rig file: per leg the lowest its foot's skinned mesh goes, and a
        line per foot that sinks (analysis/soles.py); nothing for quadbake's own skeletons."""
        feet = getattr(self.skeleton, "feet", None)
        if feet is None:
            return {}, []
        from .analysis.soles import sinking
        return sinking(self.skeleton, feet, self.clip)

    @property
    def clips(self) -> list[Clip]:
        """The clip, and the base beside it where there is one."""
        return [self.clip] + ([self.base] if self.base is not None else [])

    def save(self, path: str | Path, format: str | None = None, *,
             tolerance_mm: float | None = None, bvh_units: str = "m") -> Path:
        """Write the clip (and the base, as a second animation `<name>_base`, where there is
        one) to `path`, the format from its suffix unless named: glb, gltf, usda, usdc, usdz,
        bvh, html (a viewer page). tolerance_mm (glTF only): keep only the keys linear
        interpolation needs to hold every joint within that many millimetres. bvh_units: "m" or
        "cm". Written to a temporary file and renamed: a failure leaves no file. Returns the
        path."""
        from . import export
        path = Path(path)
        name = export.check_format(format) if format else export.format_of(path)
        export.check_agrees(path, name)
        clips = self.clips
        if bvh_units not in export.BVH_UNITS:
            raise QuadbakeError(f"bvh_units {bvh_units!r}; expected one of "
                                f"{', '.join(export.BVH_UNITS)}", file=str(path))
        if tolerance_mm is not None:
            if not export.FORMATS[name].several_clips:
                raise QuadbakeError(f"tolerance_mm reduces glTF keys; {name} keys every frame",
                                    file=str(path))
            from .reduce import reduce_keys
            clips = [reduce_keys(clip, self.skeleton, tolerance_mm / 1000.0) for clip in clips]
        export.write(path, self.skeleton, clips, name,
                     export.Options(bvh_units_per_metre=export.BVH_UNITS[bvh_units]))
        return path


def sampling(gait: GaitSpec | Sequence, settings: Settings,
             joints: int) -> tuple[Track, np.ndarray, int | None]:
    """The track to sample, the key times, and the frames per stride of a looping clip (None
    for a clip that does not loop).

    A steady gait loops over whole strides of whole frames: its stride frequency is rounded so a
    stride is a whole number of frames (clip.loop_timing), over settings.cycles strides or the
    whole strides nearest settings.seconds. Anything that changes over time plays for its own
    length: settings.seconds, else the sequence's seconds or the last key's time. A clip of a
    `joints`-joint skeleton too large to bake (check_size) is an error before any allocation.
    """
    if isinstance(gait, GaitSpec) and gait.is_steady:
        cycles = settings.cycles
        if settings.seconds is not None:  # the whole strides nearest that length
            stride = loop_timing(gait.stride_frequency, settings.fps, 1).stride_frequency
            cycles = max(1, int(round(settings.seconds * stride)))
        timing = loop_timing(gait.stride_frequency, settings.fps, cycles)
        check_size(timing.frames_per_stride * cycles + 1, joints, settings.fps)
        steady = replace(gait, stride_frequency=timing.stride_frequency)
        times = timing.key_times()
        return track_of(steady, float(times[-1])), times, timing.frames_per_stride
    track = track_of(gait, settings.seconds)
    frames = max(1, int(round(track.duration * settings.fps)))
    check_size(frames + 1, joints, settings.fps)
    return track, np.arange(frames + 1) / settings.fps, None


# The most memory (bytes) a bake may take: its pose (3 + 4 float64 a joint a key), the keys
# between frames, the writer's own copy and the checks after the bake. An hour of the horse at
# 60 fps peaked at 1.09 GB written as glb and 1.48 GB as BVH (make bench's machine): 163 bytes
# a joint a frame at most; 176 here. 8 GiB: about five hours of the horse at 60 fps.
MOST_CLIP_BYTES = 8 * 2 ** 30
BYTES_PER_JOINT_FRAME = 22 * 8


def check_size(frames: int, joints: int, fps: int) -> None:
    """A QuadbakeError, before anything is allocated, where a clip of `frames` frames of
    `joints` joints would take more than MOST_CLIP_BYTES."""
    needed = frames * joints * BYTES_PER_JOINT_FRAME
    if needed > MOST_CLIP_BYTES:
        hours = MOST_CLIP_BYTES / (joints * BYTES_PER_JOINT_FRAME * fps * 3600)
        raise QuadbakeError(
            f"a clip of {frames:,} frames ({(frames - 1) / fps:,.0f} s at {fps} fps) of "
            f"{joints} joints would take about {needed / 2 ** 30:,.1f} GiB; the most a bake "
            f"takes is {MOST_CLIP_BYTES / 2 ** 30:g} GiB (about {hours:.1f} hours at {fps} fps): "
            "ask for fewer seconds or cycles, or a lower fps")


# Frames posed at a time: bounds the working memory of long clips (every array of a pose is a few
# times frames x joints).
CHUNK_FRAMES = 4096


def pose_in_chunks(track: Track, skeleton: Skeleton, times: np.ndarray,
                   with_layer: bool = True) -> Pose:
    """pose() over `times`, CHUNK_FRAMES at a time, with rotations made hemisphere-continuous
    along the whole clip; the same arrays pose() would give, in bounded working memory."""
    frames, joints = len(times), skeleton.joint_count
    translations = np.empty((frames, joints, 3))
    rotations = np.empty((frames, joints, 4))
    unreached = np.empty((frames, len(skeleton.legs)), dtype=bool)
    previous = None
    for start in range(0, frames, CHUNK_FRAMES):
        part = slice(start, start + CHUNK_FRAMES)
        result = pose(track, skeleton, times[part], with_layer)
        translations[part] = result.local_translations
        rotations[part] = quat.hemisphere_continuous(result.local_rotations, previous)
        unreached[part] = result.unreached
        previous = rotations[part][-1]
    return Pose(translations, rotations, unreached)


# As an engine plays a clip (linearly between keys), a planted hoof stays within this (m) of
# its spot and above the ground by as much: spans that would let it stray further are cut, up
# to SPLITS rounds. The limit promised is 1 mm; the check plays each span at CHECKED_AT, so it
# keeps a margin (the tests play 19 points of every span).
BETWEEN_KEYS_M = 0.5e-3
# A sole's points are held within this share of the hip height between keys, where that is
# closer than BETWEEN_KEYS_M: half the sink a foot's mesh is allowed (analysis/soles.py).
SOLE_STRAY_SHARE = 0.001
SPLITS = 4
MOST_PARTS = 8  # a span cut at once into at most this many
# Where a span is played to check it: a chord strays furthest near its middle, where these two
# points see 8/9 of a parabola's peak (the margin below 1 mm covers the rest).
CHECKED_AT = (1.0 / 3.0, 2.0 / 3.0)
# A span in which a hoof lands or lifts is also played near its ends, where the toe can dip
# below the ground beside the planted key.
CHECKED_NEAR_LANDING = (0.1, 0.2, 0.8, 0.9)


def keyed_pose(track: Track, skeleton: Skeleton, frames: np.ndarray,
               with_layer: bool = True) -> tuple[np.ndarray, Pose, float]:
    """The key times (K,), the pose at them (every frame of `frames`, and the keys between
    frames that the hooves need: _split_where_hooves_stray, judged on the travelling pose,
    where planted hooves stand still) and the most (m) a hoof strays between them where the
    split checked. CHUNK_FRAMES frames at a time, so that long clips keep
    bounded working memory; rotations hemisphere-continuous along the whole clip; `unreached`
    of the frames alone."""
    last = len(frames) - 1
    keys = _Keys(skeleton.joint_count)
    unreached = []
    previous = None
    worst = 0.0
    for start in range(0, last, CHUNK_FRAMES):
        stop = min(start + CHUNK_FRAMES, last)  # frames start ..= stop; the next chunk starts at stop
        posed = pose(track, skeleton, frames[start:stop + 1], with_layer)
        times, translations, rotations, strays = _split_where_hooves_stray(
            track, skeleton, frames[start:stop + 1], posed, with_layer)
        worst = max(worst, strays)
        rotations = quat.hemisphere_continuous(rotations, previous)
        keep = slice(None) if stop == last else slice(0, -1)
        keys.append(times[keep], translations[keep], rotations[keep],
                    expected=round(len(times) / (stop - start) * (last - start)))
        unreached.append(posed.unreached[keep if stop == last else slice(0, -1)])
        previous = rotations[keep][-1]
    return keys.times(), Pose(*keys.pose(), np.concatenate(unreached)), worst


class _Keys:
    """The keys of a clip, chunk by chunk, in arrays made about as large as the clip will need
    (from the keys per frame of the chunks so far), grown only where it needs more: an hour's
    clip holds 0.7 GB of pose, which gathering the chunks and then joining them would hold
    twice."""

    def __init__(self, joints: int):
        self.count = 0
        self.arrays: tuple[np.ndarray, ...] = (np.empty(0), np.empty((0, joints, 3)),
                                               np.empty((0, joints, 4)))

    def append(self, *parts: np.ndarray, expected: int) -> None:
        needed = self.count + len(parts[0])
        if needed > len(self.arrays[0]):
            size = max(needed, self.count + expected)
            grown = tuple(np.empty((size,) + array.shape[1:]) for array in self.arrays)
            for old, new in zip(self.arrays, grown):
                new[:self.count] = old[:self.count]
            self.arrays = grown
        for array, part in zip(self.arrays, parts):
            array[self.count:needed] = part
        self.count = needed

    def times(self) -> np.ndarray:
        return self.arrays[0][:self.count]

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        return self.arrays[1][:self.count], self.arrays[2][:self.count]


def _with_soles(skeleton: Skeleton, translations: np.ndarray, rotations: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The parents, the points to watch, and the keys' local translations and rotations of a
    skeleton for hoof_strays, and how far (m) each point may stray: its contacts,
    BETWEEN_KEYS_M; where its feet roll on their soles (Skeleton.soles), each support point of
    a sole too, as a joint of its own fixed on the joint that carries the foot, held within
    SOLE_STRAY_SHARE of the hip height where that is closer, so that a sole that dips between
    keys gets the keys it needs."""
    hooves = skeleton.hoof_joints
    if skeleton.soles is None:
        return (skeleton.parents, hooves, translations, rotations,
                np.full(len(hooves), BETWEEN_KEYS_M))
    parents, offsets = [skeleton.parents], []
    for leg, sole in zip(skeleton.legs, skeleton.soles):
        carrier = leg.joint(foot_carrier(leg))
        parents.append(np.full(len(sole.support), carrier))
        # From the carrier to the contact (its rest offset, where they differ), then the point.
        contact = rest_model_transforms(skeleton)[0]
        offsets.append(sole.support + contact[leg.joint("hoof")] - contact[carrier])
    points = np.concatenate(offsets)
    count = skeleton.joint_count
    keys = len(translations)
    sole_tolerance = min(BETWEEN_KEYS_M, SOLE_STRAY_SHARE * hip_height(skeleton))
    return (np.concatenate(parents), np.concatenate([hooves, count + np.arange(len(points))]),
            np.concatenate([translations, np.broadcast_to(points, (keys,) + points.shape)],
                           axis=1),
            np.concatenate([rotations, np.broadcast_to(quat.IDENTITY,
                                                       (keys, len(points), 4))], axis=1),
            np.concatenate([np.full(len(hooves), BETWEEN_KEYS_M),
                            np.full(len(points), sole_tolerance)]))


def _split_where_hooves_stray(track: Track, skeleton: Skeleton, times: np.ndarray, keyed: Pose,
                              with_layer: bool
                              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Key times, translations and rotations of one chunk, with the keys its hooves need, and
    the most (m) any hoof strays between them where checked. A chord's error grows with the
    square of its span, so a span that strays e is cut into ceil(sqrt(e / BETWEEN_KEYS_M))
    equal parts at once; the new spans are checked again."""
    translations, rotations = keyed.local_translations, keyed.local_rotations
    ground = LEVEL if track.path is None else track.path.ground()
    check = np.arange(len(times) - 1)
    worst = 0.0  # of the spans that are kept
    for round_ in range(SPLITS + 1):
        parents, watched, keyed_translations, keyed_rotations, tolerance = _with_soles(
            skeleton, translations, rotations)
        drift, sink = hoof_strays(parents, watched, keyed_translations, keyed_rotations, check,
                                  played_at=CHECKED_AT, also_where_landing=CHECKED_NEAR_LANDING,
                                  ground=ground)
        # Each watched point's stray in BETWEEN_KEYS_M, so that a small rig's soles are held
        # closer (the spans' cuts follow it); the worst is kept in metres.
        worse = np.maximum(drift, sink)
        metres = np.max(worse, axis=1)
        stray = np.max(worse * (BETWEEN_KEYS_M / tolerance), axis=1)
        bad = stray > BETWEEN_KEYS_M
        if round_ == SPLITS or not bad.any():  # the spans of the last cuts, checked, are kept
            worst = max(worst, float(metres.max(initial=0.0)))
            break
        worst = max(worst, float(metres[~bad].max(initial=0.0)))
        check, parts = check[bad], np.minimum(np.ceil(np.sqrt(stray[bad] / BETWEEN_KEYS_M)),
                                              MOST_PARTS).astype(int)
        span_of = np.repeat(np.arange(len(check)), parts - 1)
        along = (np.arange(len(span_of)) - np.repeat(np.cumsum(parts - 1) - (parts - 1),
                                                     parts - 1) + 1) / np.repeat(parts, parts - 1)
        added_times = times[check[span_of]] + along * (times[check[span_of] + 1]
                                                       - times[check[span_of]])
        added = pose(track, skeleton, added_times, with_layer)
        order = np.argsort(np.concatenate([times, added_times]), kind="stable")
        times = np.concatenate([times, added_times])[order]
        translations = np.concatenate([translations, added.local_translations])[order]
        rotations = quat.hemisphere_continuous(
            np.concatenate([rotations, added.local_rotations])[order])
        # The new spans: each cut span's parts, at their new places (an added key is never
        # the first or last). A mask, where np.unique's first call imports numpy.ma (10 ms).
        placed = np.argsort(order)[len(order) - len(added_times):]
        new_spans = np.zeros(len(times) - 1, dtype=bool)
        new_spans[placed - 1] = True
        new_spans[placed] = True
        check = np.flatnonzero(new_spans)
    return times, translations, rotations, worst


def bake(gait: GaitSpec | Sequence, skeleton: Skeleton, settings: Settings) -> BakeResult:
    """Sample the gait into a clip, keyed at every frame and between frames where a planted
    hoof needs it; its report measures what came out. A retargeted skeleton is baked on its
    canonical one and the clips carried onto its own joints."""
    if isinstance(skeleton, Retargeted):
        assert skeleton.canonical is not None
        played = bake(gait, skeleton.canonical, settings)
        base = None if played.base is None else to_rig(skeleton, played.base)
        clip = to_rig(skeleton, played.clip, played.track.layer(played.clip.times))
        return replace(played, clip=clip, base=base, skeleton=skeleton, played=played)
    track, frames, frames_per_stride = sampling(gait, settings, skeleton.joint_count)
    if stands_turning(track):
        track = _on_the_spot(track, skeleton)
    problem = track.check_turns(hip_height(skeleton))
    if problem:
        raise QuadbakeError(problem, file=track.source, key="turn_deg_s")
    times, result, between_keys_m = keyed_pose(track, skeleton, frames)
    clip = _clip(track, skeleton, times, result, settings)
    base = None
    if settings.base_layer:
        base_pose = pose_in_chunks(track, skeleton, times, with_layer=False)
        base = _clip(track, skeleton, times, base_pose, settings, f"{track.name}_base")
    return BakeResult(clip, base, track, skeleton, frames_per_stride, result.unreached,
                      between_keys_m)


def _on_the_spot(track: Track, skeleton: Skeleton) -> Track:
    """A track that stands and turns, spun about its turn_pivot (between the hind hooves at 0,
    the fore at 1): its hooves stepping round the pivot as far as its farthest hoof's rest
    place is from it."""
    spec = track.segments[0].spec
    if any(max(every_value(leg.duty_factor)) >= 1.0 for segment in track.segments
           for leg in segment.spec.legs):
        raise QuadbakeError("turns on the spot, and a hoof never lifts (impact_duration a whole "
                            "cycle); expected a gait that steps, as gaits/turn_on_haunches.yaml "
                            "does", file=track.source, key="turn_deg_s")
    rest_positions, _ = rest_model_transforms(skeleton)
    toes = rest_positions[skeleton.hoof_joints][:, [0, 2]] - rest_positions[0, [0, 2]]
    is_fore = np.array([leg.is_fore for leg in skeleton.legs])
    hind, fore = toes[~is_fore].mean(axis=0), toes[is_fore].mean(axis=0)
    pivot = hind + spec.turn_pivot * (fore - hind)
    radius = float(np.max(np.linalg.norm(toes - pivot, axis=-1)))
    return spun(track, (float(pivot[0]), float(pivot[1])), radius)


def footfalls(track: Track, start: float, duration: float, looping: bool) -> dict:
    """Per leg, [touchdown s, lift-off s] of each stance, from the clip's start: what an
    engine's footstep events and sync markers are set from. A looping clip lists each stance
    that lands in it once, a stance across its seam lifting off after the loop's start (its
    lift-off before its touchdown); a clip that does not loop, the stances that touch it, cut
    to it (a hoof down at either end: 0, or the clip's length)."""
    events = track.events
    result = {}
    for leg, name in enumerate(LEG_NAMES):
        down = events.touchdown[leg] - start
        up = events.liftoff[leg] - start
        if looping:  # (float noise may put a landing at the start a hair before it)
            landed = (down > -1e-9) & (down < duration - 1e-9)
            pairs = zip(np.maximum(down[landed], 0.0), np.mod(up[landed], duration))
        else:
            touching = (up > 0.0) & (down < duration)
            pairs = zip(np.maximum(down[touching], 0.0), np.minimum(up[touching], duration))
        stances = [[round(float(a), 6), round(float(b), 6)] for a, b in pairs
                   if not (looping and abs(b - a) < 1e-9)]  # a hoof that never lifts
        if looping and not stances and len(down):
            stances = [[0.0, round(duration, 6)]]
        result[name] = stances
    return result


def _clip(track: Track, skeleton: Skeleton, times: np.ndarray, result: Pose,
          settings: Settings, name: str | None = None) -> Clip:
    translations = result.local_translations  # pose_in_chunks made it for this clip alone
    rotations = result.local_rotations
    if track.path is None:
        travel = translations[:, 0, 2] - skeleton.rest_translations[0, 2]
        if settings.root_motion != "travel":
            travel = travel.copy()
            translations[:, 0] = skeleton.rest_translations[0]
        if settings.root_motion == "pelvis":
            translations[:, skeleton.pelvis, 2] += travel
    else:  # along the way, on the ground (none, for a turn on the spot)
        travel = np.zeros(len(times)) if track.pivot else track.travel(times)
        if settings.root_motion != "travel":
            # The root's way, its translation and heading (its rest rotation is none), taken
            # off it: to nowhere, or onto the pelvis.
            moved = translations[:, 0] - skeleton.rest_translations[0]
            heading = rotations[:, 0].copy()
            translations[:, 0] = skeleton.rest_translations[0]
            rotations[:, 0] = skeleton.rest_rotations[0]
            if settings.root_motion == "pelvis":
                pelvis = skeleton.pelvis
                translations[:, pelvis] = moved + quat.rotate(heading, translations[:, pelvis])
                rotations[:, pelvis] = quat.multiply(heading, rotations[:, pelvis])
    duration = float(times[-1] - times[0])
    metadata = {
        "generator": "quadbake",
        "gait": track.name,
        "root_motion": settings.root_motion.replace("_", "-"),  # as the command line spells it
        "speed_m_s": float(travel[-1] - travel[0]) / duration if duration > 0 else 0.0,
        "fps": settings.fps,
        "looping": track.is_steady,
    }
    metadata["footfalls"] = footfalls(track, float(times[0]), duration, track.is_steady)
    if track.is_steady:
        spec = track.segments[0].spec
        metadata.update(speed_m_s=spec.speed, stride_frequency_hz=spec.stride_frequency,
                        stride_length_m=spec.stride_length, strides=settings.cycles)
        if track.pivot:  # its speed is its hooves' round the pivot: it stands
            metadata.update(speed_m_s=0.0, stride_length_m=0.0)
        if track.path is not None:
            assert not isinstance(spec.turn, Keys) and not isinstance(spec.slope, Keys)  # steady
            metadata.update(turn_deg_s=float(np.degrees(spec.turn)),
                            slope_deg=float(np.degrees(spec.slope)))
    else:
        # The speed (and turn and slope) as it changes, four times a second: what an in-place
        # clip's user drives the character with.
        at = np.arange(0.0, duration + 1e-9, 0.25)
        values = track.values(at)
        metadata["speed_keys_s_m_s"] = [[float(t), 0.0 if track.pivot else float(v)]
                                        for t, v in zip(at, values.speed)]
        if track.path is not None:
            metadata["turn_keys_s_deg_s"] = [[float(t), float(np.degrees(v))]
                                             for t, v in zip(at, values.turn)]
            metadata["slope_keys_s_deg"] = [[float(t), float(np.degrees(v))]
                                            for t, v in zip(at, values.slope)]
    name = name or track.name
    if settings.godot_loop_names and track.is_steady:
        # Godot's importer loops an animation whose name starts or ends with `loop` or `cycle`
        # (its docs, "Node type customization using name suffixes").
        name = f"{name}-loop"
    return Clip(name=name, fps=settings.fps, times=frozen(times),
                local_translations=frozen(translations),
                local_rotations=frozen(rotations), metadata=metadata)

