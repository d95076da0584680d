"""The viewer page in a real browser: Debian's chromium (installed by the Makefile), headless,
WebGL through SwiftShader, driven by tests/tools/view_page.mjs (playwright-core over the
DevTools protocol). The page must load offline with no console message, play, show the body at
a sensible size, offer every clip, and lay its hoof prints where quadbake's own forward
kinematics plants the hooves."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pytest
from matplotlib import image

from quadbake import api, export
from quadbake.rig import kinematics
from quadbake.rig import playback

from conftest import TOOLS, baked, horse, skeleton_for


def open_page(page, folder, **steps) -> dict:
    node = shutil.which("node")
    assert node, "node is needed for the browser tests"
    assert shutil.which("chromium"), "run `make test`: it installs Debian's chromium"
    assert (TOOLS / "node_modules" / "playwright-core").is_dir(), \
        "run `make test`: it installs playwright-core into tests/tools"
    done = subprocess.run([node, str(TOOLS / "view_page.mjs"), str(page), str(folder),
                           json.dumps(steps)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    seen = json.loads(done.stdout.splitlines()[-1])
    # Loaded, and quietly: no console message of any kind, no error, nothing from the network.
    assert seen["ready"] and seen["error"] is None, seen
    assert seen["console"] == [] and seen["page_errors"] == [], seen
    assert seen["requests"] == [], seen
    return seen


def pixels(path) -> np.ndarray:
    """(H, W, 3) floats 0..1 of a screenshot."""
    return image.imread(str(path))[..., :3]


VIEW_ROWS = slice(0, 500)  # the 3D view of a 960 x 640 page (the controls and diagram below)


def body_share(seen: dict, with_body: str, without_body: str) -> tuple[float, float]:
    """How much of the 3D view the body takes: the share of its pixels the body covers (those
    that change when its meshes are hidden), and the larger share of the view's width or
    height their bounding box spans."""
    a, b = (pixels(seen["shots"][name])[VIEW_ROWS] for name in (with_body, without_body))
    body = np.abs(a - b).max(axis=-1) > 0.02
    rows, columns = np.flatnonzero(body.any(axis=1)), np.flatnonzero(body.any(axis=0))
    span = max((rows[-1] - rows[0] + 1) / body.shape[0],
               (columns[-1] - columns[0] + 1) / body.shape[1]) if body.any() else 0.0
    return float(body.mean()), float(span)


def sensible(share: tuple[float, float]) -> bool:
    """Big enough to judge the gait by, small enough to see it whole: the body spans a third to
    nine tenths of the view and covers at least 3 % of it."""
    covered, span = share
    return covered > 0.03 and 1 / 3 < span < 0.9


def test_the_trot_page_loads_plays_and_frames_the_horse(tmp_path):
    page = tmp_path / "trot.html"
    export.write(page, horse(), [baked("trot").clip])
    seen = open_page(page, tmp_path, play_ms=800, shots=[
        {"name": "early", "clip": 0, "time": 0.1}, {"name": "late", "clip": 0, "time": 0.4},
        {"name": "empty", "clip": 0, "time": 0.4, "body": False}])
    assert seen["clips"] == seen["options"] == ["trot"]
    # It plays by itself: its clock moved, and so did the picture.
    assert seen["played"]["after"] != seen["played"]["before"]
    before, after = (pixels(tmp_path / f"played_{name}.png")[VIEW_ROWS]
                     for name in ("before", "after"))
    assert np.mean(np.abs(before - after).max(axis=-1) > 0.02) > 0.002
    early, late = (pixels(seen["shots"][name])[VIEW_ROWS] for name in ("early", "late"))
    assert np.mean(np.abs(early - late).max(axis=-1) > 0.02) > 0.002
    assert sensible(body_share(seen, "late", "empty")), body_share(seen, "late", "empty")


def test_a_multi_clip_page_offers_and_plays_every_clip(tmp_path):
    clips = [baked(name).clip for name in ("walk", "trot", "canter", "gallop")]
    page = tmp_path / "horse.html"
    export.write(page, horse(), clips)
    seen = open_page(page, tmp_path, shots=[
        {"name": clip.name, "clip": number, "time": 0.2} for number, clip in enumerate(clips)])
    assert seen["clips"] == seen["options"] == [clip.name for clip in clips]
    shots = [pixels(seen["shots"][clip.name])[VIEW_ROWS] for clip in clips]
    for first, second in zip(shots, shots[1:]):
        assert np.mean(np.abs(first - second).max(axis=-1) > 0.02) > 0.002


def test_the_hoof_prints_lie_where_quadbakes_hooves_are_planted(tmp_path):
    """The page measures each print by playing the clip with three.js (at a quarter of each
    stance); quadbake's forward kinematics of the clip played at the same time must put the hoof
    there, on the ground, within 1 mm."""
    for gait in ("trot", "dog/gallop"):
        rig = skeleton_for(gait)
        clip = baked(gait).clip
        page = tmp_path / f"{gait.replace('/', '_')}.html"
        export.write(page, rig, [clip])
        seen = open_page(page, tmp_path, prints=0)
        prints = seen["prints"]
        stances = sum(len(stances) for stances in clip.metadata["footfalls"].values())
        assert len(prints) == stances > 0
        legs = ("front_left", "front_right", "hind_left", "hind_right")
        duration = float(clip.times[-1] - clip.times[0])
        for leg, down, up, *at in prints:
            length = (up - down) % duration if up != down else duration
            time = (down + 0.25 * length) % duration
            played = playback.sample(clip.times, clip.local_translations,
                                     clip.local_rotations, np.array([time]))
            positions, _ = kinematics.forward_kinematics(rig.parents, *played)
            expected = positions[0, rig.hoof_joints[legs.index(leg)]]
            assert np.linalg.norm(np.array(at) - expected) < 1e-3, (gait, leg, down, at)
            assert abs(at[1]) < 1e-3


def test_a_rigs_page_plays_its_own_and_the_new_clips(tmp_path):
    """--rig: the user's file (here a horse glb with a walk of its own) with a trot added; the
    page offers both and lays a print for each stance of the trot."""
    rig = tmp_path / "rig.glb"
    export.write(rig, horse(), [baked("walk").clip])
    page = tmp_path / "rig_trot.html"
    api.bake_batch(["trot"], str(page), skeleton=str(rig))
    assert page.is_file()
    seen = open_page(page, tmp_path, prints=1, shots=[
        {"name": "rig", "clip": 1, "time": 0.3}, {"name": "empty", "clip": 1, "time": 0.3,
                                                   "body": False}])
    assert seen["clips"] == seen["options"] == ["walk", "trot"]
    trot = baked("trot").clip
    assert len(seen["prints"]) == sum(map(len, trot.metadata["footfalls"].values()))
    assert all(abs(y) < 1e-3 for _, _, _, _, y, _ in seen["prints"])  # on its ground
    assert sensible(body_share(seen, "rig", "empty")), body_share(seen, "rig", "empty")


def test_view_plays_any_gltf_file(tmp_path):
    """--view on a .gltf (its buffer a data URI) that quadbake wrote without being asked for a
    page: its own animations, its hoof names found."""
    source = tmp_path / "dog.gltf"
    export.write(source, skeleton_for("dog/walk"), [baked("dog/walk").clip,
                                                     baked("dog/trot").clip])
    page = api.view(source, tmp_path / "dog.html")
    seen = open_page(page, tmp_path, prints=0)
    assert seen["clips"] == seen["options"] == ["walk", "trot"]
    assert seen["prints"]


@pytest.mark.parametrize("width, height", [(480, 360)])
def test_the_page_fits_a_small_window(tmp_path, width, height):
    page = tmp_path / "walk.html"
    export.write(page, horse(), [baked("walk").clip])
    seen = open_page(page, tmp_path, width=width, height=height,
                     shots=[{"name": "small", "clip": 0, "time": 0.2}])
    assert pixels(seen["shots"]["small"]).shape[:2] == (height, width)
