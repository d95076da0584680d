"""A bake's report: what it asked for, beside what analysis/metrics.py measured of the clip."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..rig.legs import LEG_NAMES
from . import metrics

if TYPE_CHECKING:
    from ..pipeline import BakeResult


def bake_report(result: BakeResult) -> dict:
    """The `--report` entry of a bake: its gait, sampling and asked figures, and the clip as
    measured (duty factors, phases, footfalls, slip, unreached IK frames per leg)."""
    track, clip = result.track, result.clip
    measured = metrics.measure(clip, result.skeleton, looping=result.frames_per_stride is not None)
    for index, name in enumerate(LEG_NAMES):
        measured["legs"][name]["unreached_ik_frames"] = int(result.unreached[:, index].sum())
    asked = {}
    if track.is_steady:
        spec = track.segments[0].spec
        asked = {"stride_frequency_hz": spec.stride_frequency, "speed_m_s": spec.speed,
                 "stride_length_m": spec.stride_length}
    return {
        "gait": track.name,
        "source": track.source,
        "skeleton": result.skeleton.name,
        "fps": clip.fps,
        "frames": clip.frame_count,
        "frames_per_stride": result.frames_per_stride,
        "root_motion": clip.metadata["root_motion"],
        "asked": asked,
        **measured,
    }
