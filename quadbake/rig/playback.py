"""A clip as an engine plays it: between keys, translations interpolated linearly and rotations
by slerp, joint by joint (glTF's LINEAR, USD's linear interpolation). A chain interpolated so
does not keep its end on the keyed path, so a planted hoof can drift and sink between keys; the
functions here measure by how much, from the keys alone."""

from __future__ import annotations

import numpy as np

from . import quat
from .ground import LEVEL, Ground, WindingGround

# Where each span between keys is played to look for error: a span's error is near its middle
# (a chord's), so these find its largest to within a few per cent.
PLAYED_AT = (0.25, 0.5, 0.75)
# A toe lower than this (m) at both keys of a span is planted across it.
PLANTED_HEIGHT = 1e-3


def sample(times: np.ndarray, translations: np.ndarray, rotations: np.ndarray,
           at: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Local translations (N, J, 3) and rotations (N, J, 4) at times `at` (N,) s, interpolated
    between the keys at `times` (K,) either side as an engine does; held beyond the ends."""
    span = np.clip(np.searchsorted(times, at, side="right") - 1, 0, len(times) - 2)
    along = np.clip((at - times[span]) / (times[span + 1] - times[span]), 0.0, 1.0)
    return _between(translations, rotations, span, along)


def _between(translations: np.ndarray, rotations: np.ndarray, span: np.ndarray,
             along: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pose `along` (S,) 0..1 of the way through each span k -> k + 1 of `span` (S,)."""
    weight = np.broadcast_to(np.asarray(along, dtype=float).reshape(-1, 1),
                             (len(span), translations.shape[1]))
    played_translations = translations[span] + weight[..., None] * (
        translations[span + 1] - translations[span])
    return played_translations, quat.slerp(rotations[span], rotations[span + 1], weight)


def hoof_strays(parents: np.ndarray, hoof_joints: np.ndarray, translations: np.ndarray,
                rotations: np.ndarray, spans: np.ndarray | None = None,
                played_at: tuple[float, ...] = PLAYED_AT,
                also_where_landing: tuple[float, ...] = (),
                ground: Ground | WindingGround = LEVEL) -> tuple[np.ndarray, np.ndarray]:
    """How far each hoof strays between keys: (S, L) drift and (S, L) sink, m, per span.

    translations (K, J, 3), rotations (K, J, 4): the keys of a clip, local; spans (S,): the
    spans k -> k + 1 to play (every one by default), each at `played_at` (fractions of the
    span), and a span in which a hoof lands or lifts (down at one key only, where its toe can
    dip below the ground near the planted end) at `also_where_landing` too. Drift: how far a toe
    down at both keys of a span strays from the line between where they put it (a planted toe:
    from its spot; an in-place clip's sliding toe: from its slide), 0 for the others; sink: how
    far any toe goes below the ground (0 where it stays above). Heights are above `ground`.
    """
    spans = np.arange(len(translations) - 1) if spans is None else np.asarray(spans)
    # Only the hooves' chains matter: the joints from the root down to each hoof.
    chain, chain_parents, chain_hooves = _hoof_chains(parents, hoof_joints)
    translations, rotations = translations[:, chain], rotations[:, chain]
    keys, at = np.unique(np.concatenate([spans, spans + 1]), return_inverse=True)
    key_toes = _toes(chain_parents, chain_hooves, translations[keys], rotations[keys])[at]
    first, last = key_toes[:len(spans)], key_toes[len(spans):]
    first_down = ground.heights(first) < PLANTED_HEIGHT
    last_down = ground.heights(last) < PLANTED_HEIGHT
    planted = first_down & last_down
    drift = np.zeros(planted.shape)
    sink = np.zeros(planted.shape)
    landing = np.flatnonzero(np.any(first_down != last_down, axis=1))
    plays: list[tuple[slice | np.ndarray, float]] = [(slice(None), along) for along in played_at]
    if len(landing):
        plays += [(landing, along) for along in also_where_landing]
    for which, along in plays:
        played = spans[which]
        toes = _toes(chain_parents, chain_hooves,
                     *_between(translations, rotations, played, np.full(len(played), along)))
        chord = first[which] + along * (last[which] - first[which])
        drift[which] = np.maximum(drift[which], np.where(
            planted[which], np.linalg.norm(toes - chord, axis=-1), 0.0))
        sink[which] = np.maximum(sink[which], -ground.heights(toes))
    return drift, sink


def _hoof_chains(parents: np.ndarray, hoof_joints: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The joints on the way from the root to any hoof, parents first (C,); their parents
    within that list (C,); the hooves' places in it (L,)."""
    wanted: set[int] = set()
    for joint in hoof_joints:
        while joint >= 0 and joint not in wanted:
            wanted.add(int(joint))
            joint = parents[joint]
    chain = np.array(sorted(wanted))
    place = {joint: index for index, joint in enumerate(chain)}
    chain_parents = np.array([place.get(int(parents[joint]), -1) for joint in chain])
    return chain, chain_parents, np.array([place[int(joint)] for joint in hoof_joints])


def _toes(parents: np.ndarray, hooves: np.ndarray, translations: np.ndarray,
          rotations: np.ndarray) -> np.ndarray:
    """(N, L, 3) world positions of the hooves: forward kinematics by rotation matrices (one
    matrix product a joint, where quaternion products cost several array operations)."""
    local = quat.to_matrix(rotations)  # (N, C, 3, 3)
    world = np.empty(local.shape)
    positions = np.empty(translations.shape)
    for joint, parent in enumerate(parents):
        if parent < 0:
            world[:, joint], positions[:, joint] = local[:, joint], translations[:, joint]
        else:
            world[:, joint] = world[:, parent] @ local[:, joint]
            positions[:, joint] = positions[:, parent] + np.einsum(
                "nij,nj->ni", world[:, parent], translations[:, joint])
    return positions[:, hooves]
