"""Gait specs: YAML -> a frozen, validated GaitSpec in code units (m, s, rad, stride fractions).

The YAML keys keep the paper's control names recognisable (§V eq. 1, 2, 4 and the GUI of §VI,
fig. 6) with their units in the name. Phases and durations are written in units of `cycle`, so
the paper's amble reads verbatim in eighths. `quadbake --print-spec-reference` prints every key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

from .schema import REQUIRED, Field, Keys, Located, Reader, Section, read_yaml, reference
from .skeleton import LEG_NAMES

# The paper's "motion frequency" M_freq is the rate of the argument tf * M_freq of its
# expressions, with tf the timeline time in seconds and the argument in radians. One stride is
# one 2*pi of that argument (the spine, with C_error = 1, swings once per stride), so
# strides per second = M_freq / (2*pi): the paper's amble, M_freq = 4, is 0.637 strides/s.
def strides_per_second(paper_motion_frequency: float) -> float:
    return paper_motion_frequency / (2.0 * math.pi)


_PHASE = "cycle units"

_LEG = (
    Field("impact_phase", "number", REQUIRED, _PHASE,
          "when the hoof lands (the paper's L_ip), measured from the stride's start", 0.0),
    Field("impact_duration", "number", REQUIRED, _PHASE,
          "how long the hoof stays planted (L_dp); impact_duration / cycle is the duty factor; "
          "equal to cycle: never lifts (speed 0)", 0.0, low_open=True),
    Field("lift_m", "number", 0.10, "m", "hoof lift at the top of its swing arc", 0.0, 0.5),
)

SCHEMA = Section("", "", (
    Field("name", "string", None, "", "the clip's name (default: the file's name)"),
    Field("cycle", "number", 1.0, "",
          "the unit of every phase and duration: 1 = stride fractions, 8 = the paper's eighths, "
          "100 = percent", 0.0, 1000.0, low_open=True, animatable=False),
    Field("stride_frequency_hz", "number", None, "strides/s",
          "motion frequency, the GUI's 'Speed'; give this or paper_motion_frequency",
          0.0, 5.0, low_open=True),
    Field("paper_motion_frequency", "number", None, "rad/s",
          "the paper's M_freq (the argument rate of its expressions); strides/s = M_freq / 2pi",
          0.0, 30.0, low_open=True),
    Field("speed_m_s", "number", REQUIRED, "m/s",
          "forward speed; stride length = speed / stride frequency", 0.0, 20.0),
    Section("body", "the trunk", (
        Field("height_m", "number", 0.0, "m",
              "raises (+) or lowers (-) the trunk from its rest height", -0.3, 0.1),
        Field("bounce_m", "number", 0.02, "m", "Bounce: vertical amplitude of the trunk",
              0.0, 0.3),
        Field("bounces_per_stride", "integer", 2, "", "trunk lows per stride", 0, 4),
        Field("bounce_phase", "number", 0.0, _PHASE, "when the trunk is lowest", 0.0),
        Field("pitch_deg", "number", 1.0, "deg", "trunk pitch amplitude (nose down positive)",
              0.0, 20.0),
        Field("pitches_per_stride", "integer", 2, "", "pitch cycles per stride", 0, 4),
        Field("pitch_phase", "number", 0.0, _PHASE, "when the trunk is pitched furthest nose down",
              0.0),
        Field("high_deg", "number", 0.0, "deg",
              "High: raises head, neck and tail relative to the spine and hips", -30.0, 30.0),
    )),
    Section("spine", "spine swing, eq. (1): S_sw = sin(tf * M_freq * C_error) * M_osc", (
        Field("m_osc_deg", "number", 1.5, "deg", "M_osc: lateral swing of each spine joint",
              0.0, 20.0),
        Field("c_error", "number", 1.0, "", "C_error: spine swings per stride", 0.0, 8.0),
        Field("wave_lag", "number", 0.0, _PHASE,
              "delay of the swing from one spine joint to the next: a travelling wave", 0.0),
        Field("flex_deg", "number", 0.0, "deg",
              "flexion (back rounded) and extension of each spine joint, as eq. (1) in the "
              "sagittal plane", 0.0, 20.0),
        Field("flexes_per_stride", "number", 1.0, "", "flexions per stride", 0.0, 4.0),
        Field("flex_phase", "number", 0.0, _PHASE, "when the back is most rounded", 0.0),
    )),
    Section("sternum", "front leg frame, eq. (4): tZ = cos(tf * M_freq - pi/4) * L_osc * C_error"
                       " + J_error", (
        Field("l_osc_m", "number", 0.01, "m", "L_osc: fore-aft oscillation of the sternum",
              0.0, 0.2),
        Field("c_error", "number", 1.0, "", "C_error: gain on L_osc", 0.0, 10.0),
        Field("j_error_m", "number", 0.0, "m", "J_error: constant fore-aft offset", -0.1, 0.1),
    )),
    Section("head", "head and neck nod, eq. (2): sin(tf * M_freq * J_error)", (
        Field("head_high_deg", "number", 0.0, "deg", "Head High: raises the neck (up positive)",
              -45.0, 45.0),
        Field("head_pos_deg", "number", 0.0, "deg",
              "Head Pos: the head's angle on the neck (nose up positive)", -45.0, 45.0),
        Field("nod_deg", "number", 3.0, "deg", "nod amplitude, spread over the neck joints",
              0.0, 30.0),
        Field("head_oscillation", "number", 2.0, "",
              "Head Oscillation: J_error of eq. (2) for the head, nods per stride", 0.0, 8.0),
        Field("nod_phase", "number", 0.0, _PHASE, "when the head is lowest", 0.0),
    )),
    Section("tail", "tail swing, eq. (2): sin(tf * M_freq * J_error)", (
        Field("swing_deg", "number", 4.0, "deg", "lateral swing of each tail joint", 0.0, 45.0),
        Field("tail_swing", "number", 1.0, "",
              "Tail Swing: J_error of eq. (2) for the tail, swings per stride", 0.0, 8.0),
        Field("wave_lag", "number", 0.0, _PHASE,
              "delay of the swing from one tail joint to the next", 0.0),
    )),
    Section("leg_action", "how the legs fold, shared by all four", (
        Field("carpus_flex_deg", "number", 70.0, "deg", "fore knee flexion at mid-swing",
              0.0, 150.0),
        Field("hoof_flex_deg", "number", 60.0, "deg",
              "pastern and hoof flexion (toe back) at mid-swing", 0.0, 120.0),
        Field("breakover_deg", "number", 25.0, "deg",
              "heel lift reached at lift-off, rolling over the toe", 0.0, 80.0),
        Field("breakover_share", "number", 0.2, "",
              "last share of the stance spent breaking over", 0.0, 0.5),
    )),
    Section("legs", "per leg: the paper's impact phase and impact duration, plus hoof lift",
            tuple(Section(name, "", _LEG, optional=False) for name in LEG_NAMES),
            optional=False),
))


Number = "float | Keys"  # a constant, or Keys (an animated value) wherever a spec allows it


@dataclass(frozen=True)
class LegTiming:
    """One leg's cycle in stride fractions: lands at impact_phase, planted for duty_factor."""

    impact_phase: Number  # [0, 1)
    duty_factor: Number  # (0, 1]; 1 = never lifts (a standing horse)
    lift: Number  # m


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


@dataclass(frozen=True)
class GaitSpec:
    """A validated gait in code units: m, s, rad; phases and durations in stride fractions.

    Any number may be Keys (animated over the clip's seconds) instead of a constant.
    """

    name: str
    source: str
    stride_frequency: Number  # strides/s
    speed: Number  # m/s
    trunk_height: Number  # m
    bounce: Number  # m
    bounces_per_stride: Number
    bounce_phase: Number
    pitch: Number  # rad
    pitches_per_stride: Number
    pitch_phase: Number
    high: Number  # rad
    spine_swing: Number  # rad, M_osc
    spine_c_error: Number
    spine_wave_lag: Number
    spine_flex: Number  # rad
    spine_flexes_per_stride: Number
    spine_flex_phase: Number
    sternum_l_osc: Number  # m
    sternum_c_error: Number
    sternum_j_error: Number  # m
    head_high: Number  # rad
    head_pos: Number  # rad
    nod: Number  # rad
    head_oscillation: Number  # nods per stride (J_error)
    nod_phase: Number
    tail_swing_amplitude: Number  # rad
    tail_swing: Number  # swings per stride (J_error)
    tail_wave_lag: Number
    carpus_flex: Number  # rad
    hoof_flex: Number  # rad
    breakover: Number  # rad
    breakover_share: Number
    legs: tuple[LegTiming, ...]  # in LEG_NAMES order
    user_layer: tuple[LayerEntry, ...] = ()

    @property
    def stride_length(self) -> float:
        """Metres per stride: speed / stride frequency (of a steady gait)."""
        return self.speed / self.stride_frequency

    @property
    def is_steady(self) -> bool:
        """No value changes over time: the gait loops."""
        values = [getattr(self, f.name) for f in fields(self)
                  if f.name not in ("legs", "user_layer")]
        values += [getattr(leg, f.name) for leg in self.legs for f in fields(leg)]
        values += [entry.weight for entry in self.user_layer]
        return not any(isinstance(value, Keys) for value in values)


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

    @property
    def seconds(self) -> float:
        return sum(item.seconds for item in self.items)


_LAYER_FIELDS = {
    "joint": Field("joint", "string", REQUIRED, "", "the joint's name in the skeleton"),
    "rotate_deg": Field("rotate_deg", "vector3", (0.0, 0.0, 0.0), "deg",
                        "local rotation about X, then Y, then Z"),
    "translate_m": Field("translate_m", "vector3", (0.0, 0.0, 0.0), "m",
                         "translation in the parent's space"),
    "weight": Field("weight", "number", 1.0, "", "how much of the layer applies", 0.0, 1.0),
}
_SEQUENCE_FIELDS = {
    "gait": Field("gait", "string", REQUIRED, "", "a preset name or a gait spec file"),
    "seconds": Field("seconds", "number", REQUIRED, "s", "how long the gait lasts", 0.0, 3600.0,
                     low_open=True, animatable=False),
    "blend": Field("blend", "number", 0.0, "s", "seconds spent changing from the gait before",
                   0.0, 60.0, animatable=False),
}


def load(path: Path) -> GaitSpec | Sequence:
    """Read and validate a gait spec or a sequence of them; every problem is a QuadbakeError
    naming file and line."""
    root = read_yaml(path)
    if isinstance(root.value, dict) and "sequence" in root.value:
        return _load_sequence(path, root)
    return _load_gait(path, root)


def _convert(value, function):
    """function applied to a constant, or to every value of Keys."""
    return value.map(function) if isinstance(value, Keys) else function(value)


def _each(value) -> tuple:
    return value.values if isinstance(value, Keys) else (value,)


def _load_gait(path: Path, root: Located) -> GaitSpec:
    reader = Reader(str(path))
    entries = reader.mapping(root, "", [member.key for member in SCHEMA.members] + ["user_layer"])
    values = reader.section(Located({k: v for k, v in entries.items() if k != "user_layer"},
                                    root.line), SCHEMA, "")

    cycle = values["cycle"]
    for section, key in (("body", "bounce_phase"), ("body", "pitch_phase"),
                         ("spine", "wave_lag"), ("spine", "flex_phase"), ("head", "nod_phase"),
                         ("tail", "wave_lag")):
        for value in _each(values[section][key]):
            if value >= cycle:
                node = entries[section].value[key]
                raise reader.fail(f"{value!r} is out of range; expected a number in "
                                  f"[0, {cycle:g}) (cycle units, cycle = {cycle:g})", node,
                                  f"{section}.{key}")
    legs = []
    for leg_name in LEG_NAMES:
        leg = values["legs"][leg_name]
        leg_node = entries["legs"].value[leg_name].value
        for value in _each(leg["impact_phase"]):
            if value >= cycle:
                raise reader.fail(f"{value!r} is out of range; expected a number in "
                                  f"[0, {cycle:g}) (cycle units, cycle = {cycle:g})",
                                  leg_node["impact_phase"], f"legs.{leg_name}.impact_phase")
        for value in _each(leg["impact_duration"]):
            if value > cycle:
                raise reader.fail(f"{value!r} is out of range; expected a number in "
                                  f"(0, {cycle:g}], {cycle:g} for a hoof that never lifts "
                                  f"(cycle units, cycle = {cycle:g})",
                                  leg_node["impact_duration"], f"legs.{leg_name}.impact_duration")
        legs.append(LegTiming(_convert(leg["impact_phase"], lambda v: v / cycle),
                              _convert(leg["impact_duration"], lambda v: v / cycle),
                              leg["lift_m"]))

    given = [key for key in ("stride_frequency_hz", "paper_motion_frequency")
             if values[key] is not None]
    if not given:
        raise reader.fail("missing; give stride_frequency_hz (strides/s) or "
                          "paper_motion_frequency (the paper's M_freq)", root,
                          "stride_frequency_hz")
    if len(given) == 2:
        raise reader.fail("is given beside stride_frequency_hz; expected only one of the two",
                          entries["paper_motion_frequency"], "paper_motion_frequency")
    frequency = values["stride_frequency_hz"] if given == ["stride_frequency_hz"] else \
        _convert(values["paper_motion_frequency"], strides_per_second)
    never_lifts = [name for name, leg in zip(LEG_NAMES, legs) if max(_each(leg.duty_factor)) >= 1]
    if never_lifts and max(_each(values["speed_m_s"])) > 0:
        raise reader.fail(f"a hoof that never lifts ({never_lifts[0]}) needs speed_m_s 0",
                          entries["speed_m_s"], "speed_m_s")

    body, spine, sternum = values["body"], values["spine"], values["sternum"]
    head, tail, action = values["head"], values["tail"], values["leg_action"]
    radians, per_cycle = math.radians, (lambda v: v / cycle)
    return GaitSpec(
        name=values["name"] or path.stem, source=str(path),
        stride_frequency=frequency, speed=values["speed_m_s"],
        trunk_height=body["height_m"], bounce=body["bounce_m"],
        bounces_per_stride=body["bounces_per_stride"],
        bounce_phase=_convert(body["bounce_phase"], per_cycle),
        pitch=_convert(body["pitch_deg"], radians),
        pitches_per_stride=body["pitches_per_stride"],
        pitch_phase=_convert(body["pitch_phase"], per_cycle),
        high=_convert(body["high_deg"], radians),
        spine_swing=_convert(spine["m_osc_deg"], radians), spine_c_error=spine["c_error"],
        spine_wave_lag=_convert(spine["wave_lag"], per_cycle),
        spine_flex=_convert(spine["flex_deg"], radians),
        spine_flexes_per_stride=spine["flexes_per_stride"],
        spine_flex_phase=_convert(spine["flex_phase"], per_cycle),
        sternum_l_osc=sternum["l_osc_m"], sternum_c_error=sternum["c_error"],
        sternum_j_error=sternum["j_error_m"],
        head_high=_convert(head["head_high_deg"], radians),
        head_pos=_convert(head["head_pos_deg"], radians),
        nod=_convert(head["nod_deg"], radians), head_oscillation=head["head_oscillation"],
        nod_phase=_convert(head["nod_phase"], per_cycle),
        tail_swing_amplitude=_convert(tail["swing_deg"], radians), tail_swing=tail["tail_swing"],
        tail_wave_lag=_convert(tail["wave_lag"], per_cycle),
        carpus_flex=_convert(action["carpus_flex_deg"], radians),
        hoof_flex=_convert(action["hoof_flex_deg"], radians),
        breakover=_convert(action["breakover_deg"], radians),
        breakover_share=action["breakover_share"],
        legs=tuple(legs),
        user_layer=_load_layer(reader, entries.get("user_layer")))


def _load_layer(reader: Reader, node: Located | None) -> tuple[LayerEntry, ...]:
    if node is None:
        return ()
    layer = []
    for key, item, entries, values in reader.records(node, "user_layer", _LAYER_FIELDS,
                                                     ("mode",), "joints to layer"):
        mode_node = entries.get("mode")
        mode = "add" if mode_node is None else mode_node.value
        if mode not in ("add", "replace"):
            raise reader.fail(f"{mode!r} is not a mode; expected add or replace", mode_node,
                              f"{key}.mode")
        layer.append(LayerEntry(values["joint"], tuple(math.radians(v) for v in
                                                       values["rotate_deg"]),
                                values["translate_m"], mode, values["weight"],
                                (reader.file, item.line), key))
    return tuple(layer)


def _load_sequence(path: Path, root: Located) -> Sequence:
    from .resources import find_gait
    reader = Reader(str(path))
    entries = reader.mapping(root, "", ["name", "sequence", "user_layer"])
    items = []
    records = reader.records(entries["sequence"], "sequence", _SEQUENCE_FIELDS,
                             what="{gait, seconds, blend}")
    for index, (key, item, fields_, values) in enumerate(records):
        if index == 0 and values["blend"] > 0:
            raise reader.fail("the first gait has nothing to blend from; expected no blend",
                              fields_["blend"], f"{key}.blend")
        if values["blend"] > values["seconds"]:
            raise reader.fail(f"{values['blend']:g} s is longer than the gait's "
                              f"{values['seconds']:g} s", fields_["blend"], f"{key}.blend")
        beside = path.parent / values["gait"]
        gait_path = beside if beside.is_file() else find_gait(values["gait"])
        gait = load(gait_path)
        if isinstance(gait, Sequence):
            raise reader.fail(f"{values['gait']!r} is a sequence; expected a single gait",
                              fields_["gait"], f"{key}.gait")
        items.append(SequenceItem(gait, values["seconds"], values["blend"]))
    name_node = entries.get("name")
    return Sequence(name=name_node.value if name_node else path.stem, source=str(path),
                    items=tuple(items), user_layer=_load_layer(reader, entries.get("user_layer")))


def reference_text() -> str:
    """Every key of a gait spec with its default, unit and meaning, as commented YAML."""
    header = ["# quadbake gait spec: every key, its default, unit and meaning.",
              "# Phases and durations are in units of `cycle` (1 = stride fractions, 8 = eighths).",
              "# legs.* need impact_phase and impact_duration; everything else has a default.",
              "# Give exactly one of stride_frequency_hz and paper_motion_frequency."]
    layer = ["", "# The animator's layer, over the procedural pose (a gait spec or a sequence):",
             "user_layer:",
             "  - joint: head                 # a joint of the skeleton",
             "    rotate_deg: [0, 0, 0]       # local rotation about X, then Y, then Z (deg)",
             "    translate_m: [0, 0, 0]      # translation in the parent's space (m)",
             "    mode: add                   # add (on top of the procedural pose) or replace",
             "    weight: 1                   # 0..1, or keys: {0: 0, 1: 1, 3: 1, 4: 0}"]
    sequence = ["", "# A sequence instead of a single gait: one continuous clip.",
                "# sequence:",
                "#   - gait: walk                # a preset name or a gait spec file",
                "#     seconds: 4                # how long it lasts (s)",
                "#   - gait: trot",
                "#     seconds: 4",
                "#     blend: 1.0                # seconds spent changing from the gait before",
                "# Any number above may also be keys over time, {seconds: value}, eased between."]
    return "\n".join(header + reference(SCHEMA) + layer + sequence) + "\n"
