"""USD files as OpenUSD reads them: every registered validator, stage metadata, and UsdSkel's
own queries giving back the clip's joint transforms. Every species' presets too, each written
with its own skeleton."""

from __future__ import annotations

import numpy as np
import pytest
from pxr import Usd, UsdGeom, UsdSkel, UsdValidation

from quadbake import export
from quadbake.rig import kinematics
from quadbake.rig.clip import on_frames

from conftest import PRESETS, SPECIES_STEADY, baked, horse, skeleton_for, skinned_points
from readers import usd_joint_paths


@pytest.fixture(scope="module")
def usd_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("usd")
    files = {}
    for name in PRESETS + SPECIES_STEADY:
        for suffix in ("usda", "usdc", "usdz"):
            path = folder / f"{name.replace('/', '_')}.{suffix}"
            export.write(path, skeleton_for(name), [baked(name).clip])
            files[(name, suffix)] = path
    return files


def test_every_registered_validator_finds_nothing(usd_files):
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    assert len(validators) >= 20  # usdSkel's, usdGeom's, usdUtils' (usdz) and the rest
    context = UsdValidation.ValidationContext(validators)
    for path in usd_files.values():
        errors = context.Validate(Usd.Stage.Open(str(path)))
        assert [error.GetMessage() for error in errors] == [], path


@pytest.mark.parametrize("name", PRESETS + SPECIES_STEADY)
def test_stage_metadata_and_skeleton_binding(usd_files, name):
    clip = baked(name).clip
    stage = Usd.Stage.Open(str(usd_files[(name, "usdc")]))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert stage.GetTimeCodesPerSecond() == stage.GetFramesPerSecond() == clip.fps
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (0, clip.frame_count - 1)
    root = stage.GetDefaultPrim()
    assert root.IsA(UsdSkel.Root)
    skeleton = UsdSkel.Skeleton(root.GetChild("Skeleton"))
    assert skeleton.GetPrim().HasAPI(UsdSkel.BindingAPI)
    animation_source = UsdSkel.BindingAPI(skeleton).GetAnimationSourceRel().GetTargets()
    animation = UsdSkel.Animation(stage.GetPrimAtPath(animation_source[0]))
    assert len(animation.GetJointsAttr().Get()) == skeleton_for(name).joint_count
    for attribute in (animation.GetTranslationsAttr(), animation.GetRotationsAttr(),
                      animation.GetScalesAttr()):
        # Every frame a whole time code, every key between frames a fractional one.
        assert attribute.GetTimeSamples() == pytest.approx(list(clip.times * clip.fps))
        assert set(range(clip.frame_count)) <= set(attribute.GetTimeSamples())
    binds = np.array(skeleton.GetBindTransformsAttr().Get())
    assert np.all(np.linalg.det(binds[:, :3, :3]) > 0)  # no mirrored binds
    mesh = root.GetChild("Proxy")
    assert mesh.IsA(UsdGeom.Mesh) and mesh.HasAPI(UsdSkel.BindingAPI)
    mesh_binding = UsdSkel.BindingAPI(mesh)
    assert mesh_binding.GetSkeletonRel().GetTargets() == [skeleton.GetPath()]
    cache = UsdSkel.Cache()
    cache.Populate(UsdSkel.Root(root), Usd.PrimDefaultPredicate)
    (binding,) = cache.ComputeSkelBindings(UsdSkel.Root(root), Usd.PrimDefaultPredicate)
    (skinning,) = binding.GetSkinningTargets()
    # The smooth proxy: up to four joints a vertex, as the glTF's.
    assert skinning.HasBlendShapes() is False and skinning.GetNumInfluencesPerComponent() == 4
    assert not skinning.IsRigidlyDeformed()


@pytest.mark.parametrize("suffix", ["usda", "usdc", "usdz"])
def test_usdskel_gives_back_the_clips_joints(usd_files, suffix):
    name = "trot"
    clip = baked(name).clip
    names, positions = usd_joint_paths(usd_files[(name, suffix)], clip.times * clip.fps)
    assert names == list(horse().joint_names)
    expected, _ = kinematics.forward_kinematics(horse().parents, clip.local_translations,
                                                clip.local_rotations)
    assert np.allclose(positions, expected, atol=1e-5)
    stage = Usd.Stage.Open(str(usd_files[(name, suffix)]))
    cache = UsdSkel.Cache()
    cache.Populate(UsdSkel.Root(stage.GetDefaultPrim()), Usd.PrimDefaultPredicate)
    query = cache.GetSkelQuery(UsdSkel.Skeleton(stage.GetDefaultPrim().GetChild("Skeleton")))
    frames = on_frames(clip)
    local = np.array(query.ComputeJointLocalTransforms(7))
    assert np.allclose(local[:, 3, :3], frames.local_translations[7], atol=1e-6)


def test_usdskel_skins_the_proxy_as_quadbake_poses_it(usd_files):
    """OpenUSD's own skinning of the Proxy mesh (its four influences a vertex) at a frame puts
    every vertex where linear blend skinning of quadbake's pose does, within 0.1 mm."""
    from quadbake.rig import proxy
    clip = on_frames(baked("gallop").clip)
    stage = Usd.Stage.Open(str(usd_files[("gallop", "usdc")]))
    root = UsdSkel.Root(stage.GetDefaultPrim())
    cache = UsdSkel.Cache()
    cache.Populate(root, Usd.PrimDefaultPredicate)
    (binding,) = cache.ComputeSkelBindings(root, Usd.PrimDefaultPredicate)
    (skinning,) = binding.GetSkinningTargets()
    query = cache.GetSkelQuery(binding.GetSkeleton())
    mesh = proxy.proxy_mesh(horse())
    for frame in (3, 9):
        points = UsdGeom.Mesh(skinning.GetPrim()).GetPointsAttr().Get(frame)
        assert skinning.ComputeSkinnedPoints(query.ComputeSkinningTransforms(frame), points,
                                             frame)
        expected = skinned_points(mesh, horse(), clip.local_translations[frame],
                                  clip.local_rotations[frame])
        assert np.abs(np.array(points) - expected).max() < 1e-4
