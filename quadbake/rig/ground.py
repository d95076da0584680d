"""The ground a clip's hooves stand on: level (y = 0), or a profile along one heading.

A clip that climbs or descends has ground whose height changes along its way and not across
it; contacts, sinking and hoof flight are read from heights above it. On a straight way that is
a profile along its heading (Ground); a way that turns as it goes (a spiral ramp, or turns and
climbs in turn) is followed point by point (WindingGround): under a point, the ground is the
way's at the way's nearest point.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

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
        assert self.height is not None  # a profile has both its distances and its heights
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


# A winding way's points are kept about this far apart (m).
SPACING = 0.025
# Its spans are found near a point through cells of this side (m): a point's nearest span is
# looked for in its own cell and the eight round it, so anything within a cell of the way (a
# hoof is within half a metre of it) finds its own; a point farther off is measured against
# every span.
CELL = 1.5
BEYOND_ENDS = 3.0  # m
HEIGHT_WEIGHT = 0.3


@dataclass(frozen=True)
class WindingGround:
    """The ground under a way that turns and climbs: its height (n,) m at its points in plan
    (n, 2) m (x, z), the way level across. A point's ground is the way's at the way's nearest
    point in plan; past either end, the way goes on straight, rising `rise_before` /
    `rise_after` m a plan metre."""

    plan: np.ndarray
    height: np.ndarray
    rise_before: float = 0.0
    rise_after: float = 0.0

    is_level = False

    @cached_property
    def _cells(self) -> tuple[np.ndarray, np.ndarray]:
        """Each span's cell key, sorted, and the spans in that order."""
        keys = _cell_keys(self.plan[:-1])
        order = np.argsort(keys, kind="stable")
        return keys[order], order

    def under(self, points: np.ndarray) -> np.ndarray:
        query = points.reshape(-1, 3)
        result = np.empty(len(query))
        keys, order = self._cells
        cells, which = np.unique(_cell_keys(query[:, [0, 2]]), return_inverse=True)
        for index, cell in enumerate(cells):
            asked = np.flatnonzero(which == index)
            near = [order[np.searchsorted(keys, cell + step, "left"):
                          np.searchsorted(keys, cell + step, "right")] for step in _AROUND]
            spans = np.concatenate(near)
            if not len(spans):
                spans = np.arange(len(self.plan) - 1)
            result[asked] = self._over(query[asked], np.sort(spans))
        return result.reshape(points.shape[:-1])

    def _over(self, query: np.ndarray, spans: np.ndarray) -> np.ndarray:
        """The way's height (P,) under points (P, 3), on its nearest of `spans` (S,): nearest
        in plan and, a little, in height, so that where a way winds over itself (a spiral
        ramp's laps) each point finds the lap it is on."""
        last = len(self.plan) - 2
        starts, ends = self.plan[spans], self.plan[spans + 1]
        steps = ends - starts
        lengths = np.maximum(np.sum(steps * steps, axis=-1), 1e-18)
        plan = query[:, None, [0, 2]]
        along = np.sum((plan - starts) * steps, axis=-1) / lengths
        # The first span reaches back and the last on beyond the way's ends (as far as
        # BEYOND_ENDS m: a straight line drawn on from a winding way's end would pass other
        # parts of it).
        reach = BEYOND_ENDS / np.sqrt(lengths)
        inside = np.clip(along, np.where(spans == 0, -reach, 0.0),
                         np.where(spans == last, 1.0 + reach, 1.0))
        low, high = self.height[spans], self.height[spans + 1]
        length = np.sqrt(lengths)
        height = (low + np.clip(inside, 0.0, 1.0) * (high - low)
                  + np.minimum(inside, 0.0) * length * self.rise_before
                  + np.maximum(inside - 1.0, 0.0) * length * self.rise_after)
        foot = starts + inside[..., None] * steps
        # Height counts HEIGHT_WEIGHT as much as plan: enough to tell laps metres apart, too
        # little to pull a swinging hoof's ground far along the way toward its own height
        # (0.3 m up a 8 degree way: half a millimetre).
        apart = np.sum((plan - foot) ** 2, axis=-1) + (
            HEIGHT_WEIGHT * (query[:, 1:2] - height)) ** 2
        return height[np.arange(len(query)), np.argmin(apart, axis=1)]

    def heights(self, points: np.ndarray) -> np.ndarray:
        return points[..., 1] - self.under(points)


# Cell keys: x and z cells in one integer (cells to a million either way).
_ROW = 2 ** 21
_AROUND = [dx * _ROW + dz for dx in (-1, 0, 1) for dz in (-1, 0, 1)]


def _cell_keys(plan: np.ndarray) -> np.ndarray:
    cells = np.floor(plan / CELL).astype(np.int64) + _ROW // 2
    return cells[..., 0] * _ROW + cells[..., 1]


def along_winding_way(x: np.ndarray, z: np.ndarray, height: np.ndarray) -> WindingGround | Ground:
    """The ground under a way through plan points x, z (n,) m at ground height (n,) m, in
    order, kept every SPACING m or so (a point's nearest on the way is found among them);
    level where the height never changes."""
    if not np.any(np.abs(height) > 1e-9):
        return LEVEL
    plan = np.stack([x, z], axis=-1)
    steps = np.linalg.norm(np.diff(plan, axis=0), axis=-1)
    walked = np.concatenate([[0.0], np.cumsum(steps)])
    keep = np.concatenate([[True], np.diff(np.floor(walked / SPACING)) > 0])
    keep[-1] = True
    plan, height, walked = plan[keep], height[keep], walked[keep]
    distinct = np.concatenate([[True], np.diff(walked) > 1e-9])
    plan, height, walked = plan[distinct], height[distinct], walked[distinct]
    if len(plan) < 2:
        return LEVEL
    return WindingGround(plan, height,
                         float((height[1] - height[0]) / (walked[1] - walked[0])),
                         float((height[-1] - height[-2]) / (walked[-1] - walked[-2])))
