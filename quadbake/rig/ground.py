"""The ground a clip's hooves stand on: level (y = 0), or a profile along one heading.

A clip that climbs or descends on a straight way has ground whose height changes along that way
and not across it; contacts, sinking and hoof flight are read from heights above it. The model
does not turn on a slope, so a turning way's ground is level.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Ground:
    """Level where `distance` is None. Else the ground's height (n,) m at plan distances (n,) m
    (increasing) along `heading` (rad left of +Z), rising `rise_before` and `rise_after` m a
    plan metre before the first and after the last."""

    heading: float = 0.0
    distance: np.ndarray | None = None
    height: np.ndarray | None = None
    rise_before: float = 0.0
    rise_after: float = 0.0

    @property
    def is_level(self) -> bool:
        return self.distance is None

    def under(self, points: np.ndarray) -> np.ndarray | float:
        """The ground's height (...) m under world points (..., 3)."""
        if self.distance is None:
            return 0.0
        along = points[..., 0] * np.sin(self.heading) + points[..., 2] * np.cos(self.heading)
        first, last = self.distance[0], self.distance[-1]
        return (np.interp(along, self.distance, self.height)
                + np.minimum(along - first, 0.0) * self.rise_before
                + np.maximum(along - last, 0.0) * self.rise_after)

    def heights(self, points: np.ndarray) -> np.ndarray:
        """(...) m: how high world points (..., 3) are above the ground."""
        return points[..., 1] - self.under(points)


LEVEL = Ground()


def along_way(heading: float, x: np.ndarray, z: np.ndarray, height: np.ndarray,
              rise_before: float | None = None, rise_after: float | None = None) -> Ground:
    """The ground under a straight way heading `heading`, from points on it: plan x, z (n,) m
    and the ground's height there (n,) m, in order along it. Past its ends it rises as given,
    else as between its first two and last two points apart."""
    distance = x * np.sin(heading) + z * np.cos(heading)
    keep = np.concatenate([[True], np.diff(distance) > 1e-9])  # strictly increasing
    distance, height = distance[keep], height[keep]
    def rise(a: int, b: int) -> float:
        return float((height[b] - height[a]) / (distance[b] - distance[a])) \
            if len(distance) > 1 else 0.0

    rise_before = rise(0, 1) if rise_before is None else rise_before
    rise_after = rise(-2, -1) if rise_after is None else rise_after
    if not np.any(np.abs(height) > 1e-9) and not rise_before and not rise_after:
        return LEVEL
    return Ground(float(heading), distance, height, rise_before, rise_after)
