# Dog canter, right lead: three beats, LH, (RH + LF), RF, then a suspension. Dogs rarely canter;
# the reference has its footfalls (species.dog.gaits.canter) and no timing, so the timing is the
# horse's canter (gaits/canter.yaml) carried to the dog's 0.46 m hip by dynamic similarity
# (scaling_laws.froude_rescaling_rule: speed x sqrt(0.46 / 1.32) = x 0.59, frequency / 0.59).
name: canter
skeleton: dog
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 3.0        # the horse's 1.8 / 0.59
speed_m_s: 3.2                  # the horse's 5.5 x 0.59: a 1.07 m stride
body:
  height_m: -0.018              # not in the reference: lowered for the stances' reach, as the
                                # horse's canter is; its 30 mm bounce scaled by hip height
  bounce_m: 0.01
  bounces_per_stride: 1
  bounce_phase: 0.2
  pitch_deg: 4                  # the rocking, forehand up as the hinds land, as the horse's
  pitches_per_stride: 1
  pitch_phase: 0.45
  pitch_pivot: 0.5
head:
  head_high_deg: -5
  nod_deg: 3
  head_oscillation: 1
  nod_phase: 0.7
tail:
  carriage_deg: 5
  swing_deg: 4
  tail_swing: 1
spine:
  m_osc_deg: 1.0
  flex_deg: 1.5                 # not in the reference: a dog's back flexes more than a horse's
  flexes_per_stride: 1
  flex_phase: 0.85
leg_action:
  carpus_flex_deg: 100
  hoof_flex_deg: 85             # not in the reference (U): the digits curl in swing, 12 deg or
                                # more below their standing angle at mid-swing
  hind_hoof_flex_deg: 40
legs:                           # sequence [LH, [RH, LF], RF]; duty factor 0.37 (the horse's 0.38) and phases,
                                # the horse's (U): a 13 % flight, inside the horse canter's 1-15 %
  hind_left:   {impact_phase: 0.00, impact_duration: 0.37, lift_m: 0.05}   # trailing hind
  hind_right:  {impact_phase: 0.25, impact_duration: 0.37, lift_m: 0.05}   # diagonal pair
  front_left:  {impact_phase: 0.25, impact_duration: 0.37, lift_m: 0.06}
  front_right: {impact_phase: 0.50, impact_duration: 0.37, lift_m: 0.06}   # leading fore
