# A sequence: the horse walks, picks up a trot, then strikes off into the canter. Each gait is a
# preset name (or a spec file beside this one); `blend` is the seconds spent changing from the
# gait before, with stride frequency, speed, phases, durations and every amplitude changing
# smoothly. One continuous clip, 12 s long.
name: walk_trot_canter
sequence:
  - gait: walk
    seconds: 4
  - gait: trot
    seconds: 4
    blend: 1.0
  - gait: canter
    seconds: 4
    blend: 1.0
