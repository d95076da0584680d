# A sequence with a turn and a slope: the horse walks on, turns left through 90 degrees (30
# deg/s for 3 s, on a 2.9 m radius at its 1.5 m/s), walks straight again and trots up a
# 6 degree slope. Each part's turn_deg_s and slope_deg set that part's own; they change over
# its blend as the rest does (the ground bending to the slope as the trot takes over).
name: walk_turn_trot
sequence:
  - gait: walk
    seconds: 2
  - gait: walk
    seconds: 3
    blend: 0.5
    turn_deg_s: 30
  - gait: walk
    seconds: 2
    blend: 0.5
  - gait: trot
    seconds: 3
    blend: 1.0
    slope_deg: 6
