# Rack: a fast singlefoot, the same timing family as the tolt: lateral sequence, even four beats.
# Figures from quadbake/reference/horse_gaits.yaml, gaits.rack, unless a comment says otherwise.
name: rack
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 2.2        # not in the reference; a quick singlefoot
speed_m_s: 4.0                  # not in the reference; in the tolt's range (2.9-4.7, Zips et al. 2001)
body:
  height_m: -0.03               # not in the reference: hollow back, low croup
  bounce_m: 0.006               # not in the reference: little trunk motion
  pitch_deg: 0.5
head:
  head_high_deg: 10             # not in the reference: high head carriage
  nod_deg: 2
  head_oscillation: 2           # symmetrical gait: two nods a stride
tail:
  swing_deg: 2
spine:
  m_osc_deg: 0.8
leg_action:
  carpus_flex_deg: 95           # not in the reference: high fore action
legs:                           # lateral_phase 0.25; duty_factor 0.30-0.50
  hind_left:   {impact_phase: 0.00, impact_duration: 0.36, lift_m: 0.10}
  front_left:  {impact_phase: 0.25, impact_duration: 0.36, lift_m: 0.16}
  hind_right:  {impact_phase: 0.50, impact_duration: 0.36, lift_m: 0.10}
  front_right: {impact_phase: 0.75, impact_duration: 0.36, lift_m: 0.16}
