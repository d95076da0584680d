# Dog walk: four-beat lateral sequence LH, LF, RH, RF, no suspension.
# Figures from quadbake/reference/species_gaits.yaml, species.dog.gaits.walk, unless a comment
# says otherwise; lengths for the dog template (hip 0.46 m).
name: walk
skeleton: dog
cycle: 1                        # phases and durations below are stride fractions
stride_frequency_hz: 1.5        # Alexander 1976 predicts 1.27-1.60 (bench 1.1-1.8; C)
speed_m_s: 0.9                  # 0.78-0.96 Labradors on a treadmill, 0.9-1.1 walking dogs (Kano
                                # et al. 2016): a 0.60 m stride (predicted 0.58-0.80), Froude 0.18
body:
  height_m: -0.008              # not in the reference: the stance's reach
  bounce_m: 0.006               # not in the reference: the horse walk's 12 mm scaled by hip height
  bounce_phase: 0.1
  pitch_deg: 1.5                # not in the reference
head:
  nod_deg: 3
  head_oscillation: 2           # two head minima a stride (inferred, C)
  nod_phase: 0.05
tail:
  carriage_deg: -10             # not in the reference: a Labrador's tail carried level
  swing_deg: 8                  # not in the reference: the tail wags with the stride
  tail_swing: 1
  wave_lag: 0.05
leg_action:
  carpus_flex_deg: 60           # not in the reference (no dog joint angles): the wrist folds in swing
  hoof_flex_deg: 50             # not in the reference (U): the digits curl in swing. The
                                # range of the fore paw over a stride is held to the closest
                                # published one, the horse's walk fore fetlock: 45 +- 8 deg
                                # (Nicodemus & Holt 2006, A)
  hind_hoof_flex_deg: 25
spine:
  m_osc_deg: 2.0                # not in the reference: a dog's trunk swings side to side at the walk
  wave_lag: 0.02
# Hoof lifts are not in the reference: the hind's 3 cm is what keeps its stifle's last step into
# a landing from jumping at 30 fps (at 3.5 cm: 10.7 mm in a frame, 1.4 and 2.6 either side).
legs:                           # lateral phase 0.19 (0.12-0.27, from a diagonal phase of 0.31); duty
  hind_left:   {impact_phase: 0.00, impact_duration: 0.65, lift_m: 0.03}   # factor 0.65 (0.55-0.75;
  front_left:  {impact_phase: 0.19, impact_duration: 0.65, lift_m: 0.04}    # allometric 0.66, C)
  hind_right:  {impact_phase: 0.50, impact_duration: 0.65, lift_m: 0.03}
  front_right: {impact_phase: 0.69, impact_duration: 0.65, lift_m: 0.04}
