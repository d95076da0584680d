# Dog trot: two-beat diagonal gait, (LH + RF) then (RH + LF), with two short suspensions.
# Figures from quadbake/reference/species_gaits.yaml, species.dog.gaits.trot and the worked example
# of scaling_laws.froude_rescaling_rule (the horse's trot carried to a 0.46-0.50 m leg by dynamic
# similarity), unless a comment says otherwise.
name: trot
skeleton: dog
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 2.6        # 2.57-2.68 at Froude 0.75 (worked example; bench 1.6-2.9)
speed_m_s: 1.9                  # 1.84-1.92 at Froude 0.75; dogs trot at 1.0-2.9 m/s, most often
                                # 1.5-2.6: a 0.73 m stride (0.69-0.74), relative stride 1.59
body:
  bounce_m: 0.012               # not in the reference: the horse trot's 36 mm scaled by hip height
  bounce_phase: 0.2             # lowest at mid-stance of each diagonal pair
  pitch_deg: 1.0
head:
  nod_deg: 3
  head_oscillation: 2           # two lowest and two highest head positions a stride (Rhodin et
  nod_phase: 0.2                # al. 2017)
tail:
  carriage_deg: 0               # not in the reference
  swing_deg: 6
  tail_swing: 1
spine:
  m_osc_deg: 1.0
leg_action:
  carpus_flex_deg: 90           # not in the reference (no dog joint angles): the wrist folds in swing
  hoof_flex_deg: 60             # not in the reference (U): the digits curl in swing, 12 deg or
                                # more below their standing angle at mid-swing
  hind_hoof_flex_deg: 35
legs:                           # lateral phase 0.5 (0.45-0.50 from a diagonal phase of 0.02 +/- 0.03);
  hind_left:   {impact_phase: 0.0, impact_duration: 0.44, lift_m: 0.05}   # duty factor 0.44 at
  front_right: {impact_phase: 0.0, impact_duration: 0.44, lift_m: 0.055}  # Froude 0.75 (worked
  hind_right:  {impact_phase: 0.5, impact_duration: 0.44, lift_m: 0.05}   # example; bench 0.30-0.50)
  front_left:  {impact_phase: 0.5, impact_duration: 0.44, lift_m: 0.055}
