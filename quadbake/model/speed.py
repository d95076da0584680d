"""Asking for a speed instead of a gait: the gait a horse uses at that speed, its stride set by
dynamic similarity.

Animals of different size move alike at equal Froude number Fr = v^2 / (g h), h the hip height.
The gait comes from Fr bands, the stride length from the reference's law
stride / h = 2.3 Fr^0.3 (Alexander 1976), the stride frequency is speed / stride length, and each
hoof stays down while the body covers the same ground as in the preset (stance length is set by
the leg), so duty factors fall as speed rises, as measured in horses (0.47 to 0.39 over Froude
0.5 to 1 at the trot; the law gives 0.47 to 0.38), within the bounds of walking or running.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from ..errors import QuadbakeError

GRAVITY = 9.81  # m/s^2, for Froude numbers
# Stride length from the Froude number (Alexander 1976, the bundled reference's
# scaling.stride_vs_speed): stride / hip height = 2.3 * Froude^0.3.
STRIDE_LAW_GAIN = 2.3
STRIDE_LAW_POWER = 0.3

if TYPE_CHECKING:  # a batch's parent checks --speed without numpy (see batch.py)
    from .spec import GaitSpec

# (gait, highest Froude number it is used at). Walk to trot at Fr 0.35 (the reference,
# Griffin et al. 2004); trot to canter and canter to gallop where horses change, about 5 and
# 8 m/s for a riding horse (Fr 2 and 5 at a 1.3 m hip).
BANDS = (("walk", 0.35), ("trot", 2.0), ("canter", 5.0), ("gallop", float("inf")))
SLOWEST, FASTEST = 0.3, 17.0  # m/s: the reference's gallop tops out at 17


def froude(speed: float, hip_height: float) -> float:
    return speed ** 2 / (GRAVITY * hip_height)


def stride_length(froude_number: float, hip_height: float) -> float:
    """Metres per stride at a Froude number, by the stride-length law."""
    return STRIDE_LAW_GAIN * hip_height * froude_number ** STRIDE_LAW_POWER


def gait_for(speed: float, hip_height: float) -> str:
    """The preset name a horse of this hip height uses at `speed` (m/s)."""
    check(speed)
    number = froude(speed, hip_height)
    return next(name for name, highest in BANDS if number < highest)


def check(speed: float) -> None:
    if not SLOWEST <= speed <= FASTEST:
        raise QuadbakeError(f"{speed:g} m/s is out of range; expected {SLOWEST:g} to "
                            f"{FASTEST:g} m/s", key="--speed")


# A walking gait stays walking (some hoof always down: duty factor above 0.5) and a running gait
# running, within these bounds.
WALKING_DUTY = (0.52, 0.8)
RUNNING_DUTY = (0.1, 0.49)
STANCE_DROP = 0.3  # m of trunk height per m of extra stance length
STRIDE_DROP = 0.03  # m of trunk height per m of extra stride length
LOWEST_EXTRA_DROP = 0.08  # m


def at_speed(spec: GaitSpec, speed: float, hip_height: float) -> GaitSpec:
    """The gait moved to `speed`: stride length by the Froude law, stance lengths kept."""
    check(speed)
    stride = stride_length(froude(speed, hip_height), hip_height)

    def duty(leg) -> float:
        low, high = WALKING_DUTY if leg.duty_factor > 0.5 else RUNNING_DUTY
        return min(high, max(low, leg.duty_factor * spec.stride_length / stride))
    legs = tuple(replace(leg, duty_factor=duty(leg)) for leg in spec.legs)
    # Where those bounds make a stance longer than the preset's, or a longer stride carries the
    # swinging hooves further out, the trunk comes down so the legs reach: about 0.3 m lower per
    # metre of extra stance (the legs' angle at the end of stance), 0.03 m per metre of stride.
    longer = max(new.duty_factor * stride - old.duty_factor * spec.stride_length
                 for new, old in zip(legs, spec.legs))
    lowered = min(LOWEST_EXTRA_DROP, STANCE_DROP * max(0.0, longer)
                  + STRIDE_DROP * max(0.0, stride - spec.stride_length))
    return replace(spec, speed=speed, stride_frequency=speed / stride, legs=legs,
                   trunk_height=spec.trunk_height - lowered)
