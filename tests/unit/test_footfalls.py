"""Footfall events in the files (pipeline/assembly.py): each animation states its legs' touchdown
and lift-off times, as engines set footstep events and sync markers from; checked against the
stances measured from the clip itself, in glTF and USD, for every preset and a sequence."""

from __future__ import annotations

import json

import pytest

import quadbake
from quadbake import export
from quadbake.analysis import metrics

from conftest import PRESETS, SPECIES_STEADY, baked, skeleton_for
from readers import glb_json

LEGS = ("front_left", "front_right", "hind_left", "hind_right")


def stated(path) -> dict:
    (animation,) = glb_json(path)["animations"]
    return animation["extras"]["footfalls"]


# Turning and climbing too (issue 18): (gait, its steering).
STEERED = [("walk", {"turn": 30.0}), ("trot", {"turn": -40.0}), ("walk", {"slope": 8.0}),
           ("trot", {"slope": -8.0})]


@pytest.mark.parametrize("name, steering", [(name, {}) for name in PRESETS + SPECIES_STEADY + [
    "walk_trot_canter", "walk_turn_trot", "walk_uphill_trot"]] + STEERED)
def test_the_file_states_every_stance_where_the_clip_has_it(tmp_path, name, steering):
    result = quadbake.bake(name, fps=60, cycles=2, **steering) if steering else \
        baked(name, fps=60, cycles=2)
    path = tmp_path / "clip.glb"
    export.write(path, skeleton_for(name), [result.clip])
    footfalls = stated(path)
    looping = bool(result.clip.metadata["looping"])
    measured = metrics.hoof_events(result.clip, skeleton_for(name), looping=looping).stances
    duration = float(result.clip.times[-1] - result.clip.times[0])
    frame = 1.0 / 60 + 1e-6  # the measurement finds a stance at the frames' resolution
    for leg in LEGS:
        found = sorted((down, up % duration if looping else up) for down, up, _ in measured[leg])
        listed = footfalls[leg]
        if not looping:  # the measurement keeps only stances wholly inside the clip
            listed = [pair for pair in listed if 0.0 < pair[0] and pair[1] < duration]
        assert len(listed) == len(found), (leg, listed, found)
        def apart(a: float, b: float) -> float:  # round the loop, for a looping clip
            gap = abs(a - b)
            return min(gap, duration - gap) if looping else gap
        for down, up in listed:  # each stance stated is one the clip has
            their_down, their_up = min(found, key=lambda stance: apart(stance[0], down))
            assert apart(down, their_down) <= frame and apart(up, their_up) <= frame, leg


def test_usd_states_them_on_the_animation_and_the_report_measures_them(tmp_path):
    from pxr import Usd, UsdSkel
    result = baked("trot", fps=60, cycles=2)
    path = tmp_path / "trot.usda"
    export.write(path, skeleton_for("trot"), [result.clip])
    stage = Usd.Stage.Open(str(path))
    animation = next(prim for prim in stage.Traverse() if prim.IsA(UsdSkel.Animation))
    assert json.loads(animation.GetCustomDataByKey("quadbake:footfalls")) == \
        result.clip.metadata["footfalls"]
    assert json.loads(stage.GetRootLayer().customLayerData["quadbake"]["footfalls"]) == \
        result.clip.metadata["footfalls"]
    report = result.report["footfalls"]
    for leg in LEGS:
        assert len(report[leg]) == len(result.clip.metadata["footfalls"][leg]) == 2


def test_godot_loop_names_mark_the_looping_clips_alone(tmp_path, cli_run):
    """Godot's scene importer loops an animation whose name starts or ends with `loop`."""
    out = tmp_path / "clips.glb"
    result = cli_run("--gait", "trot", "--gait", "walk_trot_canter", "--godot-loop-names",
                     "-o", out)
    assert result.exit_code == 0, result.stderr
    names = [animation["name"] for animation in glb_json(out)["animations"]]
    assert names == ["trot-loop", "walk_trot_canter"]
