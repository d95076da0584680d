# Pace: the two legs of a side move together, (LH + LF) then (RH + RF); a running gait with two
# moments of suspension a stride. Figures from quadbake/reference/horse_gaits.yaml, gaits.pace, unless a comment says otherwise.
name: pace
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 1.8        # not in the reference
speed_m_s: 4.5                  # not in the reference; a 2.5 m stride
body:
  bounce_m: 0.03                # not in the reference: a running gait bounces like the trot
  bounce_phase: 0.2             # lowest at mid-stance of each lateral pair
  pitch_deg: 0.5
head:
  nod_deg: 2
  head_oscillation: 2           # symmetrical gait: two nods a stride
  nod_phase: 0.2
tail:
  carriage_deg: 8               # not in the reference: the tail carried higher as speed rises
  swing_deg: 4                  # not in the reference: the body rolls from side to side
  tail_swing: 1
spine:
  m_osc_deg: 2.0                # not in the reference: lateral couplets swing the trunk
leg_action:
  carpus_flex_deg: 80
  hoof_flex_deg: 70
legs:                           # lateral_phase 0.0; duty_factor 0.3-0.5 (no measured value found)
  hind_left:   {impact_phase: 0.0, impact_duration: 0.40, lift_m: 0.12}
  front_left:  {impact_phase: 0.0, impact_duration: 0.40, lift_m: 0.14}
  hind_right:  {impact_phase: 0.5, impact_duration: 0.40, lift_m: 0.12}
  front_right: {impact_phase: 0.5, impact_duration: 0.40, lift_m: 0.14}
