# Running walk (Tennessee Walking Horse): a fast, gliding lateral four-beat walk with a long
# overstride and a nodding head. Figures from quadbake/reference/horse_gaits.yaml, gaits.running_walk (Nicodemus, Holt & Swartz
# 2002), unless a comment says otherwise.
name: running_walk
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 1.6        # not in the reference; a 1.9 m stride at the speed below
speed_m_s: 3.0                  # speed_m_s 2.66-3.80
body:
  bounce_m: 0.01                # not in the reference: a smooth, gliding trunk
  bounce_phase: 0.1
  pitch_deg: 0.8
head:
  nod_deg: 6                    # not in the reference: the breed's marked head nod
  head_oscillation: 2           # head_nods_per_stride 2
  nod_phase: 0.05
tail:
  swing_deg: 3
spine:
  m_osc_deg: 1.2
legs:                           # lateral_phase 0.12-0.22: 0.17; duty_factor hind 0.56-0.58, fore 0.48-0.51
  hind_left:   {impact_phase: 0.00, impact_duration: 0.57, lift_m: 0.08}
  front_left:  {impact_phase: 0.17, impact_duration: 0.50, lift_m: 0.12}
  hind_right:  {impact_phase: 0.50, impact_duration: 0.57, lift_m: 0.08}
  front_right: {impact_phase: 0.67, impact_duration: 0.50, lift_m: 0.12}
