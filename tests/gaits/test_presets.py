"""Every bundled preset, baked and measured from its own clip, against the paper and the published
horse figures in quadbake/reference/horse_gaits.yaml."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake.analysis import metrics
from quadbake.model import reference

from conftest import PRESETS, REFERENCE, baked, baked_spec, horse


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


LEGS = ("front_left", "front_right", "hind_left", "hind_right")


def lateral_phase(report) -> float:
    legs = report["legs"]
    return (legs["front_left"]["touchdown_phase"] - legs["hind_left"]["touchdown_phase"]) % 1.0


def test_the_amble_measures_as_the_paper_sets_it():
    report = baked("amble").report
    frame = 1.0 / report["frames_per_stride"]
    for name in LEGS:
        assert abs(report["legs"][name]["duty_factor"] - 3 / 8) <= frame + 1e-12
    landings = {name: report["legs"][name]["touchdown_phase"] for name in LEGS}
    # The paper's impact phases in eighths: FR 1, BL 3, FL 5, BR 7 -> that order, 2/8 apart.
    order = sorted(LEGS, key=landings.get)
    assert order == ["front_right", "hind_left", "front_left", "hind_right"]
    spacing = np.diff([landings[name] for name in order])
    assert np.all(np.abs(spacing - 2 / 8) <= frame + 1e-12)
    assert abs(landings["front_right"] - 1 / 8) <= frame + 1e-12
    assert abs(lateral_phase(report) - REFERENCE["gaits"]["amble"]["lateral_phase"]) <= frame


@pytest.mark.parametrize("gait", ["walk", "trot"])
def test_walk_and_trot_match_the_published_duty_factor_and_lateral_phase(gait):
    report = baked(gait).report
    published = REFERENCE["gaits"][gait]
    frame = 1.0 / report["frames_per_stride"]
    low, high = published["duty_factor"]
    for name in LEGS:
        assert low - frame <= report["legs"][name]["duty_factor"] <= high + frame, name
    assert abs(lateral_phase(report) - published["lateral_phase"]) <= frame
    assert (published["stride_hz"][0] <= report["stride_frequency_hz"]
            <= published["stride_hz"][1])
    assert published["speed_m_s"][0] <= report["speed_m_s"] <= published["speed_m_s"][1]


def test_the_standing_horse_keeps_all_four_hooves_down():
    result = baked_spec("stand")
    assert all(leg["duty_factor"] == 1.0 for leg in result.report["legs"].values())
    assert result.report["speed_m_s"] == pytest.approx(0.0, abs=1e-9)
    hooves = metrics.joint_world_positions(result.clip, horse())[:, horse().hoof_joints]
    assert np.abs(hooves - hooves[0]).max() < 1e-9
    head = metrics.joint_world_positions(result.clip, horse())[:, horse().head, 1]
    assert np.ptp(head) > 0.01  # breathing and head motion
