# A sequence on changing ground: the horse walks on the level, up an 8 degree slope (the ground
# bends to it over the blend), and trots down one of 6 degrees. speed_m_s is along the ground.
name: walk_uphill_trot
sequence:
  - gait: walk
    seconds: 2
  - gait: walk
    seconds: 3
    blend: 1.0
    slope_deg: 8
  - gait: trot
    seconds: 3
    blend: 1.0
    slope_deg: -6
