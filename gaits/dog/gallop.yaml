# Dog rotary gallop: four beats, RH, LH, LF, RF (the leading hind, left, and the leading fore,
# right, on opposite sides), then one gathered suspension after the fores lift. The back flexes
# and extends once a stride. Figures from quadbake/reference/species_gaits.yaml,
# species.dog.gaits.gallop_rotary, unless a comment says otherwise.
name: gallop
skeleton: dog
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 3.0        # Alexander 1976 predicts 2.44-3.73 at 4-10 m/s (bench 2.3-3.9); the
                                # trot-gallop frequency of a 30 kg dog, 2.78 Hz (Heglund 1974, U)
speed_m_s: 5.0                  # dogs gallop up to 10 m/s (Maes et al. 2008); a 24 kg dog's model
                                # gallop is 4.0 m/s (JEB 205:959): a 1.67 m stride
body:
  height_m: -0.04               # not in the reference: a galloping dog stretches low
  bounce_m: 0.012
  bounces_per_stride: 1
  bounce_phase: 0.3
  pitch_deg: 4                  # not in the reference
  pitches_per_stride: 1
  pitch_phase: 0.5
head:
  head_high_deg: -15            # not in the reference: head and neck stretched forward
  nod_deg: 5
  head_oscillation: 1
  nod_phase: 0.4
tail:
  carriage_deg: 10
  swing_deg: 3
  tail_swing: 1
spine:
  m_osc_deg: 0.8
  flex_deg: 2                   # not in the reference (no amplitude found): sagittal flexion of the
  flexes_per_stride: 1          # back lengthens the stride at speed (Maes et al. 2008)
  flex_phase: 0.85              # rounded in the gathered suspension
leg_action:
  carpus_flex_deg: 95
  carpus_yield_deg: 12          # not in the reference: the carpus gives under load at mid-stance
  hoof_flex_deg: 90             # not in the reference (U): the digits curl in swing, 12 deg or
                                # more below their standing angle at mid-swing
  hind_hoof_flex_deg: 45
legs:                           # duty factor 0.25 (bench 0.18-0.45, falling with speed; U)
  hind_right:  {impact_phase: 0.00, impact_duration: 0.25, lift_m: 0.05}   # trailing hind
  hind_left:   {impact_phase: 0.12, impact_duration: 0.25, lift_m: 0.05}   # leading hind
  front_left:  {impact_phase: 0.35, impact_duration: 0.25, lift_m: 0.05}   # trailing fore,
  front_right: {impact_phase: 0.47, impact_duration: 0.25, lift_m: 0.05}   # before the leading
                                # hind lifts; the fores lift at 0.60 and 0.72, then the flight
