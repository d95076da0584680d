"""Asking for a speed instead of a gait: the gait a horse uses at that speed, its stride fitted
to the bundled figures.

Animals of different size move alike at equal Froude number Fr = v^2 / (g h), h the hip height.
The gait comes from Fr bands. The stride follows the published figures (quadbake/reference/
horse_gaits.yaml), so that a preset at its own speed is itself (to within 5 %).

- The trot follows J Exp Biol 209:455 (2006) for stride length and duty factor. Stride / leg
  length is 1.43 at Froude 0.5 and 1.66 at 1.0. Duty factor is 0.47, 0.44, 0.39 at Froude 0.5,
  0.75, 1.0. Values are linear between. Beyond, the stride is extrapolated along the same line,
  and stances keep the length of the nearest figure. At the 3.25 m/s of the trot preset that is
  1.56 strides/s and 0.43 (the preset: 1.50 and 0.43). Above about 3.3 m/s these strides need
  more strides a second than 1.57. That figure tops the trot stride frequencies of the reference
  (Groppi 2008, other horses). The two published figures disagree for a 1.32 m hip; the stride
  lengths are kept.

- For any other gait, stride frequency rises as a power of speed. The power is fitted through
  the own (speed, frequency) of the spec and the corners of the published speed and stride
  frequency ranges of the gait (the walk: 1.4-1.8 m/s at 0.85-0.95 Hz, ...). Each hoof stays
  down while the body covers the same ground as in the spec: the leg sets the stance length. So
  duty factors fall as speed rises, within the bounds of walking or running. The gallop is the
  exception: its stances grow with speed as a galloping horse's do (stance_growth). Faster
  than its spec, its swings also ramp up and down in less of the swing (swing_ramp), so that
  the legs reach the hooves just after lift-off and before landing.

Alexander's law (stride / h = 2.3 Fr^0.3, scaling.stride_vs_speed in the reference) gives trot
strides 15-25 % longer than horses trot. It gives 2.82 m at 3.25 m/s, where the trot preset and
the 2006 figures give 2.1-2.2. Its exponent remains the fallback for a gait with no published
ranges.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from ..errors import QuadbakeError
from ..rig.legs import HORSE_HIP_M, LEG_NAMES  # the horse's published figures are used at it
from .parameters import PARAMETERS

GRAVITY = 9.81  # m/s^2, for Froude numbers.
# Stride length from the Froude number (Alexander 1976, scaling.stride_vs_speed in the bundled
# reference): stride / hip height = 2.3 * Froude^0.3. So stride frequency goes as speed^0.4.
# This is the fallback for gaits without published ranges.
STRIDE_LAW_GAIN = 2.3
STRIDE_LAW_POWER = 0.3
FALLBACK_FREQUENCY_POWER = 1.0 - 2.0 * STRIDE_LAW_POWER
# The trot, J Exp Biol 209:455 (2006), as horse_gaits.yaml quotes it: (Froude, stride / leg
# length) and (Froude, duty factor).
TROT_RELATIVE_STRIDE = ((0.5, 1.43), (1.0, 1.66))
TROT_DUTY = ((0.5, 0.47), (0.75, 0.44), (1.0, 0.39))
# The powers of speed a stride frequency may rise with. A published corner can sit close to the
# speed of a preset and off its trend. The walk of the cat is one: 0.65 m/s at 1.9 Hz, where the
# slowest horse walk carried to its size is 0.62 m/s at 1.91 Hz. That makes the fitted power
# absurd (-0.18). Then the power of the stride law (FALLBACK_FREQUENCY_POWER) stands. The nearest
# bound would keep the frequency where it is (a cat shuffling 16 cm strides at 1.9 Hz at 0.3 m/s).
FREQUENCY_POWER_RANGE = (0.0, 1.0)

if TYPE_CHECKING:  # imported without numpy: the CLI's --speed needs none of the model
    from .spec import GaitSpec

# Per species, (gait, highest Froude number it is used at).
# The horse: walk to trot at Fr 0.35 (the reference, Griffin et al. 2004). Trot to canter and
# canter to gallop are where horses change: about 5 and 8 m/s for a riding horse (Fr 2 and 5 at
# a 1.3 m hip).
# The dog (species_gaits.yaml): walk to trot at Fr 0.18-0.32 (C). Trot to gallop at Fr 0.46-1.5
# (C, from the speeds at which dogs most often leave the trot). Dogs may trot to Fr 3 (Andrada
# et al. 2023). We take 0.3 and 1.5. Dogs rarely canter (B).
# The cat and cheetah have no transitions published. They take the Froude numbers of the dog,
# by dynamic similarity. The cheetah has no trot preset and gallops from the walk. The
# greyhound has no walk: it trots from the slowest speed asked. The lion only walks.
BANDS = {
    "horse": (("walk", 0.35), ("trot", 2.0), ("canter", 5.0), ("gallop", float("inf"))),
    "dog": (("walk", 0.3), ("trot", 1.5), ("gallop", float("inf"))),
    "cat": (("walk", 0.3), ("trot", 1.5), ("gallop", float("inf"))),
    "cheetah": (("walk", 0.3), ("gallop", float("inf"))),
    "greyhound": (("trot", 1.5), ("gallop", float("inf"))),
    "lion": (("walk", float("inf")),),
}
# m/s, for the bundled horse (HORSE_HIP_M at the hip): the reference's gallop tops out at 17.
# Another size's bounds are these at the same Froude numbers (check).
SLOWEST, FASTEST = 0.3, 17.0


def froude(speed: float, hip_height: float) -> float:
    return speed ** 2 / (GRAVITY * hip_height)


def _interpolate(points: tuple[tuple[float, float], ...], x: float) -> float:
    """Linear through the points, extended along the first and last segments."""
    (x0, y0), (x1, y1) = points[0], points[1]
    if x > points[-1][0]:
        (x0, y0), (x1, y1) = points[-2], points[-1]
    else:
        for (x0, y0), (x1, y1) in zip(points, points[1:]):
            if x <= x1:
                break
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0)


def stride_frequency(spec: GaitSpec, speed: float, hip_height: float = HORSE_HIP_M) -> float:
    """Strides a second of `spec` (a gait other than the trot) at `speed`.

    It is a power of the speed through the own (speed, frequency) of the spec. The power is
    fitted to the corners of the published ranges of its gait for the horse (speed_m_s and
    stride_hz). Those are carried to `hip_height` m by dynamic similarity. Only the corner on
    the side `speed` lies counts, where given and within FREQUENCY_POWER_RANGE. Else the power
    of the stride law stands."""
    from .reference import gait as published
    figures = published(spec.name)
    speeds, frequencies = figures.get("speed_m_s"), figures.get("stride_hz")
    power = FALLBACK_FREQUENCY_POWER
    if isinstance(speeds, list) and isinstance(frequencies, list):
        similar = math.sqrt(hip_height / HORSE_HIP_M)
        speeds = [value * similar for value in speeds]
        frequencies = [value / similar for value in frequencies]
        corner = 1 if speed > spec.speed else 0
        # Only a corner on the side `speed` lies tells how the frequency moves there. A preset
        # slower than the published speeds of its gait has none below it. The gallop of a dog
        # is one: it is slower than that of the horse carried to its size.
        if (speeds[corner] - spec.speed) * (speed - spec.speed) > 0:
            fitted = math.log(frequencies[corner] / spec.stride_frequency) / math.log(
                speeds[corner] / spec.speed)
            if FREQUENCY_POWER_RANGE[0] <= fitted <= FREQUENCY_POWER_RANGE[1]:
                power = fitted
    return spec.stride_frequency * (speed / spec.speed) ** power


def stance_growth(gait: str, fore: bool, froude_of_spec: float, froude_asked: float) -> float:
    """How many times longer the stances of a leg of `gait` are at `froude_asked` than at the
    Froude number of its spec (`froude_of_spec`).

    A galloping horse's stances grow with speed (Witte, Hirst & Wilson 2006, A, stance times at 9
    and 17 m/s): fore 1.18 -> 1.31 m, hind 1.29 -> 1.60 m. Stance length over hip height is
    the same at equal Froude numbers (dynamic similarity). So another galloper takes the horse's
    growth: no other is published, and the horse's is the closest figure. Between the two
    speeds the stance goes linearly with speed; beyond them, the nearest figure holds. Other
    gaits keep their stance length (1): the leg sets it."""
    if gait != "gallop":
        return 1.0
    from .reference import kinematics
    times = kinematics()["gallop"]["stance_ms"]["fore" if fore else "hind"]
    # (sqrt(Froude), stance / hip height) at each published speed of the bundled horse.
    points = tuple(sorted(
        (speed / math.sqrt(GRAVITY * HORSE_HIP_M), speed * milliseconds / 1000.0 / HORSE_HIP_M)
        for speed, milliseconds in ((float(key.removeprefix("at_").removesuffix("_m_s")), value)
                                    for key, value in times.items())))

    def relative_stance(number: float) -> float:
        root = min(max(math.sqrt(number), points[0][0]), points[-1][0])
        return _interpolate(points, root)
    return relative_stance(froude_asked) / relative_stance(froude_of_spec)


def gait_for(speed: float, hip_height: float, species: str = "horse") -> str:
    """The preset name an animal of this species and hip height uses at `speed` (m/s); a
    species without bands of its own, the horse's."""
    check(speed, hip_height)
    number = froude(speed, hip_height)
    return next(name for name, highest in BANDS.get(species, BANDS["horse"])
                if number < highest)


def check(speed: float, hip_height: float = HORSE_HIP_M) -> None:
    """A QuadbakeError unless `speed` (m/s) lies within the bounds of the horse.

    The bounds are carried to an animal of `hip_height` m by dynamic similarity. They keep the
    same Froude numbers, so they go with the square root of the hip height. A cat with a 0.26 m
    hip gets 0.13 to 7.5 m/s."""
    similar = math.sqrt(hip_height / HORSE_HIP_M)
    slowest, fastest = SLOWEST * similar, FASTEST * similar
    # The bundled horse's hip height, summed from its template's offsets, misses 1.32 m by
    # 1e-16: its own bounds hold to a part in 1e9.
    if not slowest * (1.0 - 1e-9) <= speed <= fastest * (1.0 + 1e-9):
        raise QuadbakeError(f"{speed:g} m/s is out of range; expected {slowest:.3g} to "
                            f"{fastest:.3g} m/s at a {hip_height:.3g} m hip height (the horse's "
                            f"{SLOWEST:g} to {FASTEST:g} m/s at {HORSE_HIP_M:g} m, by dynamic "
                            "similarity)", argument="speed")


# A walking gait stays walking (some hoof always down: duty factor above 0.5) and a running gait
# running, within these bounds.
WALKING_DUTY = (0.52, 0.8)
RUNNING_DUTY = (0.1, 0.49)
STANCE_DROP = 0.3  # m of trunk height per m of extra stance length
STRIDE_DROP = 0.03  # m of trunk height per m of extra stride length
LOWEST_EXTRA_DROP = 0.08  # m


def at_speed(spec: GaitSpec, speed: float, hip_height: float) -> GaitSpec:
    """The gait moved to `speed`.

    Its stride comes from the published figures (see the notes of the module). The trunk is
    lowered where longer stances or strides need the legs to reach further."""
    check(speed, hip_height)
    number = froude(speed, hip_height)
    trot = spec.name == "trot"
    if trot:
        stride = _interpolate(TROT_RELATIVE_STRIDE, number) * hip_height
    else:
        stride = speed / stride_frequency(spec, speed, hip_height)

    def duty(leg, name: str) -> float:
        low, high = WALKING_DUTY if leg.duty_factor > 0.5 else RUNNING_DUTY
        if trot:
            # Inside the published Froude numbers, their duty factors; beyond, the stance
            # keeps the length it has at the nearest one.
            edge = min(max(number, TROT_DUTY[0][0]), TROT_DUTY[-1][0])
            value = _interpolate(TROT_DUTY, edge) * _interpolate(
                TROT_RELATIVE_STRIDE, edge) * hip_height / stride
        else:
            value = leg.duty_factor * spec.stride_length / stride * stance_growth(
                spec.name, name.startswith("front"), froude(spec.speed, hip_height), number)
        return min(high, max(low, value))
    legs = tuple(replace(leg, duty_factor=duty(leg, name))
                 for leg, name in zip(spec.legs, LEG_NAMES))
    # Those bounds can make a stance longer than in the preset. A longer stride can carry the
    # swinging hooves further out. Then the trunk comes down so the legs reach. It comes about
    # 0.3 m lower per metre of extra stance (the angle of the legs at the end of stance). It
    # comes 0.03 m lower per metre of stride.
    longer = max(new.duty_factor * stride - old.duty_factor * spec.stride_length
                 for new, old in zip(legs, spec.legs))
    lowered = min(LOWEST_EXTRA_DROP, STANCE_DROP * max(0.0, longer)
                  + STRIDE_DROP * max(0.0, stride - spec.stride_length))
    return replace(spec, speed=speed, stride_frequency=speed / stride, legs=legs,
                   trunk_height=spec.trunk_height - lowered,
                   swing_ramp=swing_ramp(spec.name, spec.swing_ramp, spec.speed, speed))


def swing_ramp(gait: str, ramp: float, speed_of_spec: float, speed: float) -> float:
    """The swing_ramp of `gait` moved from the speed of its spec to `speed` (m/s).

    A faster gallop's hooves would trail further behind after lift-off and reach further ahead
    before landing: speed times the time of its ramps (procedural.swing_travel). Its ramps are
    shortened with the square of the speed. So the horse gallop's legs reach the longer stances
    of 17 m/s at every frame (a ramp of 0.042). Shortened with the speed alone (0.071), a hind
    hoof is out of reach a frame before landing, at 120 fps. Other gaits keep their ramp: at the
    tops of their speed bands they are reached with it, and a shorter ramp only jerks the hoof
    (three to four times the peak jerk of the horse's walk, trot and canter). It is never
    shortened below the least a spec may set (model/parameters.py)."""
    if gait != "gallop" or speed <= speed_of_spec:
        return ramp
    least = next(parameter.low for parameter in PARAMETERS if parameter.attribute == "swing_ramp")
    assert least is not None  # the declaration bounds it
    return max(least, ramp * (speed_of_spec / speed) ** 2)


def to_size(gait, ratio_of):
    """The gait (a GaitSpec or a Sequence) carried to an animal of another size.

    It follows dynamic similarity (species_gaits.yaml, scaling_laws.froude_rescaling_rule).
    The lengths of each spec go times its ratio, and speeds times its square root. Stride
    frequencies and turning rates are divided by that root. Phases, durations and angles stay as
    they are. ratio_of(spec) is the hip height baked on over the one the spec is set for (1
    leaves a spec as it is). A spec that pins its values (scale_to_size false) is left as it
    is."""
    from .parameters import PARAMETERS
    from .spec import GaitSpec, Keys, Sequence

    def scaled(value, factor: float):
        return value.map(lambda number: number * factor) if isinstance(value, Keys) \
            else value * factor

    def one(spec: GaitSpec) -> GaitSpec:
        if not spec.scale_to_size:
            return spec
        ratio = ratio_of(spec)
        if abs(ratio - 1.0) < 1e-12:
            return spec
        factors = {p.attribute: ratio for p in PARAMETERS if p.unit == "m"}
        # A turn keeps its radius in body lengths: radius x r at speed x sqrt(r).
        factors.update(speed=math.sqrt(ratio), stride_frequency=1.0 / math.sqrt(ratio),
                       turn=1.0 / math.sqrt(ratio))
        legs = tuple(replace(leg, **{name: scaled(getattr(leg, name), factor)
                                     for name, factor in factors.items() if hasattr(leg, name)})
                     for leg in spec.legs)
        return replace(spec, legs=legs, **{name: scaled(getattr(spec, name), factor)
                                           for name, factor in factors.items()
                                           if name in spec.__dataclass_fields__})

    if isinstance(gait, Sequence):
        return replace(gait, items=tuple(replace(item, spec=one(item.spec))
                                         for item in gait.items))
    return one(gait)


def within_reach(gait, reach):
    """The gait (a GaitSpec or Sequence) with the trunk of each spec carried lower.

    It is carried as much lower as its stances need for every leg to reach their ends
    (rig/reach.drop). reach (L, 3) is from rig/reach.stance_reach. An animated value is taken
    at its most demanding key. That is the highest trunk, the fastest speed and longest duty
    factor, and the fewest strides a second."""
    import numpy as np

    from ..rig import reach as reaching
    from . import flight
    from .spec import Keys, Sequence

    def most(value, pick=max) -> float:
        return pick(value.values) if isinstance(value, Keys) else value

    def flight_rise(spec: GaitSpec) -> float:
        # m: how far the trunk rises over its sinusoid in the longest suspension of a stride
        # (model/flight.py): g T^2 / 8 for T s with no foot down. Just before it lands a
        # leg reaches for its stance from that height.
        grid = np.arange(1000) / 1000.0  # stride fractions
        down = np.zeros(len(grid), dtype=bool)
        for leg in spec.legs:
            down |= np.mod(grid - most(leg.impact_phase), 1.0) < most(leg.duty_factor)
        if down.all():
            return 0.0
        # The longest circular run of stride fractions with no foot down.
        start = int(np.argmax(down))
        air = ~np.roll(down, -start)
        edges = np.flatnonzero(np.diff(np.concatenate([[0], air.astype(int), [0]])))
        longest = float(np.max(edges[1::2] - edges[::2])) / len(grid)
        seconds = longest / max(most(spec.stride_frequency), 1e-9)
        return 0.0 if seconds < flight.SHORTEST_FLIGHT_S else flight.GRAVITY * seconds ** 2 / 8.0

    def one(spec: GaitSpec) -> GaitSpec:
        # Half a stance, m: how far ahead of (and behind) its rest place a hoof is planted.
        half = np.array([most(spec.speed) * most(leg.duty_factor)
                         / max(most(spec.stride_frequency, min), 1e-9) / 2.0
                         for leg in spec.legs])
        drop = reaching.drop(reach, most(spec.trunk_height) + flight_rise(spec), half)
        if drop <= 0.0:
            return spec
        height = spec.trunk_height
        return replace(spec, trunk_height=height.map(lambda value: value - drop)
                       if isinstance(height, Keys) else height - drop)
    if isinstance(gait, Sequence):
        return replace(gait, items=tuple(replace(item, spec=one(item.spec))
                                         for item in gait.items))
    return one(gait)


def steered(spec, hip_height: float, speed: float | None = None,
            turn_deg_s: float | None = None, slope_deg: float | None = None):
    """The gait as asked for beside its spec (--speed, --turn, --slope on the command line).

    It is moved to `speed` m/s by dynamic similarity (at_speed). It turns at `turn_deg_s` and
    runs on ground of `slope_deg`, where given. Only a gait is steered: a sequence keys its
    own."""
    from .parameters import PARAMETERS
    from .spec import GaitSpec
    if speed is not None:
        if not (isinstance(spec, GaitSpec) and spec.is_steady):
            raise QuadbakeError("a speed moves a steady gait; this is a sequence or has animated "
                                "values", file=spec.source, argument="speed")
        if spec.speed <= 0:  # its stride is scaled from its own speed
            raise QuadbakeError("a speed moves a moving gait; this one stands (speed_m_s 0)",
                                file=spec.source, argument="speed")
        spec = at_speed(spec, speed, hip_height)
    for attribute, value in (("turn", turn_deg_s), ("slope", slope_deg)):
        if value is None:
            continue
        declared = next(p for p in PARAMETERS if p.attribute == attribute)
        if not isinstance(spec, GaitSpec):
            raise QuadbakeError(f"sets one gait's {declared.key}; this is a sequence, whose "
                                f"gaits key their own", file=spec.source, argument=attribute)
        assert declared.low is not None and declared.high is not None  # both are bounded
        if not declared.low <= value <= declared.high:
            raise QuadbakeError(f"{value:g} {declared.unit} is out of range; expected "
                                f"{declared.low:g} to {declared.high:g}", argument=attribute)
        steering: dict[str, Any] = {attribute: math.radians(value)}  # a field named at run time
        spec = replace(spec, **steering)
    return spec
