"""The paper's trigonometric model (§V, eq. 1, 2, 4) and the leg cycle that replaces eq. (3).

Every function takes the stride phase: stride cycles since the clip's start, shape (F,). The
paper's expression argument tf * M_freq (tf in seconds, radians) is 2*pi times the stride phase,
so a harmonic count (C_error, J_error) is the number of oscillations per stride.

Eq. (3) is garbled as printed; the leg cycle of §V.A replaces it. Its terms map onto ours:
- L_cycle (leg cycles per second) is the stride frequency: each leg steps once per stride;
- L_ip, the impact phase, is when the hoof lands, as a stride fraction (`LegTiming.impact_phase`);
- L_dp, the duration phase, is how long the hoof stays down (`LegTiming.duty_factor`);
- L_cp, the contact phase, is the leg's own cyclic time 0..1, 0 at its landing (`leg_phase`);
- FPS only turns frames into seconds: we sample time k / fps (clip.py), never per-frame steps.
A leg's cycle starts at its stance (§V.A, fig. 4): planted for leg_phase < duty factor, then a
swing that ends at the next landing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .spec import GaitSpec

TAU = 2.0 * np.pi
# Where in the swing (0..1) the hoof is highest and the knee most bent: horses lift early.
SWING_PEAK = 0.4


def spine_swing(spec: GaitSpec, stride_phase: np.ndarray, joints: int) -> np.ndarray:
    """Eq. (1) per spine joint: S_sw = sin(tf * M_freq * C_error) * M_osc, as yaw (F, joints) rad.

    Joint k lags k * wave_lag strides behind the pelvis end, so the swing travels along the spine.
    """
    lag = spec.spine_wave_lag * np.arange(joints)
    return spec.spine_swing * np.sin(TAU * (spec.spine_c_error * stride_phase[:, None] - lag))


def spine_flex(spec: GaitSpec, stride_phase: np.ndarray) -> np.ndarray:
    """Eq. (1) in the sagittal plane: flexion (F,) rad of every spine joint, back rounded
    positive, most rounded at flex_phase."""
    return spec.spine_flex * np.cos(TAU * spec.spine_flexes_per_stride
                                    * (stride_phase - spec.spine_flex_phase))


def head_nod(spec: GaitSpec, stride_phase: np.ndarray) -> np.ndarray:
    """Eq. (2) for the head and neck: nod (F,) rad, head down positive.

    sin(tf * M_freq * J_error) shifted a quarter period so that nod_phase is the lowest point.
    """
    return spec.nod * np.sin(TAU * spec.head_oscillation * (stride_phase - spec.nod_phase)
                             + 0.5 * np.pi)


def tail_swing(spec: GaitSpec, stride_phase: np.ndarray, joints: int) -> np.ndarray:
    """Eq. (2) for the tail, per tail joint: yaw (F, joints) rad, a wave travelling to the tip."""
    lag = spec.tail_wave_lag * np.arange(joints)
    return spec.tail_swing_amplitude * np.sin(TAU * (spec.tail_swing * stride_phase[:, None]
                                                      - lag))


def sternum_offset(spec: GaitSpec, stride_phase: np.ndarray) -> np.ndarray:
    """Eq. (4): LegSternum.tZ = cos(tf * M_freq - pi/4) * L_osc * C_error + J_error, (F,) m."""
    return (np.cos(TAU * stride_phase - 0.25 * np.pi) * spec.sternum_l_osc * spec.sternum_c_error
            + spec.sternum_j_error)


def trunk_bounce(spec: GaitSpec, stride_phase: np.ndarray) -> np.ndarray:
    """Bounce: the trunk's height change (F,) m, lowest at bounce_phase."""
    return -spec.bounce * np.cos(TAU * spec.bounces_per_stride
                                 * (stride_phase - spec.bounce_phase))


def trunk_pitch(spec: GaitSpec, stride_phase: np.ndarray) -> np.ndarray:
    """Trunk pitch (F,) rad, nose down positive, furthest down at pitch_phase."""
    return spec.pitch * np.cos(TAU * spec.pitches_per_stride * (stride_phase - spec.pitch_phase))


@dataclass(frozen=True)
class LegCycle:
    """Where each leg is in its own cycle, (F, L) arrays.

    stride_index: which of the leg's landings was the last (int; -1 before its first).
    leg_phase: the leg's cyclic time 0..1 since that landing (the paper's contact phase).
    in_stance: leg_phase < duty factor.
    swing_progress: 0..1 through the swing (0 throughout stance).
    stance_progress: 0..1 through the stance (1 throughout swing).
    """

    stride_index: np.ndarray
    leg_phase: np.ndarray
    in_stance: np.ndarray
    swing_progress: np.ndarray
    stance_progress: np.ndarray


def leg_cycle(spec: GaitSpec, stride_phase: np.ndarray) -> LegCycle:
    impact = np.array([leg.impact_phase for leg in spec.legs])
    duty = np.array([leg.duty_factor for leg in spec.legs])
    since_impact = stride_phase[:, None] - impact
    stride_index = np.floor(since_impact)
    leg_phase = since_impact - stride_index
    in_stance = leg_phase < duty
    swing = np.where(in_stance, 0.0, (leg_phase - duty) / (1.0 - duty))
    stance = np.where(in_stance, leg_phase / duty, 1.0)
    return LegCycle(stride_index.astype(np.int64), leg_phase, in_stance, swing, stance)


# Share of the swing spent speeding the hoof up from rest, and again slowing it to rest.
SWING_RAMP = 0.12


def ease(progress: np.ndarray) -> np.ndarray:
    """Minimum-jerk 0 -> 1: zero speed and acceleration at both ends."""
    return progress ** 3 * (10.0 - 15.0 * progress + 6.0 * progress ** 2)


def swing_travel(progress: np.ndarray) -> np.ndarray:
    """How far (0 -> 1) a swinging hoof has gone between lift-off and landing.

    Its speed ramps smoothly up from rest over the first SWING_RAMP of the swing, holds, and
    ramps down to rest for the last SWING_RAMP: it leaves and meets the ground at rest, and,
    unlike a minimum-jerk profile, spends little time slower than the body, so it neither trails
    far behind after lift-off nor overshoots ahead before landing (legs would have to reach).
    """
    ramp = SWING_RAMP
    speed = 1.0 / (1.0 - ramp)  # the held speed; each ramp covers half its length at it

    def ramped(x: np.ndarray) -> np.ndarray:  # integral of smoothstep over [0, x]
        return x ** 3 - 0.5 * x ** 4

    rising = speed * ramp * ramped(np.clip(progress / ramp, 0.0, 1.0))
    held = speed * np.clip(progress - ramp, 0.0, 1.0 - 2.0 * ramp)
    falling = speed * ramp * (0.5 - ramped(np.clip((1.0 - progress) / ramp, 0.0, 1.0)))
    return rising + held + np.where(progress > 1.0 - ramp, falling, 0.0)


def lift_arc(progress: np.ndarray) -> np.ndarray:
    """0 -> 1 -> 0 over the swing, peaking at SWING_PEAK: sin(pi * s) of a skewed progress s.
    Steep and straight at both ends: a hoof leaves and meets the ground vertically (its forward
    motion eases in and out), not by sliding low."""
    # s = p (1 + b (1 - p)) has s(SWING_PEAK) = 1/2 and a slope that stays positive.
    bend = (0.5 / SWING_PEAK - 1.0) / (1.0 - SWING_PEAK)
    return np.sin(np.pi * progress * (1.0 + bend * (1.0 - progress)))


def swing_bump(progress: np.ndarray) -> np.ndarray:
    """0 -> 1 -> 0 over the swing, peaking at SWING_PEAK, flat at both ends."""
    return lift_arc(progress) ** 2


def toe_targets(spec: GaitSpec, cycle: LegCycle, rest_toes: np.ndarray) -> np.ndarray:
    """World toe positions (F, L, 3) m: planted where they landed, a smooth arc between.

    rest_toes (L, 3): the toes' model-space rest positions. The body travels stride_length per
    stride toward +Z, so at a landing it has travelled stride_length * (stride_index + impact
    phase); the hoof lands half its stance sweep ahead of its rest place and stays there, so a
    planted hoof never moves in world space. A swing goes one stride length further.
    """
    stride_length = spec.stride_length
    impact = np.array([leg.impact_phase for leg in spec.legs])
    duty = np.array([leg.duty_factor for leg in spec.legs])
    lift = np.array([leg.lift for leg in spec.legs])
    landing = (stride_length * (cycle.stride_index + impact) + rest_toes[:, 2]
               + 0.5 * duty * stride_length)
    forward = landing + stride_length * swing_travel(cycle.swing_progress)
    height = lift * lift_arc(cycle.swing_progress)
    lateral = np.broadcast_to(rest_toes[:, 0], forward.shape)
    return np.stack([lateral, height, forward], axis=-1)


def hoof_pitch(spec: GaitSpec, cycle: LegCycle) -> np.ndarray:
    """Pastern and hoof pitch (F, L) rad: flat in stance, breaking over the toe before lift-off,
    flexed toe-back in swing, flat again at landing."""
    share = spec.breakover_share
    breaking = np.clip((cycle.stance_progress - (1.0 - share)) / max(share, 1e-9), 0.0, 1.0)
    stance = spec.breakover * _smoothstep(breaking)
    swing = (spec.breakover * (1.0 - ease(cycle.swing_progress))
             + spec.hoof_flex * swing_bump(cycle.swing_progress))
    return np.where(cycle.in_stance, stance, swing)


def carpus_flex(spec: GaitSpec, cycle: LegCycle, is_fore: np.ndarray) -> np.ndarray:
    """Fore knee flexion (F, L) rad: straight in stance, folded in swing; 0 for hind legs."""
    return np.where(is_fore, spec.carpus_flex * swing_bump(cycle.swing_progress), 0.0)


def coffin_flex(spec: GaitSpec, cycle: LegCycle) -> np.ndarray:
    """The hoof's own flexion on the pastern (F, L) rad: a third of the swing flexion."""
    return spec.hoof_flex / 3.0 * swing_bump(cycle.swing_progress)


def _smoothstep(x: np.ndarray) -> np.ndarray:
    return x * x * (3.0 - 2.0 * x)
