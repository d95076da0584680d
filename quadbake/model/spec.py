"""The model's types: a gait spec, a sequence of them, animated values and the animator's layer,
in code units (m, s, rad, stride fractions). Their numbers are those of model/parameters.py, from
which the GaitSpec and LegTiming types are made; files are read into them by inputs/."""

from __future__ import annotations

from dataclasses import dataclass, field, make_dataclass

from .parameters import (CYCLE, DEGREES, GAIT_ATTRIBUTES, LEG_ATTRIBUTES, PAPER_FREQUENCY,
                         PARAMETERS)


@dataclass(frozen=True)
class Keys:
    """An animated value: values at times (s, increasing), eased between keys and held beyond
    the first and last. Any animatable number of a gait spec may be given so:
    `{0: 1.4, 6: 1.8}` in the file."""

    times: tuple[float, ...]
    values: tuple[float, ...]

    def map(self, function) -> Keys:
        return Keys(self.times, tuple(function(value) for value in self.values))


Number = "float | Keys"  # a constant, or Keys (an animated value) wherever a spec allows it


def _doc(summary: str, attributes: tuple[str, ...]) -> str:
    """The type's docstring: the summary, then each attribute with its unit in the code."""
    unit_in_code = {DEGREES: "rad", CYCLE: "stride fractions", PAPER_FREQUENCY: "strides/s"}
    declared = {p.attribute: p for p in PARAMETERS}
    lines = [f"    {name}: " + (unit_in_code.get(declared[name].conversion, declared[name].unit)
                                 or ("per stride" if declared[name].per_stride else "ratio"))
             for name in attributes]
    return f"{summary}\n\n    Attributes, declared in model/parameters.py:\n" + "\n".join(lines)


LegTiming = make_dataclass(
    "LegTiming", [(name, Number) for name in LEG_ATTRIBUTES], frozen=True,
    namespace={"__doc__": _doc("One leg's cycle in stride fractions: lands at impact_phase, "
                               "planted for duty_factor (1 = never lifts).", LEG_ATTRIBUTES),
               "__module__": __name__})


@dataclass(frozen=True)
class LayerEntry:
    """One joint of the animator's layer (the paper's top tier), composed over the base pose.

    rotate: (x, y, z) rad, a local rotation about X, then Y, then Z; translate: (x, y, z) m, in
    the parent's space; mode "add" (on top of the procedural pose) or "replace" (instead of it);
    weight 0..1, constant or keyed. `where` (file, line) and `key` (user_layer[i]) name the
    entry for errors found at bake time.
    """

    joint: str
    rotate: tuple[float, float, float]
    translate: tuple[float, float, float]
    mode: str
    weight: Number
    where: tuple[str, int]
    key: str


def _stride_length(self) -> float:
    """Metres per stride: speed / stride frequency (of a steady gait)."""
    return self.speed / self.stride_frequency


def _is_steady(self) -> bool:
    """No value changes over time: the gait loops."""
    return not any(isinstance(value, Keys) for value in numbers(self))


GaitSpec = make_dataclass(
    "GaitSpec",
    [("name", str), ("source", str)] + [(name, Number) for name in GAIT_ATTRIBUTES]
    + [("legs", "tuple[LegTiming, ...]"),  # in LEG_NAMES order
       ("user_layer", "tuple[LayerEntry, ...]", field(default=())),
       ("skeleton", "str | None", field(default=None)),
       ("scale_to_size", bool, field(default=True))],
    frozen=True,
    namespace={"__doc__": _doc("A validated gait in code units: m, s, rad; phases and durations "
                               "in stride fractions. Any number may be Keys (animated over the "
                               "clip's seconds) instead of a constant. name: the clip's; source: "
                               "the file it came from; legs: LegTiming in LEG_NAMES order; "
                               "user_layer: the animator's layer; skeleton: the template "
                               "file the spec names (None: the horse's); scale_to_size: "
                               "carried to the size of the skeleton baked on by dynamic "
                               "similarity (False: its values as written).", GAIT_ATTRIBUTES),
               "__module__": __name__,
               "stride_length": property(_stride_length), "is_steady": property(_is_steady)})


@dataclass(frozen=True)
class SequenceItem:
    """One gait of a sequence, held for `seconds`; its first `blend` seconds change over from
    the gait before."""

    spec: GaitSpec
    seconds: float
    blend: float


@dataclass(frozen=True)
class Sequence:
    """Gaits one after another in one continuous clip, with the animator's layer over all."""

    name: str
    source: str
    items: tuple[SequenceItem, ...]
    user_layer: tuple[LayerEntry, ...] = ()
    skeleton: str | None = None  # the template file it names, or its first gait's

    @property
    def seconds(self) -> float:
        return sum(item.seconds for item in self.items)


def numbers(gait: GaitSpec) -> list:
    """Every number of a gait, its legs' and its layer's weights: constants and Keys."""
    values = [getattr(gait, name) for name in GAIT_ATTRIBUTES]
    values += [getattr(leg, name) for leg in gait.legs for name in LEG_ATTRIBUTES]
    values += [entry.weight for entry in gait.user_layer]
    return values
