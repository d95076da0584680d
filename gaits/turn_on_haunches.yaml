# A turn on the haunches: the horse stands and turns about its hindquarters at the walk's rhythm
# and footfalls, the forehand stepping round the inside hind, which steps almost in place; each
# hoof is lifted and set down, none pivoting. 35 deg/s turns a half pirouette (180 deg) in 5 s,
# some five strides. `--turn -35` turns it to the right; turn_pivot 0.5 about its middle, 1 on
# the forehand. Timing from the walk (gaits/walk.yaml, quadbake/reference/horse_gaits.yaml);
# the reference has no figures for turns on the spot: the walk's lift, a little lower.
name: turn_on_haunches
cycle: 1
stride_frequency_hz: 0.9        # the walk's: reference stride_hz 0.85-0.95 (Nicodemus & Slater 2010)
speed_m_s: 0                    # it stands: the turn is the only motion
turn_deg_s: 35                  # + to the left
turn_pivot: 0                   # between the hind hooves
body:
  height_m: -0.05              # not in the reference: the legs bend a little, as they reach sideways
  bounce_m: 0.008
  bounce_phase: 0.1
  pitch_deg: 1.0
head:
  nod_deg: 2
  head_oscillation: 2
  nod_phase: 0.05
tail:
  swing_deg: 3
  tail_swing: 1
  wave_lag: 0.03
leg_action:
  carpus_flex_deg: 50
  hoof_flex_deg: 40
  hind_hoof_flex_deg: 20
legs:                           # the walk's lateral sequence and duty factor 0.63 (0.60-0.70)
  hind_left:   {impact_phase: 0.00, impact_duration: 0.63, lift_m: 0.06}
  front_left:  {impact_phase: 0.25, impact_duration: 0.63, lift_m: 0.08}
  hind_right:  {impact_phase: 0.50, impact_duration: 0.63, lift_m: 0.06}
  front_right: {impact_phase: 0.75, impact_duration: 0.63, lift_m: 0.08}
