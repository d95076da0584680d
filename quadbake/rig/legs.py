"""The names every leg array and template follows: numpy-free, so the spec and the command line
can use them before any bake."""

# The fixed leg order used in every (..., L, ...) array.
LEG_NAMES = ("front_left", "front_right", "hind_left", "hind_right")
# A rig read from a file, with no template, finds its ground contacts by these names: hooves
# (the horse) or paws (dogs and cats).
HOOF_JOINTS = ("front_hoof_l", "front_hoof_r", "hind_hoof_l", "hind_hoof_r")
PAW_JOINTS = ("front_paw_l", "front_paw_r", "hind_paw_l", "hind_paw_r")
# A rig read from a file, with no template, finds its hips by these names (else the pelvis).
HIP_JOINTS = ("hind_femur_l", "hind_femur_r")

# A fore leg chain: scapula (the girdle, swung by the model), humerus (the IK root, at the point
# of shoulder), radius (elbow), carpus (knee), cannon, pastern (fetlock), hoof (the toe).
FORE_CHAIN = ("scapula", "humerus", "radius", "carpus", "cannon", "pastern", "hoof")
# A hind leg chain: femur (the IK root, at the hip), tibia (stifle), hock, cannon, pastern, hoof.
# Digitigrade legs take the same roles: the cannon is the metacarpus or metatarsus, the pastern
# joint the metacarpo- or metatarsophalangeal joint with the digits below it, and the hoof the
# paw's contact at the tips of the digits.
HIND_CHAIN = ("femur", "tibia", "hock", "cannon", "pastern", "hoof")

# The joint names of the chain roles in a rig read from a file (which has no template to tag its
# legs): quadbake's own, for hooves (the horse) or paws (the dog, cat and cheetah). `{side}` is
# l or r.
ROLE_NAMES = {
    "hoof": {"fore": tuple(f"front_{role}_{{side}}" for role in FORE_CHAIN),
             "hind": tuple(f"hind_{role}_{{side}}" for role in HIND_CHAIN)},
    "paw": {"fore": tuple(f"front_{part}_{{side}}" for part in (
                "scapula", "humerus", "radius", "carpus", "metacarpus", "digits", "paw")),
            "hind": tuple(f"hind_{part}_{{side}}" for part in (
                "femur", "tibia", "tarsus", "metatarsus", "digits", "paw"))},
}

# The hip height (m) of the bundled horse, which the model's horse-metre figures are set for:
# lengths tuned on the horse (the IK's roundings, the proxy's thicknesses, a filmstrip's
# spacing) scale to another skeleton by its own hip height (skeleton.size), and the horse's
# published speeds and stride frequencies carry to it by dynamic similarity (model/speed.py).
HORSE_HIP_M = 1.32

# A leg chain's joints below its girdle, matched to the roles from the IK root down (fore:
# humerus, radius, carpus, cannon, pastern, hoof; hind: femur, tibia, hock, cannon, pastern,
# hoof), by how many joints it has. A missing role is carried by the joint above it: no carpal
# or tarsal block (5), the digits or pastern as the last bone with the contact on it (4), one
# foot bone from the wrist or hock to the contact (3). At 2, the lower bone ends at the contact:
# the roles below it stand there (rig/retarget.py), so the solve bends the leg at its one knee.
_BELOW_GIRDLE = {6: (0, 1, 2, 3, 4, 5), 5: (0, 1, 2, 2, 3, 4), 4: (0, 1, 2, 2, 3, 3),
                 3: (0, 1, 2, 2, 2, 2), 2: (0, 1, 1, 1, 1, 1)}
# A plantigrade leg of 4 (thigh, shin, foot, toe) stands on its whole foot: the foot bone is
# the pastern, held flat in stance and rolling heel first onto the toe, the toe the hoof.
_PLANTIGRADE = (0, 1, 2, 2, 2, 3)
FEWEST_JOINTS, MOST_JOINTS = 2, 7


def role_joints(joints: list[int], is_fore: bool, has_blade: bool,
                plantigrade: bool = False) -> tuple[int, ...]:
    """The joint of each role (FORE_CHAIN or HIND_CHAIN) of a leg whose chain, girdle to
    contact, is `joints` (split bones set aside). A fore leg without a shoulder blade
    (`has_blade` false: game rigs hang the upper arm from the chest) gets none: its scapula
    role is the humerus's joint, a blade of no length that the solve does not swing.
    `plantigrade`: a leg of 4 below its girdle whose wrist or ankle stands at the ground.
    Raises ValueError for a chain of a length no rule takes."""
    below = joints[1:] if is_fore and has_blade else joints
    if len(below) not in _BELOW_GIRDLE:
        raise ValueError(len(below))
    rule = _PLANTIGRADE if plantigrade and len(below) == 4 else _BELOW_GIRDLE[len(below)]
    roles = tuple(below[i] for i in rule)
    return ((joints[0],) + roles) if is_fore else roles


def foot_carrier(leg) -> str:
    """The role whose joint the foot's mesh turns with: the contact's (the pastern's pitch, the
    hoof's flexion on it), or the knee's lower bone of a 2-bone leg."""
    if leg.two_bone:
        return "radius" if leg.is_fore else "tibia"
    return "hoof"
