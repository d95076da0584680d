# Animated values: a walk that speeds up from slow to brisk over six seconds while the head comes
# up. Any number may be given as keys, {seconds: value}, eased between keys.
name: walk_speed_up
cycle: 1
stride_frequency_hz: {0: 0.85, 6: 0.95}   # the walk's stride_hz range, 0.85-0.95
speed_m_s: {0: 1.3, 6: 1.7}               # within the walk's speed range, 1.4-1.8, and slower
body:
  height_m: {0: -0.015, 6: -0.03}         # the trunk lowers a little as the stride lengthens
head:
  head_high_deg: {0: 0, 3: 0, 6: 8}
  nod_deg: 5
  head_oscillation: 2
tail:
  swing_deg: 3
legs:
  hind_left:   {impact_phase: 0.00, impact_duration: {0: 0.66, 6: 0.60}, lift_m: 0.08}
  front_left:  {impact_phase: 0.25, impact_duration: {0: 0.66, 6: 0.60}, lift_m: 0.10}
  hind_right:  {impact_phase: 0.50, impact_duration: {0: 0.66, 6: 0.60}, lift_m: 0.08}
  front_right: {impact_phase: 0.75, impact_duration: {0: 0.66, 6: 0.60}, lift_m: 0.10}
