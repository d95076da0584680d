"""Every preset, baked and measured from its own clip, against the published horse figures in
quadbake/reference/horse_gaits.yaml; and the preset table in the README is the one the code
makes."""

from __future__ import annotations

import re

import pytest

from quadbake.analysis import preset_table
from quadbake.analysis import reference
from quadbake.model import speed

from conftest import PRESETS, ROOT, baked

# Moments of suspension a stride, as the reference describes each gait: walking gaits and the
# singlefoot family ("1 and 2 feet down in turn") have none; trot and pace two ("2 moments of
# suspension a stride", "running gait with suspension"); canter and gallop one.
SUSPENSIONS = {"walk": 0, "amble": 0, "tolt": 0, "rack": 0, "running_walk": 0, "fox_trot": 0,
               "trot": 2, "pace": 2, "canter": 1, "canter_left": 1, "gallop": 1}
# The reference's named sequences as beats.
NAMED_SEQUENCES = {"lateral": [["LH"], ["LF"], ["RH"], ["RF"]],
                   "diagonal": [["LH", "RF"], ["RH", "LF"]],
                   "lateral_couplets": [["LH", "LF"], ["RH", "RF"]]}
SINGLE_VALUE_TOLERANCE = {"duty_factor": 0.01, "lateral_phase": 0.02, "speed_m_s": 0.02,
                          "stride_hz": 0.03, "head_nods_per_stride": 0.0}


def inside(value: float, published, key: str) -> bool:
    if isinstance(published, list):
        low, high = published
        return low - 1e-9 <= value <= high + 1e-9
    return abs(value - published) <= SINGLE_VALUE_TOLERANCE[key] * max(1.0, abs(published))


def beats_of(sequence) -> list[set]:
    if isinstance(sequence, str):
        sequence = NAMED_SEQUENCES[sequence]
    return [set(item) if isinstance(item, list) else {item} for item in sequence]


@pytest.fixture(scope="module", params=PRESETS)
def measured(request):
    return request.param, baked(request.param, fps=60, cycles=2).report, \
        reference.gait(request.param)


def test_every_bundled_gait_of_the_issue_is_there():
    assert set(PRESETS) >= set(SUSPENSIONS)


def test_duty_factors(measured):
    name, report, published = measured
    duty = published.get("duty_factor")
    if isinstance(duty, dict):
        for end in ("fore", "hind"):
            assert inside(report["duty_factor"][end], duty[end], "duty_factor"), (name, end)
    elif duty is not None:
        for leg, figures in report["legs"].items():
            assert inside(figures["duty_factor"], duty, "duty_factor"), (name, leg)
    else:  # the canter's is not published: a canter's legs are down less than half the stride
        assert all(0.2 < figures["duty_factor"] < 0.5 for figures in report["legs"].values())


def test_footfalls(measured):
    name, report, published = measured
    if "lateral_phase" in published:
        assert inside(report["lateral_phase"], published["lateral_phase"], "lateral_phase")
    sequence = published["sequence"]
    assert [set(beat) for beat in report["footfall_order"]] == beats_of(sequence), name
    assert report["beats"] == len(beats_of(sequence))


RATES = {"stride_hz": "stride_frequency_hz", "speed_m_s": "speed_m_s",
         "stride_length_m": "stride_length_m", "relative_stride_length": "relative_stride_length",
         "head_nods_per_stride": "head_nods_per_stride"}


def test_published_rates_and_lengths(measured):
    """Each figure the reference gives for the gait; where it gives none, nothing to hold to."""
    name, report, published = measured
    for published_key, key in RATES.items():
        if published_key in published:
            tolerance_key = published_key if published_key in SINGLE_VALUE_TOLERANCE else \
                "speed_m_s"
            assert inside(report[key], published[published_key], tolerance_key), \
                (name, key, report[key], published[published_key])


def test_suspension_and_rhythm(measured):
    name, report, _ = measured
    assert report["suspensions_per_stride"] == SUSPENSIONS[name]
    assert (report["suspension_share"] > 0.05) == (SUSPENSIONS[name] > 0)
    symmetric = SUSPENSIONS[name] != 1
    assert report["trunk_bounces_per_stride"] == (2 if symmetric else 1)
    assert report["max_stance_slip_m"] < 1e-3
    assert all(leg["unreached_ik_frames"] == 0 for leg in report["legs"].values())


def test_the_readme_table_is_the_generated_one():
    readme = (ROOT / "README.md").read_text()
    found = re.search(r"<!-- preset-table -->\n(.*?)<!-- /preset-table -->", readme, re.S)
    assert found, "README.md lacks the preset table markers"
    assert found.group(1) == preset_table.markdown(), "run `make readme` to regenerate the table"


def test_the_stride_law_matches_the_reference_text():
    law = reference.published()["scaling"]["stride_vs_speed"]
    gain, power = map(float, re.search(r"=\s*([\d.]+)\s*\*\s*Froude\^([\d.]+)", law).groups())
    assert (gain, power) == (speed.STRIDE_LAW_GAIN, speed.STRIDE_LAW_POWER)
