"""The proxy mesh (quadbake/rig/proxy.py): faces point outward, every vertex bound rigidly."""

from __future__ import annotations

import numpy as np

from quadbake.rig import proxy

from conftest import horse


def test_proxy_mesh_faces_point_outward_and_bind_rigidly():
    mesh = proxy.proxy_mesh(horse())
    boxes = mesh.positions.reshape(-1, 6, 4, 3)
    centres = boxes.mean(axis=(1, 2))
    outward = np.einsum("bfi,bfi->bf", mesh.normals.reshape(-1, 6, 4, 3)[:, :, 0],
                        boxes.mean(axis=2) - centres[:, None])
    assert np.all(outward > 0)
    assert set(mesh.joints) == set(range(1, horse().joint_count))
