# Cat trot: two-beat diagonal gait, (LH + RF) then (RH + LF). Figures from
# quadbake/reference/species_gaits.yaml, species.cat.gaits.trot (derived by the scaling laws:
# no measured cat trot was found), unless a comment says otherwise.
name: trot
skeleton: cat
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 2.7        # Alexander 1976 predicts 2.36-2.91 (bench 2.2-3.3; C)
speed_m_s: 1.3                  # 1.06-1.57 m/s at Froude 0.5-1.0 (C): a 0.48 m stride, Froude 0.66
body:
  bounce_m: 0.005               # not in the reference
  bounce_phase: 0.2
  pitch_deg: 1.0
head:
  nod_deg: 2
  head_oscillation: 2
  nod_phase: 0.2
tail:
  carriage_deg: 10
  swing_deg: 4
  tail_swing: 1
spine:
  m_osc_deg: 1.0
leg_action:
  carpus_flex_deg: 85           # not in the reference
  hoof_flex_deg: 60             # not in the reference (U): the digits curl in swing, 12 deg or
                                # more below their standing angle at mid-swing
  hind_hoof_flex_deg: 35
legs:                           # lateral phase 0.5 (bench 0.42-0.55); duty factor 0.42 (bench 0.30-0.50)
  hind_left:   {impact_phase: 0.0, impact_duration: 0.42, lift_m: 0.025}
  front_right: {impact_phase: 0.0, impact_duration: 0.42, lift_m: 0.03}
  hind_right:  {impact_phase: 0.5, impact_duration: 0.42, lift_m: 0.025}
  front_left:  {impact_phase: 0.5, impact_duration: 0.42, lift_m: 0.03}
