"""The baked clip, and the one place that decides key times and the loop.

A looping clip holds whole strides of whole frames: the stride frequency is rounded to the
nearest value that makes one stride a whole number of frames at the chosen fps (importers such as
Unreal resample at the frame rate; a fractional stride would leave a seam). Keys sit at k / fps
for k = 0 ... N, both ends included, so the last key repeats the first pose with the root moved on
by whole strides.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class LoopTiming:
    """How a looping clip is sampled."""

    fps: int
    frames_per_stride: int
    cycles: int

    @property
    def stride_frequency(self) -> float:
        """Strides per second after rounding to whole frames per stride."""
        return self.fps / self.frames_per_stride

    @property
    def key_count(self) -> int:
        return self.cycles * self.frames_per_stride + 1

    def key_times(self) -> np.ndarray:
        """(F,) seconds: k / fps, strictly increasing, both ends included."""
        return np.arange(self.key_count) / self.fps


def loop_timing(stride_frequency: float, fps: int, cycles: int) -> LoopTiming:
    """Round the stride to whole frames (at least 2) at this fps."""
    frames = max(2, int(round(fps / stride_frequency)))
    return LoopTiming(fps=fps, frames_per_stride=frames, cycles=cycles)


@dataclass(frozen=True)
class Clip:
    """One animation of a skeleton, keyed at every frame. Arrays are read-only.

    times: (F,) s. local_translations: (F, J, 3) m. local_rotations: (F, J, 4) unit (x, y, z, w),
    hemisphere-continuous along F. Joint order and names are the skeleton's.
    metadata: plain values for the file (speed, stride frequency, root motion mode).
    kept: where keys were reduced (reduce.py), per joint the frame indices of the translation
    keys and of the rotation keys to write, the arrays holding the key values at those frames
    (fitted, so not always the baked samples; the frames between hold the samples); None writes
    every key.
    """

    name: str
    fps: int
    times: np.ndarray
    local_translations: np.ndarray
    local_rotations: np.ndarray
    metadata: dict = field(default_factory=dict)
    kept: tuple[tuple[np.ndarray, np.ndarray], ...] | None = None

    @property
    def frame_count(self) -> int:
        return len(self.times)


def frozen(array: np.ndarray) -> np.ndarray:
    """The array, made read-only (shared arrays must not be changed by any stage)."""
    array = np.ascontiguousarray(array)
    array.setflags(write=False)
    return array
