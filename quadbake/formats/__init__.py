"""One module per file format, each reading and writing its own format (as trimesh's
exchange/ does): gltf.py (.glb and .gltf: written, written onto a user's rig, read), usd.py
(.usda, .usdc, .usdz), bvh.py, html.py (the viewer page around gltf.py's glb). They know the
rig and its clips, never the gait model. export.py picks a writer by a path's suffix."""
