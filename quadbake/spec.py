"""Gait specs: YAML -> a frozen, validated GaitSpec in code units (m, s, rad, stride fractions).

The YAML keys keep the paper's control names recognisable (§V eq. 1, 2, 4 and the GUI of §VI,
fig. 6) with their units in the name. Phases and durations are written in units of `cycle`, so
the paper's amble reads verbatim in eighths. `quadbake --print-spec-reference` prints every key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from .schema import REQUIRED, Field, Reader, Section, read_yaml, reference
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
          "how long the hoof stays planted (L_dp); impact_duration / cycle is the duty factor",
          0.0, low_open=True),
    Field("lift_m", "number", 0.10, "m", "hoof lift at the top of its swing arc", 0.0, 0.5),
)

SCHEMA = Section("", "", (
    Field("name", "string", None, "", "the clip's name (default: the file's name)"),
    Field("cycle", "number", 1.0, "",
          "the unit of every phase and duration: 1 = stride fractions, 8 = the paper's eighths, "
          "100 = percent", 0.0, 1000.0, low_open=True),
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


@dataclass(frozen=True)
class LegTiming:
    """One leg's cycle in stride fractions: lands at impact_phase, planted for duty_factor."""

    impact_phase: float  # [0, 1)
    duty_factor: float  # (0, 1)
    lift: float  # m


@dataclass(frozen=True)
class GaitSpec:
    """A validated gait in code units: m, s, rad; phases and durations in stride fractions."""

    name: str
    source: str
    stride_frequency: float  # strides/s
    speed: float  # m/s
    trunk_height: float  # m
    bounce: float  # m
    bounces_per_stride: int
    bounce_phase: float
    pitch: float  # rad
    pitches_per_stride: int
    pitch_phase: float
    high: float  # rad
    spine_swing: float  # rad, M_osc
    spine_c_error: float
    spine_wave_lag: float
    spine_flex: float  # rad
    spine_flexes_per_stride: float
    spine_flex_phase: float
    sternum_l_osc: float  # m
    sternum_c_error: float
    sternum_j_error: float  # m
    head_high: float  # rad
    head_pos: float  # rad
    nod: float  # rad
    head_oscillation: float  # nods per stride (J_error)
    nod_phase: float
    tail_swing_amplitude: float  # rad
    tail_swing: float  # swings per stride (J_error)
    tail_wave_lag: float
    carpus_flex: float  # rad
    hoof_flex: float  # rad
    breakover: float  # rad
    breakover_share: float
    legs: tuple[LegTiming, ...]  # in LEG_NAMES order

    @property
    def stride_length(self) -> float:
        """Metres per stride: speed / stride frequency."""
        return self.speed / self.stride_frequency


def load(path: Path) -> GaitSpec:
    """Read and validate a gait spec file; every problem is a QuadbakeError naming file and line."""
    reader = Reader(str(path))
    root = read_yaml(path)
    values = reader.section(root, SCHEMA, "")
    entries = root.value

    cycle = values["cycle"]
    for section, key in (("body", "bounce_phase"), ("body", "pitch_phase"),
                         ("spine", "wave_lag"), ("spine", "flex_phase"), ("head", "nod_phase"),
                         ("tail", "wave_lag")):
        value = values[section][key]
        if value >= cycle:
            node = entries[section].value[key]
            raise reader.fail(f"{value!r} is out of range; expected a number in [0, {cycle:g}) "
                              f"(cycle units, cycle = {cycle:g})", node, f"{section}.{key}")
    legs = []
    for leg_name in LEG_NAMES:
        leg = values["legs"][leg_name]
        leg_node = entries["legs"].value[leg_name].value
        if leg["impact_phase"] >= cycle:
            raise reader.fail(f"{leg['impact_phase']!r} is out of range; expected a number in "
                              f"[0, {cycle:g}) (cycle units, cycle = {cycle:g})",
                              leg_node["impact_phase"], f"legs.{leg_name}.impact_phase")
        if leg["impact_duration"] >= cycle:
            raise reader.fail(f"{leg['impact_duration']!r} is out of range; expected a number in "
                              f"(0, {cycle:g}): a hoof must leave the ground once a stride "
                              f"(cycle units, cycle = {cycle:g})",
                              leg_node["impact_duration"], f"legs.{leg_name}.impact_duration")
        legs.append(LegTiming(leg["impact_phase"] / cycle, leg["impact_duration"] / cycle,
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
        strides_per_second(values["paper_motion_frequency"])

    body, spine, sternum = values["body"], values["spine"], values["sternum"]
    head, tail, action = values["head"], values["tail"], values["leg_action"]
    return GaitSpec(
        name=values["name"] or path.stem, source=str(path),
        stride_frequency=frequency, speed=values["speed_m_s"],
        trunk_height=body["height_m"], bounce=body["bounce_m"], bounces_per_stride=body["bounces_per_stride"],
        bounce_phase=body["bounce_phase"] / cycle, pitch=math.radians(body["pitch_deg"]),
        pitches_per_stride=body["pitches_per_stride"], pitch_phase=body["pitch_phase"] / cycle,
        high=math.radians(body["high_deg"]),
        spine_swing=math.radians(spine["m_osc_deg"]), spine_c_error=spine["c_error"],
        spine_wave_lag=spine["wave_lag"] / cycle, spine_flex=math.radians(spine["flex_deg"]),
        spine_flexes_per_stride=spine["flexes_per_stride"],
        spine_flex_phase=spine["flex_phase"] / cycle,
        sternum_l_osc=sternum["l_osc_m"], sternum_c_error=sternum["c_error"],
        sternum_j_error=sternum["j_error_m"],
        head_high=math.radians(head["head_high_deg"]), head_pos=math.radians(head["head_pos_deg"]),
        nod=math.radians(head["nod_deg"]), head_oscillation=head["head_oscillation"],
        nod_phase=head["nod_phase"] / cycle,
        tail_swing_amplitude=math.radians(tail["swing_deg"]), tail_swing=tail["tail_swing"],
        tail_wave_lag=tail["wave_lag"] / cycle,
        carpus_flex=math.radians(action["carpus_flex_deg"]),
        hoof_flex=math.radians(action["hoof_flex_deg"]),
        breakover=math.radians(action["breakover_deg"]),
        breakover_share=action["breakover_share"],
        legs=tuple(legs))


def reference_text() -> str:
    """Every key of a gait spec with its default, unit and meaning, as commented YAML."""
    header = ["# quadbake gait spec: every key, its default, unit and meaning.",
              "# Phases and durations are in units of `cycle` (1 = stride fractions, 8 = eighths).",
              "# legs.* need impact_phase and impact_duration; everything else has a default.",
              "# Give exactly one of stride_frequency_hz and paper_motion_frequency."]
    return "\n".join(header + reference(SCHEMA)) + "\n"
