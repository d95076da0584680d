# A sequence that starts and stops: the horse stands, walks off, walks on, and halts. Hooves
# are lifted and set down as the walk begins and ends, never slid: a hoof moves only while it
# swings, and lifts before the body outruns it. 9 s long.
name: stand_walk_stand
sequence:
  - gait: stand
    seconds: 2
  - gait: walk
    seconds: 4
    blend: 1.0
  - gait: stand
    seconds: 3
    blend: 1.0
