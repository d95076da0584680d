# Fox trot (Missouri Fox Trotter): lateral sequence in diagonal couplets, the fore hoof landing a
# little before its diagonal hind: "walking in front, trotting behind". Figures from quadbake/reference/horse_gaits.yaml,
# gaits.fox_trot (Nicodemus & Slater 2010), unless a comment says otherwise.
name: fox_trot
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 1.64       # stride_hz 1.59-1.69
speed_m_s: 3.17                 # speed_m_s 3.17
body:
  height_m: -0.03              # not in the reference: the fore stance is long (0.54 of a 1.9 m stride); level, the
                                # shoulder opened to 152 deg, past the 145 it reaches (equine anatomy texts)
  bounce_m: 0.015               # not in the reference
  bounce_phase: 0.1
  pitch_deg: 0.8
head:
  nod_deg: 5                    # not in the reference: the breed nods with the hind feet
  head_oscillation: 2           # head_nods_per_stride 2
  nod_phase: 0.0
tail:
  swing_deg: 3
spine:
  m_osc_deg: 1.0
legs:                           # lateral_phase 0.35-0.40: 0.375; duty_factor 0.54, fore and hind
  hind_left:   {impact_phase: 0.000, impact_duration: 0.54, lift_m: 0.09}
  front_left:  {impact_phase: 0.375, impact_duration: 0.54, lift_m: 0.11}
  hind_right:  {impact_phase: 0.500, impact_duration: 0.54, lift_m: 0.09}
  front_right: {impact_phase: 0.875, impact_duration: 0.54, lift_m: 0.11}
