"""The one declaration of every gait parameter (model/parameters.py) and everything made from
it: the spec types, the YAML loader, the timeline's blending, the spec reference, the schema."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest

from quadbake.inputs import gait_file, json_schema, resources
from quadbake.errors import QuadbakeError
from quadbake.model import parameters, spec, timeline
from quadbake.model.parameters import CYCLE, PARAMETERS, REQUIRED

LEGS = "".join(f"  {leg}: {{impact_phase: 0.25, impact_duration: 0.5}}\n"
               for leg in ("front_left", "front_right", "hind_left", "hind_right"))


# The spec types' fields, written out: code that reads a GaitSpec (the API's users' too) names
# them, so a renamed, lost or new parameter must show here.
GAIT_FIELDS = [
    "name", "source",
    "stride_frequency", "speed", "turn", "turn_pivot", "slope",
    "trunk_height", "bounce", "bounces_per_stride", "bounce_phase",
    "pitch", "pitches_per_stride", "pitch_phase", "pitch_pivot", "lean_share", "high",
    "spine_swing", "spine_c_error", "spine_wave_lag", "spine_flex", "spine_flexes_per_stride",
    "spine_flex_phase", "spine_stretch",
    "sternum_l_osc", "sternum_c_error", "sternum_j_error",
    "head_high", "head_pos", "nod", "head_oscillation", "nod_phase",
    "tail_swing_amplitude", "tail_swing", "tail_wave_lag", "tail_carriage",
    "carpus_flex", "hoof_flex", "hind_hoof_flex", "breakover", "breakover_share",
    "blade_follow_through", "hind_breakover_share", "hock_drive",
    "legs", "user_layer", "skeleton", "scale_to_size",
]


def test_the_spec_types_have_an_attribute_for_each_declared_parameter_and_no_other():
    assert [field.name for field in dataclasses.fields(spec.GaitSpec)] == GAIT_FIELDS
    assert [field.name for field in dataclasses.fields(spec.LegTiming)] == \
        ["impact_phase", "duty_factor", "lift"]
    for attribute in parameters.GAIT_ATTRIBUTES + parameters.LEG_ATTRIBUTES:
        assert attribute in spec.GaitSpec.__doc__ + spec.LegTiming.__doc__


def test_every_declared_parameter_is_read_by_the_bake():
    # A parameter that the model never reads is a knob that does nothing. Read as an attribute
    # (values.bounce) or by name (cycles("spine_c_error")), outside its declaration and types.
    package = Path(parameters.__file__).resolve().parents[1]
    code = "\n".join(path.read_text() for path in package.rglob("*.py")
                     if path.name not in ("parameters.py", "spec.py"))
    unread = [attribute for attribute in parameters.GAIT_ATTRIBUTES + parameters.LEG_ATTRIBUTES
              if not re.search(rf"\.{attribute}\b|[\"']{attribute}[\"']", code)]
    assert unread == []


def _value_in_range(parameter) -> float | int:
    """A value inside the parameter's range, distinct from its default."""
    low = parameter.low if parameter.low is not None else -1.0
    high = parameter.high if parameter.high is not None else 1.0
    if parameter.conversion == CYCLE:
        high = 1.0  # the cycle, in these specs
    value = low + 0.37 * (high - low)
    return int(math.ceil(value)) if parameter.kind == "integer" else value


def _spec_text(parameter, value) -> str:
    if parameter.per_leg:
        legs = LEGS.replace("impact_duration: 0.5",
                            f"impact_duration: 0.5, {parameter.key}: {value}"
                            if parameter.key != "impact_duration" else
                            f"impact_duration: {value}")
        if parameter.key == "impact_phase":
            legs = LEGS.replace("impact_phase: 0.25", f"impact_phase: {value}")
        return "stride_frequency_hz: 1.0\nspeed_m_s: 1.0\nlegs:\n" + legs
    top = {key: number for key, number in {"stride_frequency_hz": 1.0, "speed_m_s": 1.0}.items()
           if not (parameter.attribute == "stride_frequency" and key.startswith("stride"))
           and key != parameter.key}
    lines = [f"{key}: {number}" for key, number in top.items()]
    if parameter.section:
        lines += [f"{parameter.section}:", f"  {parameter.key}: {value}"]
    else:
        lines.append(f"{parameter.key}: {value}")
    return "\n".join(lines) + "\nlegs:\n" + LEGS


@pytest.mark.parametrize("parameter", PARAMETERS, ids=lambda p: f"{p.section}.{p.key}")
def test_each_declared_key_loads_into_its_attribute_in_code_units(write_yaml, parameter):
    value = _value_in_range(parameter)
    gait = gait_file.load(write_yaml(_spec_text(parameter, value)))
    holder = gait.legs[2] if parameter.per_leg else gait
    expected = parameter.to_code(value, 1.0)
    assert getattr(holder, parameter.attribute) == pytest.approx(expected)
    if parameter.conversion == parameters.DEGREES:
        assert expected == pytest.approx(math.radians(value))


@pytest.mark.parametrize("parameter", [p for p in PARAMETERS if p.default not in (None, REQUIRED)],
                         ids=lambda p: f"{p.section}.{p.key}")
def test_each_default_is_in_the_reference_the_schema_and_the_loaded_spec(write_yaml, parameter):
    gait = gait_file.load(write_yaml("stride_frequency_hz: 1.0\nspeed_m_s: 1.0\nlegs:\n" + LEGS))
    holder = gait.legs[0] if parameter.per_leg else gait
    assert getattr(holder, parameter.attribute) == pytest.approx(parameter.to_code(
        parameter.default, 1.0))
    assert f"{parameter.key}: {parameter.default:g}  # {parameter.meaning}" in \
        gait_file.reference_text()
    section = json_schema.gait_schema()["$defs"]["gait"]
    for part in ([parameter.section] if parameter.section else []) + \
            (["front_left"] if parameter.per_leg else []):
        section = section["properties"][part]
    declared = section["properties"][parameter.key]["anyOf"][0] if parameter.animatable else \
        section["properties"][parameter.key]
    assert declared["default"] == parameter.default
    assert declared.get("minimum", declared.get("exclusiveMinimum")) == parameter.low


@pytest.mark.parametrize("parameter", PARAMETERS, ids=lambda p: f"{p.section}.{p.key}")
def test_each_declared_range_is_enforced_by_the_loader(write_yaml, parameter):
    with pytest.raises(QuadbakeError) as caught:
        gait_file.load(write_yaml(_spec_text(parameter, parameter.low - 1)))
    assert "out of range" in str(caught.value) and parameter.key in str(caught.value)


def test_every_parameter_has_a_lower_bound():
    assert all(parameter.low is not None for parameter in PARAMETERS)


def _two_gaits(attribute: str, first: float, second: float) -> timeline.Track:
    walk = gait_file.load(resources.find_gait("walk"))
    change = {attribute: first}, {attribute: second}
    if attribute in parameters.LEG_ATTRIBUTES:
        change = tuple({"legs": tuple(dataclasses.replace(leg, **{attribute: value})
                                      for leg in walk.legs)} for value in (first, second))
    items = tuple(spec.SequenceItem(dataclasses.replace(walk, **values), 2.0, blend)
                  for values, blend in zip(change, (0.0, 2.0)))
    return timeline.track_of(spec.Sequence("blend", "test", items))


@pytest.mark.parametrize("attribute", sorted(parameters.PHASES))
def test_declared_phases_blend_the_short_way_round_and_other_numbers_straight(attribute):
    track = _two_gaits(attribute, 0.9, 0.1)
    values = track.values(np.array([3.0]))  # halfway through the blend
    holder = values.legs[0] if attribute in parameters.LEG_ATTRIBUTES else values
    assert np.mod(getattr(holder, attribute)[0], 1.0) == pytest.approx(0.0, abs=1e-9)
    straight = _two_gaits("bounce", 0.09, 0.01).values(np.array([3.0]))
    assert straight.bounce[0] == pytest.approx(0.05)


def test_the_timeline_integrates_every_per_stride_oscillator():
    track = timeline.track_of(gait_file.load(resources.find_gait("trot")))
    for attribute in parameters.PER_STRIDE:
        cycles = track.cycles(attribute, np.array([0.0, 1.0]))
        per_second = getattr(track.segments[0].spec, attribute) * \
            track.segments[0].spec.stride_frequency
        assert cycles[1] - cycles[0] == pytest.approx(per_second, rel=1e-6)
