"""The ground a clip's hooves stand on: level (y = 0), or a profile along one heading.

A clip that climbs or descends has ground whose height changes along its way and not across
it; contacts, sinking and hoof flight are read from heights above it. On a straight way that is
a profile along its heading (Ground); a way that turns as it goes (a spiral ramp, or turns and
climbs in turn) is followed point by point (WindingGround): under a point, the ground is the
way's at the way's nearest point.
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


# Query points measured against a winding way's points at a time: bounds the working memory.
_CHUNK = 2048


@dataclass(frozen=True)
class WindingGround:
    """The ground under a way that turns and climbs: its height (n,) m at
    its points in plan (n, 2) m (x, z), the way level across. A point's ground is the way's at
    the way's nearest point in plan; past either end, the way goes on straight, rising
    `rise_before` / `rise_after` m a plan metre."""

    plan: np.ndarray
    height: np.ndarray
    rise_before: float = 0.0
    rise_after: float = 0.0

    is_level = False

    def under(self, points: np.ndarray) -> np.ndarray:
        query = points[..., [0, 2]].reshape(-1, 2)
        result = np.empty(len(query))
        starts, ends = self.plan[:-1], self.plan[1:]
        spans = ends - starts
        lengths = np.maximum(np.sum(spans * spans, axis=-1), 1e-18)
        for first in range(0, len(query), _CHUNK):
            part = query[first:first + _CHUNK]
            # Each point onto each span of the way, then the nearest (chunked: (P, n) arrays).
            along = np.sum((part[:, None] - starts) * spans, axis=-1) / lengths
            inside = np.clip(along, 0.0, 1.0)
            # The first span reaches back and the last on beyond the way's ends.
            inside[:, 0] = np.minimum(along[:, 0], 1.0)
            inside[:, -1] = np.maximum(along[:, -1], 0.0)
            foot = starts + inside[..., None] * spans
            nearest = np.argmin(np.sum((part[:, None] - foot) ** 2, axis=-1), axis=1)
            share = inside[np.arange(len(part)), nearest]
            low, high = self.height[nearest], self.height[nearest + 1]
            length = np.sqrt(lengths[nearest])
            height = low + np.clip(share, 0.0, 1.0) * (high - low)
            height += np.minimum(share, 0.0) * length * self.rise_before
            height += np.maximum(share - 1.0, 0.0) * length * self.rise_after
            result[first:first + _CHUNK] = height
        return result.reshape(points.shape[:-1])

    def heights(self, points: np.ndarray) -> np.ndarray:
        return points[..., 1] - self.under(points)


# A winding way keeps a point every this (m), or few enough points that a chunk of queries
# against all of them stays small (WAY_POINTS).
SPACING = 0.05
WAY_POINTS = 4000


def along_winding_way(x: np.ndarray, z: np.ndarray, height: np.ndarray) -> WindingGround | Ground:
    """The ground under a way through plan points x, z (n,) m at ground height (n,) m, in
    order, kept every SPACING m or so (a point's nearest on the way is found among them);
    level where the height never changes."""
    if not np.any(np.abs(height) > 1e-9):
        return LEVEL
    plan = np.stack([x, z], axis=-1)
    steps = np.linalg.norm(np.diff(plan, axis=0), axis=-1)
    walked = np.concatenate([[0.0], np.cumsum(steps)])
    spacing = max(SPACING, walked[-1] / WAY_POINTS)
    keep = np.concatenate([[True], np.diff(np.floor(walked / spacing)) > 0])
    keep[-1] = True
    plan, height, walked = plan[keep], height[keep], walked[keep]
    distinct = np.concatenate([[True], np.diff(walked) > 1e-9])
    plan, height, walked = plan[distinct], height[distinct], walked[distinct]
    if len(plan) < 2:
        return LEVEL
    return WindingGround(plan, height,
                         float((height[1] - height[0]) / (walked[1] - walked[0])),
                         float((height[-1] - height[-2]) / (walked[-1] - walked[-2])))
