# Bundled with quadbake: presets cite it, --speed follows its scaling laws, and the preset table and
# tests compare the baked gaits with it. Copied from the project's shared/reference/horse_gaits.yaml.
# Published horse gait measurements, for setting the presets in gaits/ and for the project's own
# realism tests. Each block names its source; "derived" means arithmetic on the cited numbers.
#
# Terms
#   stride          one full cycle of the left hind (LH) limb
#   duty_factor     stance time / stride time of one limb (hind unless said otherwise)
#   lateral_phase   Hildebrand's lateral advanced placement: the fraction of a stride by which a
#                   forefoot lands after the hind foot of the same side, in [0, 1).
#                   0 = pace (same-side pair together), 0.5 = trot (diagonal pair together),
#                   0 < x < 0.5 = lateral-sequence gait (LH, LF, RH, RF)
#   walking/running duty factor above 0.5 is a walking gait (never all feet off the ground),
#                   below 0.5 a running gait
#   froude          v^2 / (g * leg_length); animals of different size move alike at equal Froude number
#   legs            LH left hind, LF left fore, RH right hind, RF right fore

body:  # a light riding horse
  withers_height_m: [1.42, 1.63]          # Wikipedia "Horse", size section
  mass_kg: [380, 550]
  leg_length_m: [0.7, 1.4]                 # Griffin et al. 2004, J Exp Biol 207:4215 (90-720 kg horses)

gaits:
  walk:
    sequence: lateral                      # LH, LF, RH, RF; 4 beats; 2 and 3 feet down in turn
    lateral_phase: 0.25                    # "close to 0.25": Animals 2023 13(16):2557 (review of lateral gaits)
    duty_factor: [0.60, 0.70]              # 0.70 slow to 0.60 fast, same review
    speed_m_s: [1.4, 1.8]                  # same review; treadmill walk 1.6 (Buchner et al. 1996)
    stride_length_m: [1.6, 1.95]           # flat walk 1.95 (Nicodemus & Slater 2010)
    stride_hz: [0.85, 0.95]                # derived: 1 / 1.17 s stride (Nicodemus & Slater 2010)
    head_nods_per_stride: 2                # head and trunk bob twice a stride in symmetrical gaits
    walk_to_trot_froude: 0.35              # Griffin et al. 2004: transition at 1.6-2.3 m/s across sizes

  running_walk:                            # Tennessee Walking Horse
    sequence: lateral
    lateral_phase: [0.12, 0.22]            # 0.22 slow, 0.12 fast: Nicodemus, Holt & Swartz 2002, EVJ Suppl 34
    duty_factor: {hind: [0.56, 0.58], fore: [0.48, 0.51]}   # same paper
    speed_m_s: [2.66, 3.80]                # same paper
    head_nods_per_stride: 2

  fox_trot:                                # Missouri Fox Trotter: lateral sequence, diagonal couplets
    sequence: lateral
    lateral_phase: [0.35, 0.40]            # "Temporal characteristics of the fox trot"; Nicodemus & Slater 2010
    duty_factor: 0.54                      # fore and hind, same study
    speed_m_s: 3.17                        # Nicodemus & Slater 2010
    stride_hz: [1.59, 1.69]                # same
    head_nods_per_stride: 2                # nods with the hind feet (breed description)

  tolt:                                    # Icelandic horse: even four-beat, 1 and 2 feet down in turn
    sequence: lateral
    lateral_phase: 0.25                    # even four-beat timing
    duty_factor: [0.30, 0.50]              # derived: single-foot support needs duty factor below 0.5
    speed_m_s: [2.9, 4.7]                  # Zips et al. 2001, EVJ Suppl 33 (true tolt only in part of this range)

  rack:                                    # singlefoot: same timing family as the tolt
    sequence: lateral
    lateral_phase: 0.25
    duty_factor: [0.30, 0.50]

  amble:                                   # the source paper's amble: impact phases FR 1, FL 5, BR 7, BL 3 of 8,
    sequence: lateral                      # impact duration 3 of 8, motion frequency 4
    lateral_phase: 0.25                    # derived from the paper's phases
    duty_factor: 0.375                     # derived: 3 / 8

  trot:
    sequence: diagonal                     # (LH + RF), (RH + LF); 2 beats; 2 moments of suspension a stride
    lateral_phase: 0.5
    duty_factor: [0.39, 0.47]              # 0.47 / 0.44 / 0.39 at Froude 0.5 / 0.75 / 1.0: J Exp Biol 209:455 (2006)
    relative_stride_length: [1.43, 1.66]   # stride / leg length at Froude 0.5 to 1.0, same paper
    speed_m_s: [3.2, 4.9]                  # dressage collected 3.20 ... extended 4.93 (Clayton 1994)
    stride_hz: [1.28, 1.57]                # Groppi 2008 (4 m/s Arabians); extended trot about 1.7 (Wickler et al. 2002)
    trunk_vertical_mm: 73                  # body centre of mass moves 53 +- 6 mm (Buchner et al. 2000); trunk more
    head_nods_per_stride: 2                # two lows a stride in head, withers and pelvis (Buchner 1996)

  pace:
    sequence: lateral_couplets             # (LH + LF), (RH + RF); hind may land just before its fore when slow
    lateral_phase: 0.0
    duty_factor: [0.3, 0.5]                # no measured value found; running gait with suspension

  canter:                                  # three beats then one suspension; right lead:
    sequence: [LH, [RH, LF], RF]           # trailing hind, diagonal pair together, leading fore (FEI glossary)
    stride_hz: [1.6, 2.06]                 # 1.85 at 5 m/s (Wickler et al. 2002); 1.96-2.06 at 8 m/s (Groppi 2008)
    speed_m_s: [4.4, 7.5]                  # Wikipedia "Canter and gallop"
    head_nods_per_stride: 1

  gallop:                                  # transverse gallop, right lead: leading hind and fore on the same side
    sequence: [LH, RH, LF, RF]             # four beats then one suspension (Biancardi & Minetti 2012)
    duty_factor: {fore: [0.18, 0.26], hind: [0.22, 0.29]}  # derived from stance and swing times at 9-17 m/s
    speed_m_s: [9, 17]                     # Witte, Hirst & Wilson 2006, J Exp Biol 209:4389
    stride_hz: [2.0, 2.4]                  # derived from the same; race averages 2.34 Thoroughbred, 2.88 Quarter Horse
    head_nods_per_stride: 1

scaling:
  stride_vs_speed: "lambda / h = 2.3 * Froude^0.3 (Alexander 1976; h hip height)"
  size: "speeds at the same gait scale with mass^0.2 and stride frequencies with mass^-0.15 (Heglund & Taylor 1988)"
