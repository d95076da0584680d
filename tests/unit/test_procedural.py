"""The paper's equations (Bhatti et al. §V, eq. 1, 2, 4) and the leg cycle of §V.A, as
quadbake/model/procedural.py computes them, against values worked out by hand.

The paper's argument tf * M_freq (tf in s, M_freq in rad/s) is 2 pi times the stride phase, so
an oscillator with C_error (or J_error) swings per stride has `cycles` = C_error * M_freq * tf /
(2 pi) (the module's docstring). Each expected value below is written out, with its arithmetic
beside it; none comes from the code under test.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from quadbake.inputs import gait_file, resources
from quadbake.model import procedural, timeline
from quadbake.model.timeline import LegEvents

# The paper's amble (§VI): M_freq 4 rad/s, so 4 / (2 pi) strides/s and a stride of pi / 2 s.
M_FREQ = 4.0
TF = 0.3  # s: tf * M_freq = 1.2 rad


def gait(frames: int, **values) -> SimpleNamespace:
    """The per-frame values (F,) the functions read, each a constant over `frames`."""
    return SimpleNamespace(**{name: np.full(frames, float(value))
                              for name, value in values.items()})


# Eq. (1): S_sw = sin(tf * M_freq * C_error) * M_osc.

def test_spine_swing_is_equation_1_at_the_paper_s_frequency():
    c_error, m_osc = 2.0, 0.2
    cycles = np.array([c_error * M_FREQ * TF / (2 * math.pi)])  # 2.4 / (2 pi)
    swing = procedural.spine_swing(gait(1, spine_swing=m_osc, spine_wave_lag=0.0), cycles, 1)
    # sin(0.3 * 4 * 2) * 0.2 = sin(2.4) * 0.2 = 0.675463180551 * 0.2
    assert swing[0, 0] == pytest.approx(0.135092636110, abs=1e-12)


def test_spine_swing_travels_along_the_spine_by_its_wave_lag():
    cycles = np.array([0.0, 0.125, 0.25, 0.5])
    swing = procedural.spine_swing(gait(4, spine_swing=0.2, spine_wave_lag=0.1), cycles, 2)
    assert swing.shape == (4, 2)
    # The pelvis end: 0.2 sin(2 pi c): sin 0 = 0, sin(pi/4) = 0.707106781, sin(pi/2) = 1, sin pi = 0
    assert swing[:, 0] == pytest.approx([0.0, 0.141421356, 0.2, 0.0], abs=1e-9)
    # The next joint, 0.1 stride behind: 0.2 sin(2 pi (c - 0.1)): sin(-0.2 pi) = -0.587785252,
    # sin(0.05 pi) = 0.156434465, sin(0.3 pi) = 0.809016994, sin(0.8 pi) = 0.587785252
    assert swing[:, 1] == pytest.approx([-0.117557050, 0.031286893, 0.161803399, 0.117557050],
                                        abs=1e-9)


# Eq. (2): sin(tf * M_freq * J_error), for the head (nod) and the tail.

def test_head_nod_is_equation_2_a_quarter_nod_on():
    # nod = A sin(2 pi (c - J nod_phase) + pi/2): with nod_phase = 1 / (4 J) the shift is a
    # quarter nod and the quarter period cancels it, leaving the paper's A sin(tf M_freq J).
    j_error, nod = 2.0, 0.05
    cycles = np.array([j_error * M_FREQ * TF / (2 * math.pi)])
    values = gait(1, nod=nod, head_oscillation=j_error, nod_phase=1 / (4 * j_error))
    # 0.05 sin(0.3 * 4 * 2) = 0.05 * 0.675463180551
    assert procedural.head_nod(values, cycles)[0] == pytest.approx(0.033773159028, abs=1e-12)


def test_head_nod_is_lowest_at_its_phase():
    # Two nods a stride, lowest (head down +) at nod_phase 0.25: cycles 2 * 0.25 = 0.5.
    values = gait(4, nod=0.05, head_oscillation=2.0, nod_phase=0.25)
    cycles = np.array([0.5, 0.75, 1.0, 1.5])
    # 0.05 cos(2 pi (c - 0.5)): cos 0 = 1, cos(pi/2) = 0, cos pi = -1, cos(2 pi) = 1
    assert procedural.head_nod(values, cycles) == pytest.approx([0.05, 0.0, -0.05, 0.05],
                                                                abs=1e-12)


def test_tail_swing_is_equation_2_travelling_to_the_tip():
    values = gait(1, tail_swing_amplitude=0.1, tail_wave_lag=0.25)
    swing = procedural.tail_swing(values, np.array([0.25]), 3)
    # 0.1 sin(2 pi (0.25 - 0.25 k)) for k = 0, 1, 2: sin(pi/2), sin 0, sin(-pi/2)
    assert swing[0] == pytest.approx([0.1, 0.0, -0.1], abs=1e-12)


# Eq. (4): LegSternum.tZ = cos(tf * M_freq - pi/4) * L_osc * C_error + J_error.

def test_sternum_is_equation_4_at_the_paper_s_frequency():
    values = gait(1, sternum_l_osc=0.02, sternum_c_error=1.5, sternum_j_error=0.005)
    phase = np.array([M_FREQ * TF / (2 * math.pi)])  # 1.2 / (2 pi)
    # cos(1.2 - pi/4) = cos(0.414601836603) = 0.915276783; * 0.02 * 1.5 = 0.027458304 + 0.005
    assert procedural.sternum_offset(values, phase)[0] == pytest.approx(0.032458304, abs=1e-9)


def test_sternum_over_a_stride():
    values = gait(4, sternum_l_osc=0.02, sternum_c_error=1.5, sternum_j_error=0.005)
    phase = np.array([0.0, 0.125, 0.375, 0.625])
    # 0.03 cos(2 pi p - pi/4) + 0.005: cos(-pi/4) = 0.707106781 -> 0.026213203; cos 0 = 1 ->
    # 0.035; cos(pi/2) = 0 -> 0.005; cos pi = -1 -> -0.025
    assert procedural.sternum_offset(values, phase) == pytest.approx(
        [0.026213203, 0.035, 0.005, -0.025], abs=1e-9)


def test_trunk_bounce_and_pitch_are_lowest_and_furthest_down_at_their_phases():
    bounce = gait(3, bounce=0.015, bounces_per_stride=2.0, bounce_phase=0.125)
    # -0.015 cos(2 pi (c - 2 * 0.125)) at c = 0.25, 0.5, 0.75: cos 0, cos(pi/2), cos pi
    assert procedural.trunk_bounce(bounce, np.array([0.25, 0.5, 0.75])) == pytest.approx(
        [-0.015, 0.0, 0.015], abs=1e-12)
    pitch = gait(2, pitch=0.02, pitches_per_stride=1.0, pitch_phase=0.5)
    # 0.02 cos(2 pi (c - 0.5)) at c = 0.5 and 0: cos 0 = 1, cos(-pi) = -1
    assert procedural.trunk_pitch(pitch, np.array([0.5, 0.0])) == pytest.approx(
        [0.02, -0.02], abs=1e-12)



def test_the_lumbar_joints_bend_more_in_the_backs_phase():
    """spine_flex at every joint, spine_lumbar_flex more at the hind half (two of five), the
    one cosine: most rounded at flex_phase."""
    back = gait(2, spine_flex=0.01, spine_lumbar_flex=0.1, spine_flexes_per_stride=1.0,
                spine_flex_phase=0.25)
    bends = procedural.spine_bends(back, np.array([0.25, 0.75]), 5)
    # At c = 0.25: cos 0 = 1, lumbar 0.01 + 0.1; at 0.75: cos pi = -1.
    assert bends[0] == pytest.approx([0.11, 0.11, 0.01, 0.01, 0.01], abs=1e-12)
    assert bends[1] == pytest.approx([-0.11, -0.11, -0.01, -0.01, -0.01], abs=1e-12)
    assert [procedural.lumbar_joints(n) for n in (1, 2, 5, 6)] == [1, 1, 2, 3]
    # None: every joint exactly spine_flex, as before the key.
    plain = gait(1, spine_flex=0.03, spine_lumbar_flex=0.0, spine_flexes_per_stride=1.0,
                 spine_flex_phase=0.0)
    flex = procedural.spine_flex(plain, np.array([0.1]))
    assert np.array_equal(procedural.spine_bends(plain, np.array([0.1]), 5),
                          np.repeat(flex[:, None], 5, axis=1))


# The swing's shapes, at their ends and midpoints.

def test_ease_is_minimum_jerk():
    # p^3 (10 - 15 p + 6 p^2): 0; 0.015625 * 6.625 = 0.103515625; 0.125 * 4 = 0.5;
    # 0.421875 * (10 - 11.25 + 3.375) = 0.421875 * 2.125 = 0.896484375; 1 * 1 = 1
    progress = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
    assert procedural.ease(progress) == pytest.approx(
        [0.0, 0.103515625, 0.5, 0.896484375, 1.0], abs=1e-12)
    # Its slope 30 p^2 (1 - p)^2 is 0 at both ends: over 1e-3 it moves about 10 * 1e-9.
    assert procedural.ease(np.array([1e-3]))[0] == pytest.approx(9.985006e-9, rel=1e-6)


def test_lift_arc_peaks_at_the_swing_peak_and_meets_the_ground_at_both_ends():
    # bend = (0.5 / 0.4 - 1) / (1 - 0.4) = 0.416666667; s = p (1 + bend (1 - p)).
    # p = 0.4: s = 0.4 * 1.25 = 0.5, sin(pi / 2) = 1. p = 0.2: s = 0.2 * 1.333333333 =
    # 0.266666667, sin(0.837758041) = 0.743144825. p = 0.5: s = 0.5 * 1.208333333 = 0.604166667,
    # sin(1.898041138) = 0.946930129.
    progress = np.array([0.0, 0.2, 0.4, 0.5, 1.0])
    assert procedural.lift_arc(progress) == pytest.approx(
        [0.0, 0.743144825, 1.0, 0.946930129, 0.0], abs=1e-9)
    # The bump is its square: 1 at the peak, 0.946930129^2 = 0.896676670 at the midpoint.
    assert procedural.swing_bump(np.array([0.4, 0.5])) == pytest.approx(
        [1.0, 0.896676670], abs=1e-9)


def test_swing_travel_ramps_from_rest_holds_and_ramps_to_rest():
    # A ramp of 0.12 (the default swing_ramp). The held speed is 1 / (1 - 0.12) = 1.136363636;
    # a ramp covers half its length at it: 0.06 / 0.88 = 0.068181818 by p = 0.12. Mid-ramp
    # (p = 0.06, x = 0.5): 1.136363636 * 0.12 * (0.5^3 - 0.5 * 0.5^4 = 0.09375) = 0.012784091.
    # Halfway: (0.06 + 0.38) / 0.88 = 0.5. p = 0.94 mirrors p = 0.06: 1 - 0.012784091 =
    # 0.987215909.
    progress = np.array([0.0, 0.06, 0.12, 0.5, 0.94, 1.0])
    assert procedural.swing_travel(progress, np.full(6, 0.12)) == pytest.approx(
        [0.0, 0.012784091, 0.068181818, 0.5, 0.987215909, 1.0], abs=1e-9)
    # A ramp of 0.05: held speed 1 / 0.95 = 1.052631579; by p = 0.05, 0.025 / 0.95 =
    # 0.026315789; at p = 0.12, already held: 0.026315789 + 0.07 / 0.95 = 0.100000000.
    assert procedural.swing_travel(np.array([0.05, 0.12, 0.5]), np.full(3, 0.05)) == \
        pytest.approx([0.026315789, 0.1, 0.5], abs=1e-9)


# The leg cycle (§V.A): each leg planted from its impact phase for its duration.

# The paper's amble in eighths of a stride; legs in the code's order.
AMBLE = {"front_left": 5, "front_right": 1, "hind_left": 3, "hind_right": 7}
DURATION = 3  # eighths


def amble_events(stride_s: float) -> LegEvents:
    """Landings a stride apart at each leg's impact phase, from one stride before 0 to two
    after, each planted for 3/8 of a stride; spots, travel and speeds 0 (standing in place)."""
    touchdown = tuple(stride_s * (np.arange(-1, 3) + eighths / 8) for eighths in AMBLE.values())
    liftoff = tuple(down + stride_s * DURATION / 8 for down in touchdown)
    zeros = tuple(np.zeros(4) for _ in AMBLE)
    swing_s = stride_s * (8 - DURATION) / 8
    return LegEvents(touchdown, liftoff, zeros, zeros, zeros, zeros, zeros,
                     tuple(np.full(4, swing_s) for _ in AMBLE), tuple(0.15 for _ in AMBLE))


def test_the_amble_s_legs_land_at_their_impact_phases_for_three_eighths():
    # A 2 s stride (an eighth is 0.25 s). FL lands at 5/8 (1.25 s), lifts 0.75 s later (2.0 s);
    # FR lands at 1/8 (0.25 s), lifts at 1.0 s; BL lands at 3/8 (0.75 s), lifts at 1.5 s;
    # BR lands at 7/8 (1.75 s), lifts at 2.5 s (its stance before: -0.25 s to 0.5 s).
    # Each swing lasts 5/8 of the stride, 1.25 s.
    cycle = procedural.leg_cycle(amble_events(2.0), np.array([0.6, 1.4]))
    # At 0.6 s: FL swings from 0.0 s: 0.6 / 1.25 = 0.48; FR stands since 0.25 s: 0.35 / 0.75 =
    # 0.466666667; BL swings from -0.5 s: 1.1 / 1.25 = 0.88; BR swings from 0.5 s: 0.1 / 1.25 =
    # 0.08. At 1.4 s: FL stands since 1.25 s: 0.15 / 0.75 = 0.2; FR swings from 1.0 s: 0.4 /
    # 1.25 = 0.32; BL stands since 0.75 s: 0.65 / 0.75 = 0.866666667; BR swings: 0.9 / 1.25 =
    # 0.72.
    assert cycle.in_stance.tolist() == [[False, True, False, False], [True, False, True, False]]
    assert cycle.stance_progress == pytest.approx(np.array(
        [[1.0, 0.466666667, 1.0, 1.0], [0.2, 1.0, 0.866666667, 1.0]]), abs=1e-9)
    assert cycle.swing_progress == pytest.approx(np.array(
        [[0.48, 0.0, 0.88, 0.08], [0.0, 0.32, 0.0, 0.72]]), abs=1e-9)
    assert cycle.stance_seconds == pytest.approx(np.full((2, 4), 0.75))
    assert cycle.swing_seconds == pytest.approx(np.full((2, 4), 1.25))
    # A swing as long as its gait's steady swing lifts the hoof all the way.
    assert cycle.lifting == pytest.approx(np.ones((2, 4)))


def test_the_amble_s_legs_are_down_three_eighths_of_the_stride_in_lateral_sequence():
    times = np.arange(800) * 2.0 / 800  # one 2 s stride, 800 samples
    cycle = procedural.leg_cycle(amble_events(2.0), times)
    # A duty factor of 3/8: 300 of the 800 samples planted, for every leg.
    assert cycle.in_stance.sum(axis=0).tolist() == [300, 300, 300, 300]
    # The landings in time order from the stride's start: FR (1/8), BL (3/8), FL (5/8), BR
    # (7/8): right fore, left hind, left fore, right hind, a lateral-sequence singlefoot.
    landed = np.flatnonzero((cycle.in_stance[1:] & ~cycle.in_stance[:-1]).any(axis=1)) + 1
    order = [np.flatnonzero(cycle.in_stance[sample] & ~cycle.in_stance[sample - 1])[0]
             for sample in landed]
    assert [list(AMBLE)[leg] for leg in order] == [
        "front_right", "hind_left", "front_left", "hind_right"]
    assert (times[landed] / 2.0).tolist() == [0.125, 0.375, 0.625, 0.875]


def test_the_amble_preset_times_its_landings_as_the_paper_does():
    # gaits/amble.yaml, the paper's numbers: a stride of 2 pi / 4 = pi / 2 = 1.570796327 s; an
    # eighth 0.196349541 s. FL lands at 5 eighths (0.981747704 s), FR at 1 (0.196349541 s),
    # BL at 3 (0.589048623 s), BR at 7 (1.374446786 s); each stays 3 eighths, 0.589048623 s.
    events = timeline.track_of(gait_file.load(resources.find_gait("amble")), 4.0).events
    first = [down[np.searchsorted(down, 0.0)] for down in events.touchdown]
    assert first == pytest.approx([0.981747704, 0.196349541, 0.589048623, 1.374446786],
                                  abs=1e-9)
    for down, up in zip(events.touchdown, events.liftoff):
        assert np.diff(down) == pytest.approx(np.full(len(down) - 1, 1.570796327), abs=1e-9)
        assert up - down == pytest.approx(np.full(len(down), 0.589048623), abs=1e-9)
