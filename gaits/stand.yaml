# Standing: all four hooves down, the horse breathing and shifting its head. Its "stride" is a
# breath (about 15 a minute at rest), which the trunk, head and tail follow, so a sequence can
# start or stop here and blend to or from a gait. Impact duration = cycle: no hoof ever lifts.
name: stand
cycle: 1
stride_frequency_hz: 0.25       # one breath every 4 s
speed_m_s: 0
body:
  bounce_m: 0.004               # the chest rising with each breath
  bounces_per_stride: 1
  pitch_deg: 0.2
  pitches_per_stride: 1
head:
  head_high_deg: -4             # a resting head carriage
  nod_deg: 3
  head_oscillation: 1
tail:
  swing_deg: 3
  tail_swing: 1
spine:
  m_osc_deg: 0.3
legs:                           # the walk's phases, so that a walk blends to a stand and back
  hind_left:   {impact_phase: 0.00, impact_duration: 1}
  front_left:  {impact_phase: 0.25, impact_duration: 1}
  hind_right:  {impact_phase: 0.50, impact_duration: 1}
  front_right: {impact_phase: 0.75, impact_duration: 1}
