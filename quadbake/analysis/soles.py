"""How low a user's rig sets its feet: the skinned mesh a viewer sees, not one contact point.

A rig's mesh follows its joints by linear blend skinning, every influence of every vertex, as
glTF defines it and engines play it. Each leg's foot is the mesh below its wrist or hock
(rig/body.FootMesh, read with the rig: inputs/rig_file.py). A foot that sinks
into the ground while its contact point stays on it (a foot bone turned toe down) is what this
finds; the bake's report and warnings read it (pipeline.BakeResult).
"""

from __future__ import annotations

import numpy as np

from ..rig import quat
from ..rig.body import FootMesh
from ..rig.clip import Clip
from ..rig.kinematics import forward_kinematics
from ..rig.legs import LEG_NAMES
from ..rig.playback import sample
from ..rig.skeleton import Skeleton, hip_height
from .metrics import ground_of

# How deep a foot's mesh may sink (a share of the hip height): the bake holds the contact
# within a millimetre at a horse's size, and a mesh's corners a little more.
SINK_SHARE = 0.002


def foot_heights(skeleton: Skeleton, feet: tuple[FootMesh, ...], clip: Clip) -> np.ndarray:
    """(T, L) m: the lowest vertex of each leg's foot (`feet`, LEG_NAMES order) above the ground
    under it, at each key of the clip and halfway between keys (as an engine plays it: a chain
    interpolated joint by joint strays most there), the ground read from the clip
    (metrics.ground_of)."""
    times = clip.times
    at = np.sort(np.concatenate([times, 0.5 * (times[:-1] + times[1:])]))
    translations, rotations = sample(times, clip.local_translations, clip.local_rotations, at)
    positions, turns = forward_kinematics(skeleton.parents, translations, rotations)
    ground = ground_of(clip)
    lowest = np.full((len(at), len(feet)), np.inf)
    for leg, foot in enumerate(feet):
        if not len(foot.weights):
            continue
        # (T, V, K, 3): each influence's joint carries the vertex's offset in its frame.
        carried = positions[:, foot.joints] + quat.rotate(turns[:, foot.joints],
                                                          foot.offsets[None])
        moved = np.einsum("vk,tvka->tva", foot.weights, carried)
        lowest[:, leg] = ground.heights(moved).min(axis=1)
    return lowest


def sinking(skeleton: Skeleton, feet: tuple[FootMesh, ...], clip: Clip
            ) -> tuple[dict[str, float], list[str]]:
    """Per leg the lowest its foot's mesh goes (m above the ground, negative below), and one
    line per leg whose mesh sinks deeper than SINK_SHARE of the hip height."""
    heights = foot_heights(skeleton, feet, clip).min(axis=0)
    limit = SINK_SHARE * hip_height(skeleton)
    lowest = {name: float(height) for name, height in zip(LEG_NAMES, heights)}
    lines = [f"{name}: its foot's mesh goes {-height * 1e3:.1f} mm below the ground (more than "
             f"{SINK_SHARE:.1%} of the hip height, {limit * 1e3:.1f} mm)"
             for name, height in lowest.items() if height < -limit]
    return lowest, lines
