# Cat walk: four-beat lateral sequence LH, LF, RH, RF, diagonal couplets overground, the body
# kept low. Figures from quadbake/reference/species_gaits.yaml, species.cat.gaits.walk, unless a
# comment says otherwise; lengths for the cat template (hip 0.26 m).
name: walk
skeleton: cat
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 1.9        # Alexander 1976 predicts 1.78-2.14 (bench 1.5-2.4; C)
speed_m_s: 0.65                 # walkway trials 0.54-0.74 m/s (BMC Vet Res 9:129): a 0.34 m stride
                                # (predicted 0.29-0.37)
body:
  height_m: -0.005              # not in the reference: the fore legs' reach at landing
  bounce_m: 0.003               # not in the reference: the centre of mass kept low (Bishop et al. 2008)
  bounce_phase: 0.1
  pitch_deg: 1.0
head:
  head_high_deg: -8             # not in the reference (U): the stealthy walk carries the head low,
                                # near the back's line (Bishop et al. 2008: the body kept low)
  nod_deg: 2
  head_oscillation: 2           # (U)
  nod_phase: 0.05
tail:
  carriage_deg: 20              # not in the reference: a walking cat carries its tail up
  swing_deg: 6
  tail_swing: 1
  wave_lag: 0.08
leg_action:
  hock_drive_deg: 3             # the crouched walk's hip and tarsus peaks stay at the walk's
                                # extension (129-130, 130-133: species_bodies.yaml cat, D):
                                # 128.5 and 134.5 at 3; the 10 default takes them to 126, 140
  carpus_flex_deg: 60           # not in the reference (no cat fore limb angles)
  hoof_flex_deg: 50             # not in the reference (U): the digits curl in swing. The
                                # range of the fore paw over a stride is held to the closest
                                # published one, the horse's walk fore fetlock: 45 +- 8 deg
                                # (Nicodemus & Holt 2006, A)
  hind_hoof_flex_deg: 25
spine:
  m_osc_deg: 1.5
  wave_lag: 0.02
legs:                           # lateral phase 0.30 (bench 0.15-0.45: diagonal couplets overground);
  hind_left:   {impact_phase: 0.00, impact_duration: 0.62, lift_m: 0.02}    # duty factor 0.62
  front_left:  {impact_phase: 0.30, impact_duration: 0.62, lift_m: 0.025}   # (bench 0.55-0.75;
  hind_right:  {impact_phase: 0.50, impact_duration: 0.62, lift_m: 0.02}    # allometric 0.64, C)
  front_right: {impact_phase: 0.80, impact_duration: 0.62, lift_m: 0.025}
