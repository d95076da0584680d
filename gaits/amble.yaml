# The paper's amble (Bhatti et al., §VI and fig. 8), verbatim: motion frequency 4, impact duration
# 3 for every leg, impact phases FR 1, FL 5, BR 7, BL 3, in eighths of a stride. A lateral-sequence
# singlefoot (LH, LF, RH, RF), duty factor 3/8, lateral phase 0.25
# (quadbake/reference/horse_gaits.yaml: gaits.amble).
name: amble
cycle: 8                        # phases and durations below are in eighths of a stride
paper_motion_frequency: 4       # the paper's M_freq, rad/s of its expressions' argument:
                                # 4 / (2 pi) = 0.637 strides per second
speed_m_s: 1.1                  # not given by the paper; a 1.73 m stride at that frequency
body:
  bounce_m: 0.015
  bounce_phase: 1               # lowest while a fore hoof is newly down
  pitch_deg: 1.0
head:
  nod_deg: 4
  head_oscillation: 2           # two nods a stride, as in every symmetrical gait
tail:
  swing_deg: 3
  tail_swing: 1
  wave_lag: 0.25
spine:
  m_osc_deg: 1.5
  c_error: 1
  wave_lag: 0.1
legs:                           # L_ip (impact_phase) and L_dp (impact_duration) per leg
  front_right: {impact_phase: 1, impact_duration: 3, lift_m: 0.10}
  front_left:  {impact_phase: 5, impact_duration: 3, lift_m: 0.10}
  hind_right:  {impact_phase: 7, impact_duration: 3, lift_m: 0.08}
  hind_left:   {impact_phase: 3, impact_duration: 3, lift_m: 0.08}
