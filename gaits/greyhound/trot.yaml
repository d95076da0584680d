# Greyhound trot: two-beat diagonal gait. Greyhounds trot as Labradors do after size
# normalisation (Bertram et al. 2000, in quadbake/reference/species_gaits.yaml, species.greyhound.gaits.trot),
# so this is the dog's trot (gaits/dog/trot.yaml) carried to the greyhound's 0.575 m hip by
# dynamic similarity (scaling_laws.froude_rescaling_rule: speeds x sqrt(0.575 / 0.46) = x 1.118,
# frequencies / 1.118, lengths x 1.25; duty factor and lateral phase unchanged).
name: trot
skeleton: greyhound
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 2.33       # the dog's 2.6 / 1.118
speed_m_s: 2.12                 # the dog's 1.9 x 1.118: a 0.91 m stride, Froude 0.80
body:
  bounce_m: 0.015
  bounce_phase: 0.2
  pitch_deg: 1.0
head:
  nod_deg: 3
  head_oscillation: 2
  nod_phase: 0.2
tail:
  carriage_deg: -20             # not in the reference: a greyhound carries its tail low
  swing_deg: 6
  tail_swing: 1
spine:
  m_osc_deg: 1.0
leg_action:
  carpus_flex_deg: 90
  hoof_flex_deg: 60             # not in the reference (U): the digits curl in swing, 12 deg or
                                # more below their standing angle at mid-swing
  hind_hoof_flex_deg: 35
legs:                           # the dog's: lateral phase 0.5, duty factor 0.44
  hind_left:   {impact_phase: 0.0, impact_duration: 0.44, lift_m: 0.062}
  front_right: {impact_phase: 0.0, impact_duration: 0.44, lift_m: 0.069}
  hind_right:  {impact_phase: 0.5, impact_duration: 0.44, lift_m: 0.062}
  front_left:  {impact_phase: 0.5, impact_duration: 0.44, lift_m: 0.069}
