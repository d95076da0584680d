# Dog pace: two-beat lateral couplets, (LH + LF) then (RH + RF): puppies, tired or heavy dogs and
# dogs on treadmills pace. Figures from quadbake/reference/species_gaits.yaml,
# species.dog.gaits.pace, unless a comment says otherwise.
name: pace
skeleton: dog
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 2.4        # not in the reference: between the trot's 2.6 and its slower strides
speed_m_s: 1.8                  # German Shepherds paced at 2.36 m/s on a treadmill: a Labrador's
                                # shorter leg paces slower, below its trot. A 0.75 m stride
body:
  bounce_m: 0.01                # not in the reference
  bounce_phase: 0.2
head:
  nod_deg: 2
  head_oscillation: 2
  nod_phase: 0.2
tail:
  swing_deg: 5
  tail_swing: 1
spine:
  m_osc_deg: 1.5                # not in the reference: the pace rolls the trunk side to side
leg_action:
  carpus_flex_deg: 85           # not in the reference
  hoof_flex_deg: 60             # not in the reference (U): the digits curl in swing, 12 deg or
                                # more below their standing angle at mid-swing
  hind_hoof_flex_deg: 35
legs:                           # lateral phase 0 (-0.08..0.08); duty factor 0.44 (the trot's, by
  hind_left:   {impact_phase: 0.0, impact_duration: 0.44, lift_m: 0.04}   # similarity; U)
  front_left:  {impact_phase: 0.0, impact_duration: 0.44, lift_m: 0.05}
  hind_right:  {impact_phase: 0.5, impact_duration: 0.44, lift_m: 0.04}
  front_right: {impact_phase: 0.5, impact_duration: 0.44, lift_m: 0.05}
