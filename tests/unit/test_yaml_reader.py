"""The YAML reader's fields (quadbake/inputs/yaml_reader.py): ranges reported with their units."""

from __future__ import annotations

from quadbake.inputs.yaml_reader import Field


def test_field_ranges_are_reported_with_units():
    from quadbake.inputs.yaml_reader import expectation
    assert expectation(Field("x", "number", 0.0, "m", "", 0.0, 0.5)) == "a number in [0, 0.5] (m)"
    assert expectation(Field("x", "number", 0.0, "", "", 0.0, 1.0, low_open=True,
                             high_open=True)) == "a number in (0, 1)"
