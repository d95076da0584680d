# Cheetah walk: felids keep their crouched walking posture at every size (Day & Jayne 2007), so
# this is the cat's walk (gaits/cat/walk.yaml) carried to the cheetah's 0.78 m hip by dynamic
# similarity (quadbake/reference/species_gaits.yaml, species.cheetah.gaits.walk and
# scaling_laws.froude_rescaling_rule: speeds x sqrt(0.78 / 0.26) = x 1.73, frequencies / 1.73,
# lengths x 3; duty factor and lateral phase unchanged).
name: walk
skeleton: cheetah
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 1.1        # the cat's 1.9 / 1.73
speed_m_s: 1.13                 # the cat's 0.65 x 1.73: a 1.03 m stride, Froude 0.17
body:
  height_m: -0.01               # not in the reference: the dog walk's lowering, scaled, for reach
  bounce_m: 0.009
  bounce_phase: 0.1
  pitch_deg: 1.0
head:
  head_high_deg: -10            # not in the reference: a cheetah walks with its head low
  nod_deg: 2
  head_oscillation: 2
  nod_phase: 0.05
tail:
  carriage_deg: -10             # not in the reference: the long tail hangs and curls up at its end
  swing_deg: 4
  tail_swing: 1
  wave_lag: 0.08
leg_action:
  carpus_flex_deg: 60
  hoof_flex_deg: 50             # not in the reference (U): the digits curl in swing. The
                                # range of the fore paw over a stride is held to the closest
                                # published one, the horse's walk fore fetlock: 45 +- 8 deg
                                # (Nicodemus & Holt 2006, A)
  hind_hoof_flex_deg: 25
spine:
  m_osc_deg: 1.5
  wave_lag: 0.02
legs:                           # the cat's: lateral phase 0.30, duty factor 0.62
  hind_left:   {impact_phase: 0.00, impact_duration: 0.62, lift_m: 0.06}
  front_left:  {impact_phase: 0.30, impact_duration: 0.62, lift_m: 0.075}
  hind_right:  {impact_phase: 0.50, impact_duration: 0.62, lift_m: 0.06}
  front_right: {impact_phase: 0.80, impact_duration: 0.62, lift_m: 0.075}
