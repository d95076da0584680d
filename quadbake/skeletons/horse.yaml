# yaml-language-server: $schema=../schemas/skeleton.schema.json
# quadbake skeleton template: a light riding horse, withers about 1.6 m (paper §IV, fig. 1 and 5).
#
# Axes: +Y up, the horse faces and walks toward +Z, its left side is +X. Units: metres.
# Each joint: name, parent (listed before it), offset (its rest position in the parent's space),
# optional rest_rotation_deg [x, y, z] (none here: every joint's rest frame is the model frame),
# optional tip (where a leaf's bone ends: proxy mesh and BVH end site).
# The tags below name the chains the model drives; the legs run proximal to distal.
name: horse
joints:
  - {name: root, parent: null, offset: [0, 0, 0]}  # on the ground at the origin; carries root motion
  - {name: pelvis, parent: root, offset: [0, 1.42, -0.56]}  # sacrum / croup; the hind leg frame
  - {name: spine_1, parent: pelvis, offset: [0, 0.02, 0.2]}  # lumbar
  - {name: spine_2, parent: spine_1, offset: [0, 0, 0.22]}  # thoraco-lumbar
  - {name: spine_3, parent: spine_2, offset: [0, -0.01, 0.22]}  # thoracic
  - {name: spine_4, parent: spine_3, offset: [0, 0.01, 0.2]}  # thoracic
  - {name: chest, parent: spine_4, offset: [0, 0.01, 0.18]}  # withers and sternum: the front leg frame
  - {name: neck_1, parent: chest, offset: [0, 0.02, 0.2]}
  - {name: neck_2, parent: neck_1, offset: [0, 0.13, 0.16]}
  - {name: neck_3, parent: neck_2, offset: [0, 0.14, 0.14]}
  - {name: head, parent: neck_3, offset: [0, 0.13, 0.11], tip: [0, -0.3, 0.38]}  # poll; the tip is the muzzle
  - {name: tail_1, parent: pelvis, offset: [0, -0.02, -0.18]}  # dock
  - {name: tail_2, parent: tail_1, offset: [0, -0.07, -0.1]}
  - {name: tail_3, parent: tail_2, offset: [0, -0.1, -0.06]}
  - {name: tail_4, parent: tail_3, offset: [0, -0.12, -0.03]}
  - {name: tail_5, parent: tail_4, offset: [0, -0.13, -0.01], tip: [0, -0.16, -0.01]}
  - {name: front_scapula_l, parent: chest, offset: [0.12, 0.03, -0.1]}  # top of the shoulder blade
  - {name: front_humerus_l, parent: front_scapula_l, offset: [0.07, -0.38, 0.24]}  # point of shoulder
  - {name: front_radius_l, parent: front_humerus_l, offset: [0, -0.22, -0.2]}  # elbow
  - {name: front_carpus_l, parent: front_radius_l, offset: [0, -0.38, -0.02]}  # knee (carpus)
  - {name: front_cannon_l, parent: front_carpus_l, offset: [0, -0.07, 0]}
  - {name: front_pastern_l, parent: front_cannon_l, offset: [0, -0.26, 0]}  # fetlock
  - {name: front_hoof_l, parent: front_pastern_l, offset: [0, -0.17, 0.11], tip: [0, 0, -0.13]}  # toe, on the ground; the tip is the heel
  - {name: front_scapula_r, parent: chest, offset: [-0.12, 0.03, -0.1]}  # top of the shoulder blade
  - {name: front_humerus_r, parent: front_scapula_r, offset: [-0.07, -0.38, 0.24]}  # point of shoulder
  - {name: front_radius_r, parent: front_humerus_r, offset: [0, -0.22, -0.2]}  # elbow
  - {name: front_carpus_r, parent: front_radius_r, offset: [0, -0.38, -0.02]}  # knee (carpus)
  - {name: front_cannon_r, parent: front_carpus_r, offset: [0, -0.07, 0]}
  - {name: front_pastern_r, parent: front_cannon_r, offset: [0, -0.26, 0]}  # fetlock
  - {name: front_hoof_r, parent: front_pastern_r, offset: [0, -0.17, 0.11], tip: [0, 0, -0.13]}  # toe, on the ground; the tip is the heel
  - {name: hind_femur_l, parent: pelvis, offset: [0.2, -0.1, -0.08]}  # hip joint (greater trochanter)
  - {name: hind_tibia_l, parent: hind_femur_l, offset: [0, -0.31, 0.17]}  # stifle
  - {name: hind_hock_l, parent: hind_tibia_l, offset: [0, -0.443, -0.305]}  # hock (tarsus)
  - {name: hind_cannon_l, parent: hind_hock_l, offset: [0, -0.08, 0.008]}
  - {name: hind_pastern_l, parent: hind_cannon_l, offset: [0, -0.316, 0.053]}  # fetlock
  - {name: hind_hoof_l, parent: hind_pastern_l, offset: [0, -0.171, 0.103], tip: [0, 0, -0.12]}  # toe, on the ground; the tip is the heel
  - {name: hind_femur_r, parent: pelvis, offset: [-0.2, -0.1, -0.08]}  # hip joint (greater trochanter)
  - {name: hind_tibia_r, parent: hind_femur_r, offset: [0, -0.31, 0.17]}  # stifle
  - {name: hind_hock_r, parent: hind_tibia_r, offset: [0, -0.443, -0.305]}  # hock (tarsus)
  - {name: hind_cannon_r, parent: hind_hock_r, offset: [0, -0.08, 0.008]}
  - {name: hind_pastern_r, parent: hind_cannon_r, offset: [0, -0.316, 0.053]}  # fetlock
  - {name: hind_hoof_r, parent: hind_pastern_r, offset: [0, -0.171, 0.103], tip: [0, 0, -0.12]}  # toe, on the ground; the tip is the heel
body:
  pelvis: pelvis                                          # hind leg frame; bounce and pitch
  spine: [spine_1, spine_2, spine_3, spine_4, chest]      # travelling swing wave (eq. 1); the last is the front leg frame (sternum, eq. 4)
  neck: [neck_1, neck_2, neck_3]                          # nod (eq. 2), High and Head High
  head: head                                              # Head Pos
  tail: [tail_1, tail_2, tail_3, tail_4, tail_5]          # Tail Swing (eq. 2)
# The hind leg's proportions are fitted, with the hock's parallelogram (rig/kinematics.py) and
# its push-off (procedural.hock_extension), so that the walk's stances reach the published stance
# peaks (Nicodemus & Holt 2006: hip 111, stifle 157, tarsus 167, hind fetlock 216 deg; measured
# 117, 149, 164, 216): a shorter femur and a longer tibia than the leg had, the hip joint where it
# was. Standing, the leg is bent 117 deg at the stifle and 136 at the tarsus, the metatarsus
# 9 deg off vertical (its foot forward), the pastern 31 deg.
legs:
  front_left: [front_scapula_l, front_humerus_l, front_radius_l, front_carpus_l, front_cannon_l, front_pastern_l, front_hoof_l]
  front_right: [front_scapula_r, front_humerus_r, front_radius_r, front_carpus_r, front_cannon_r, front_pastern_r, front_hoof_r]
  hind_left: [hind_femur_l, hind_tibia_l, hind_hock_l, hind_cannon_l, hind_pastern_l, hind_hoof_l]
  hind_right: [hind_femur_r, hind_tibia_r, hind_hock_r, hind_cannon_r, hind_pastern_r, hind_hoof_r]

