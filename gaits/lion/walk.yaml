# Lion walk: felids keep the cat's crouched walking posture at every size, lion and tiger
# included (Day & Jayne 2007), so this is the cat's walk (gaits/cat/walk.yaml) carried to the
# lioness's 0.94 m hip by dynamic similarity (quadbake/reference/species_gaits.yaml,
# big_cats_other.lion.walk and scaling_laws.froude_rescaling_rule: speeds x sqrt(0.936 / 0.26) =
# x 1.90, frequencies / 1.90, lengths x 3.6; duty factor and lateral phase unchanged).
name: walk
skeleton: lion
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 1.0        # the cat's 1.9 / 1.90
speed_m_s: 1.23                 # the cat's 0.65 x 1.90: a 1.23 m stride, Froude 0.17
body:
  height_m: -0.018              # the cat walk's lowering, scaled
  bounce_m: 0.011
  bounce_phase: 0.1
  pitch_deg: 1.0
head:
  head_high_deg: -10            # not in the reference: a walking lion carries its head low
  nod_deg: 2
  head_oscillation: 2
  nod_phase: 0.05
tail:
  carriage_deg: -15             # not in the reference: the tail hangs, its tuft swinging
  swing_deg: 5
  tail_swing: 1
  wave_lag: 0.08
leg_action:
  hock_drive_deg: 3             # as the cat's walk: felid posture kept across sizes (Day and
                                # Jayne 2007, species_bodies.yaml felids)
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
  hind_left:   {impact_phase: 0.00, impact_duration: 0.62, lift_m: 0.072}
  front_left:  {impact_phase: 0.30, impact_duration: 0.62, lift_m: 0.09}
  hind_right:  {impact_phase: 0.50, impact_duration: 0.62, lift_m: 0.072}
  front_right: {impact_phase: 0.80, impact_duration: 0.62, lift_m: 0.09}
