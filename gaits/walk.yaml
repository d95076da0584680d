# Walk: four-beat lateral sequence (LH, LF, RH, RF), two and three hooves down in turn.
# Figures from quadbake/reference/horse_gaits.yaml, gaits.walk, unless a comment says otherwise.
name: walk
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 0.9        # reference stride_hz 0.85-0.95 (Nicodemus & Slater 2010)
speed_m_s: 1.5                  # reference 1.4-1.8 (Buchner et al. 1996: 1.6): a 1.65 m stride
body:
  bounce_m: 0.012
  bounce_phase: 0.1             # lowest soon after each hind landing, twice a stride
  pitch_deg: 1.0
head:
  nod_deg: 5
  head_oscillation: 2           # head_nods_per_stride: 2
  nod_phase: 0.05
tail:
  swing_deg: 3
  tail_swing: 1
  wave_lag: 0.03
spine:
  m_osc_deg: 1.5
  wave_lag: 0.02
legs:                           # lateral phase 0.25 ("close to 0.25"); duty factor 0.63 (0.60-0.70)
  hind_left:   {impact_phase: 0.00, impact_duration: 0.63, lift_m: 0.08}
  front_left:  {impact_phase: 0.25, impact_duration: 0.63, lift_m: 0.10}
  hind_right:  {impact_phase: 0.50, impact_duration: 0.63, lift_m: 0.08}
  front_right: {impact_phase: 0.75, impact_duration: 0.63, lift_m: 0.10}
