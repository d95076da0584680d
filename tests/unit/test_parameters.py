"""The one declaration of every gait parameter (model/parameters.py) and everything made from
it: the spec types, the YAML loader, the timeline's blending, the spec reference, the schema."""

from __future__ import annotations

import dataclasses
import inspect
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


# The unit each declared number has in code, named as the spec types' docstrings name it.
CODE_UNITS = {parameters.DEGREES: "rad", CYCLE: "stride fractions",
              parameters.PAPER_FREQUENCY: "strides/s"}


def _code_unit(parameter) -> str:
    if parameter.attribute == "turn":
        return "rad/s"
    unit = CODE_UNITS.get(parameter.conversion, parameter.unit)
    return unit or ("per stride" if parameter.per_stride else "ratio")


def _declared(attributes: tuple[str, ...]) -> list[tuple[str, object]]:
    """Each attribute with its default in code units, dataclasses.MISSING where a file must
    give it (required, or one of two alternatives)."""
    first = {}
    for parameter in PARAMETERS:
        first.setdefault(parameter.attribute, parameter)
    return [(name, dataclasses.MISSING if first[name].default in (None, REQUIRED)
             else first[name].to_code(first[name].default, cycle=1.0)) for name in attributes]


def _written(cls, names: list[str]) -> list[tuple[str, object]]:
    fields = {field.name: field for field in dataclasses.fields(cls)}
    return [(name, fields[name].default) for name in names]


def test_the_spec_types_fields_are_the_declared_parameters_with_their_defaults_in_order():
    gait_fields = [field.name for field in dataclasses.fields(spec.GaitSpec)]
    assert gait_fields == ["name", "source", *parameters.GAIT_ATTRIBUTES, "legs", "user_layer",
                           "skeleton", "scale_to_size"]
    leg_fields = [field.name for field in dataclasses.fields(spec.LegTiming)]
    assert leg_fields == list(parameters.LEG_ATTRIBUTES) == ["impact_phase", "duty_factor", "lift"]
    # Names, order and defaults (code units) together: a default written differently fails.
    assert _written(spec.GaitSpec, gait_fields[2:-4]) == _declared(parameters.GAIT_ATTRIBUTES)
    assert _written(spec.LegTiming, leg_fields) == _declared(parameters.LEG_ATTRIBUTES)
    assert _declared(("pitch", "speed"))[0][1] == pytest.approx(math.radians(1.0))
    assert _declared(("pitch", "speed"))[1][1] is dataclasses.MISSING


def test_the_spec_types_docstrings_give_each_number_its_code_unit():
    declared = {}
    for parameter in PARAMETERS:
        declared.setdefault(parameter.attribute, parameter)
    for cls, attributes in ((spec.GaitSpec, parameters.GAIT_ATTRIBUTES),
                            (spec.LegTiming, parameters.LEG_ATTRIBUTES)):
        lines = inspect.getdoc(cls).splitlines()
        for name in attributes:
            entry = lines.index(f"{name} : Value")
            unit = lines[entry + 1].strip().split(". ")[0]
            assert unit.lower() == _code_unit(declared[name]), name
        for field in dataclasses.fields(cls):
            assert any(line.startswith(f"{field.name} : ") for line in lines), field.name


def test_a_spec_made_in_code_takes_the_declared_defaults_as_a_loaded_one_does(write_yaml):
    legs = tuple(spec.LegTiming(impact_phase=phase, duty_factor=0.5)
                 for phase in (0.25, 0.25, 0.25, 0.25))
    made = spec.GaitSpec(name="t", source="t.yaml", stride_frequency=1.0, speed=1.0, legs=legs)
    loaded = gait_file.load(write_yaml("stride_frequency_hz: 1.0\nspeed_m_s: 1.0\nlegs:\n"
                                       + LEGS, name="t.yaml"))
    assert dataclasses.replace(made, source=loaded.source, skeleton=loaded.skeleton) == loaded
    assert made.is_steady and made.stride_length == 1.0
    assert "stride_frequency: Value" in inspect.getsource(spec.GaitSpec)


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
