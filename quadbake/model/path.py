"""The way the body goes over the ground: its heading and the ground's height along its travel.

The model poses the animal on a straight, level way: the body travels `s` metres toward +Z (the
track's travel), a planted hoof stays at a fixed (lateral, s) and a lateral offset is to the
left (+X). A Path lays that way onto the world: the point s of the way is at (x(s), height(s),
z(s)), heading(s) rad left of +Z, and a point `lateral` metres to the left of the way is that
far along the way's left normal. A planted hoof keeps its (lateral, s), so it keeps its world
spot whatever the path does: turns and slopes keep zero slip by construction, and an inside
leg's strides come out shorter than an outside leg's by the arc's geometry (its stride times
1 - lateral / radius).

Travel is measured along the ground: on a slope of angle a, a metre of travel rises sin(a) and
goes cos(a) over the ground's plan. Beyond the track's ends the way goes on straight.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..rig.ground import LEVEL, Ground, along_way


@dataclass(frozen=True)
class Path:
    """travel (G,) m, never decreasing; at each: x, z (G,) the way's point in plan (m), height
    (G,) m, heading (G,) rad (left of +Z), slope (G,) rad (uphill +), all over one grid."""

    travel: np.ndarray
    x: np.ndarray
    z: np.ndarray
    height: np.ndarray
    heading: np.ndarray
    slope: np.ndarray

    def at(self, s: np.ndarray) -> tuple[np.ndarray, ...]:
        """(x, height, z, heading, slope) at travel `s` (any shape), each of s's shape; past
        either end, straight on from it."""
        s = np.asarray(s, dtype=float)
        inside = np.clip(s, self.travel[0], self.travel[-1])
        beyond = s - inside
        heading = np.interp(inside, self.travel, self.heading)
        slope = np.interp(inside, self.travel, self.slope)
        flat = beyond * np.cos(slope)
        return (np.interp(inside, self.travel, self.x) + flat * np.sin(heading),
                np.interp(inside, self.travel, self.height) + beyond * np.sin(slope),
                np.interp(inside, self.travel, self.z) + flat * np.cos(heading),
                heading, slope)

    def ground(self) -> Ground:
        """The ground the way goes over: level where it turns (the model turns only on the
        level), else its height along its heading."""
        if np.any(self.heading != self.heading[0]):
            return LEVEL
        return along_way(float(self.heading[0]), self.x, self.z, self.height,
                         float(np.tan(self.slope[0])), float(np.tan(self.slope[-1])))

    def place(self, points: np.ndarray) -> np.ndarray:
        """World positions (..., 3) of points (..., 3) given on the straight way: x the lateral
        offset (left +), y the height above the ground, z the travel."""
        x, height, z, heading, _ = self.at(points[..., 2])
        lateral = points[..., 0]
        return np.stack([x + lateral * np.cos(heading), height + points[..., 1],
                         z - lateral * np.sin(heading)], axis=-1)


def integrate(times: np.ndarray, speed: np.ndarray, turn: np.ndarray, slope: np.ndarray,
              travel: np.ndarray, integral) -> Path:
    """The Path of a body moving at `speed` (G,) m/s along the ground, turning at `turn` (G,)
    rad/s, on ground of `slope` (G,) rad, over grid `times` (G,) s; travel (G,) m its travel,
    integral: the grid's integral over time (its trapezoid rule, zero at time 0)."""
    heading = integral(turn)
    along = speed * np.cos(slope)
    return Path(travel=travel, x=integral(along * np.sin(heading)),
                z=integral(along * np.cos(heading)), height=integral(speed * np.sin(slope)),
                heading=heading, slope=slope)
