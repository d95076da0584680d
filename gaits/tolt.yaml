# Tolt (Icelandic horse): an even four-beat lateral gait, one and two hooves down in turn, never
# all four off the ground. Figures from quadbake/reference/horse_gaits.yaml, gaits.tolt, unless a comment says otherwise.
name: tolt
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 2.0        # not in the reference; sets a 1.75 m stride at the speed below
speed_m_s: 3.5                  # speed_m_s 2.9-4.7 (Zips et al. 2001)
body:
  height_m: -0.02               # not in the reference: the tolt is ridden with the back lowered
  bounce_m: 0.008               # not in the reference: the tolt is known for its smooth trunk
  bounce_phase: 0.1
  pitch_deg: 0.5
head:
  head_high_deg: 8              # not in the reference: tolt is ridden with a high head carriage
  nod_deg: 2
  head_oscillation: 2           # symmetrical gait: two nods a stride (as walk, trot)
tail:
  swing_deg: 2
spine:
  m_osc_deg: 1.0
leg_action:
  carpus_flex_deg: 90           # not in the reference: high fore action
legs:                           # lateral_phase 0.25 (even four-beat timing); duty_factor 0.30-0.50
  hind_left:   {impact_phase: 0.00, impact_duration: 0.40, lift_m: 0.10}
  front_left:  {impact_phase: 0.25, impact_duration: 0.40, lift_m: 0.14}
  hind_right:  {impact_phase: 0.50, impact_duration: 0.40, lift_m: 0.10}
  front_right: {impact_phase: 0.75, impact_duration: 0.40, lift_m: 0.14}
