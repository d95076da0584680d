# A sequence with a turn: the horse walks on, turns left through 90 degrees (30 deg/s for 3 s,
# on a 2.9 m radius at its 1.5 m/s), walks straight again and picks up a trot. Each part's
# turn_deg_s (and slope_deg) sets that part's own; it changes over its blend as the rest does.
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
