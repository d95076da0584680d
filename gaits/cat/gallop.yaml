# Cat gallop, rotary: four beats, RH, LH, LF, RF (the leading hind, left, and the leading fore,
# right, on opposite sides), then one gathered suspension. The reference has no cat gallop
# timing (species.cat.gaits.gallop: U), so this is the dog's rotary gallop (gaits/dog/gallop.yaml)
# carried to a 4 kg cat by the scaling laws of quadbake/reference/species_gaits.yaml.
name: gallop
skeleton: cat
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 3.6        # the trot-gallop stride frequency of a 4 kg cat, 3.69 Hz
                                # (Heglund, Taylor & McMahon 1974; formula U, within +/-20 %)
speed_m_s: 3.3                  # the dog's 5.0 m/s x (4 / 30)^0.2: equivalent speeds go as mass^0.2
                                # (Heglund & Taylor 1988): a 0.92 m stride
body:
  height_m: -0.023              # not in the reference: the dog's lowering, scaled by hip height
  bounce_m: 0.006
  bounces_per_stride: 1
  bounce_phase: 0.3
  pitch_deg: 4
  pitches_per_stride: 1
  pitch_phase: 0.5
head:
  head_high_deg: -10
  nod_deg: 4
  head_oscillation: 1
  nod_phase: 0.4
tail:
  carriage_deg: 15
  swing_deg: 3
  tail_swing: 1
spine:
  m_osc_deg: 0.8
  flex_deg: 2                   # as the dog's (no amplitude found, U)
  flexes_per_stride: 1
  flex_phase: 0.85
leg_action:
  carpus_flex_deg: 95
  carpus_yield_deg: 12          # not in the reference: the carpus gives under load at mid-stance
  hoof_flex_deg: 90             # not in the reference (U): the digits curl in swing, 12 deg or
                                # more below their standing angle at mid-swing
  hind_hoof_flex_deg: 45
legs:                           # duty factor 0.25, the dog's (U)
  hind_right:  {impact_phase: 0.00, impact_duration: 0.25, lift_m: 0.03}   # trailing hind
  hind_left:   {impact_phase: 0.12, impact_duration: 0.25, lift_m: 0.03}   # leading hind
  front_left:  {impact_phase: 0.35, impact_duration: 0.25, lift_m: 0.03}   # trailing fore
  front_right: {impact_phase: 0.47, impact_duration: 0.25, lift_m: 0.03}   # leading fore
