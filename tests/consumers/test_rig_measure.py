"""`--measure FILE --rig-map MAP` on a game rig (issue 26, item 5): the fox of tools/game_rig.py
(3-bone fore legs, 4-bone hind legs, hip-rooted, Z-up under a root rotation), built in Blender's
Python, measured from its own hand-keyed clips and from quadbake's written onto it, its feet
read from its skinned mesh.

The fox is written in centimetres with no scale node; until `--rig-units` lands it is measured
in a metre copy, a 0.01 scale set on its `RootNode` (as /tmp/dev/rigs/foxm.glb was made)."""

from __future__ import annotations

import json

import numpy as np
import pygltflib as gl
import pytest
import yaml

from quadbake import api
from quadbake.formats import gltf
from quadbake.inputs import resources
from quadbake.rig.clip import Clip

from game_rigs import game_rig
from readers import glb_json, skinned_vertices

FOX_MAP = """\
pelvis: b_Hip_01
spine: [b_Spine01_02, b_Spine02_03]
neck: [b_Neck_04]
head: b_Head_05
tail: [b_Tail01_012, b_Tail02_013, b_Tail03_014]
legs:
  front_left: [b_LeftUpperArm_09, b_LeftForeArm_010, b_LeftHand_011]
  front_right: [b_RightUpperArm_06, b_RightForeArm_07, b_RightHand_08]
  hind_left: [b_LeftLeg01_015, b_LeftLeg02_016, b_LeftFoot01_017, b_LeftFoot02_018]
  hind_right: [b_RightLeg01_019, b_RightLeg02_020, b_RightFoot01_021, b_RightFoot02_022]
species: dog
"""
LEGS = ("front_left", "front_right", "hind_left", "hind_right")
SHORT = {"front_left": "LF", "front_right": "RF", "hind_left": "LH", "hind_right": "RH"}


@pytest.fixture(scope="module")
def fox(tmp_path_factory):
    """(the fox in metres, its map): game_rigs.game_rig's fox, its RootNode scaled by 0.01."""
    folder = tmp_path_factory.mktemp("fox")
    document = gl.GLTF2().load(str(game_rig("fox")))
    root = next(node for node in document.nodes if node.name == "RootNode")
    assert root.scale is None  # the centimetre file, as built
    root.scale = [0.01, 0.01, 0.01]
    metres = folder / "fox.glb"
    document.save(str(metres))
    rig_map = folder / "fox.yaml"
    rig_map.write_text(FOX_MAP)
    return metres, rig_map


def measured(cli_run, path, rig_map, report) -> dict:
    """Each clip's report entry by name, and the summary lines, from the command line."""
    result = cli_run("--measure", path, "--rig-map", rig_map, "--report", report)
    assert result.exit_code == 0, result.stderr
    entries = json.loads(report.read_text())["clips"]
    lines = result.stderr.splitlines()
    assert len(lines) == len(entries)  # one summary line a clip
    assert all(line.startswith("quadbake: measured ") for line in lines)
    return {entry["clip"]: entry for entry in entries}, lines


def preset_legs(gait: str) -> dict:
    """The preset's legs as its file states them: impact_phase, impact_duration (stride
    fractions)."""
    return yaml.safe_load(resources.find_gait(f"dog/{gait}").read_text())["legs"]


@pytest.mark.parametrize("gait, in_place", [("walk", False), ("walk", True), ("trot", False)])
def test_quadbake_gait_on_the_rig_measures_planted_and_on_its_preset_timing(
        fox, tmp_path, cli_run, gait, in_place):
    """quadbake's own clip written onto the fox, measured as any rig's clip is: its feet's mesh
    slides under 1 mm a stance, each leg's duty factor is the preset's within 3 % and its
    landing within 0.03 of a stride of the preset's phase, and its speed is the one the file
    says it was baked at; a clip baked in place is fitted that speed. Baked at 60 fps: at 30
    the trot's stride is 10 frames, and quadbake's own report of that bake times its stances
    at 0.41 of the stride, not the preset's 0.44 (the mesh reads 0.42-0.43 there)."""
    path, rig_map = fox
    out = tmp_path / "baked.glb"
    result = cli_run("--gait", f"dog/{gait}", "--fps", "60", "--rig", path, "--rig-map",
                     rig_map, "-o", out, *(["--in-place"] if in_place else []))
    assert result.exit_code == 0, result.stderr
    extras = next(a for a in glb_json(out)["animations"] if a["name"] == gait)["extras"]
    entries, lines = measured(cli_run, out, rig_map, tmp_path / "report.json")
    assert set(entries) == {"Idle", "Walk_InPlace", gait}  # the rig's own clips kept
    entry = entries[gait]
    assert entry["in_place"] is in_place
    assert entry["speed_m_s"] == pytest.approx(extras["speed_m_s"], rel=0.01)
    legs = preset_legs(gait)
    for name in LEGS:
        leg = entry["legs"][name]
        assert leg["max_stance_slip_m"] < 1e-3, (name, leg)
        assert leg["duty_factor"] == pytest.approx(legs[name]["impact_duration"], rel=0.03)
        # Phases from the left hind's landing, as the preset states them.
        phase = (leg["touchdown_phase"] - entry["legs"]["hind_left"]["touchdown_phase"]) % 1.0
        expected = (legs[name]["impact_phase"] - legs["hind_left"]["impact_phase"]) % 1.0
        assert abs((phase - expected + 0.5) % 1.0 - 0.5) < 0.03, (name, phase, expected)
    line = next(line for line in lines if f" {gait}: " in line)
    assert ("in place, fitted ground speed" if in_place else "travelling at") in line


def test_the_rigs_hand_keyed_walk_slides_against_its_fitted_speed(fox, tmp_path, cli_run):
    """The fox's own treadmill walk (hand-keyed, Bezier between its keys): measured in place
    against the ground speed that best keeps its feet planted, its planted paws slide by
    centimetres; its footfalls are the lateral sequence it was keyed in. The speed and the
    lowest vertex agree with an independent reading of the file (tests/readers.py skins every
    vertex of the mesh by the glTF rules): its vertices within 1.9 mm of the ground at two
    frames running, their mean movement along the facing (+Z of the file's world). That
    weighs each planted vertex alike where the report weighs each foot alike, and keeps the
    frames either end of a stance, hence 5 %."""
    path, rig_map = fox
    entries, lines = measured(cli_run, path, rig_map, tmp_path / "report.json")
    walk = entries["Walk_InPlace"]
    assert walk["in_place"] is True
    assert walk["footfall_order"] == [["LH"], ["LF"], ["RH"], ["RF"]]
    assert walk["max_stance_slip_m"] > 0.01  # a real slide, not a rounding
    assert all(walk["legs"][name]["max_stance_slip_m"] > 0.005 for name in LEGS)
    times = np.arange(walk["frames"]) / walk["fps"]
    world = skinned_vertices(path, "Walk_InPlace", times)
    ground = skinned_vertices(path, None, [0.0])[..., 1].min()
    heights = world[..., 1] - ground
    assert walk["lowest_hoof_height_m"] == pytest.approx(heights.min(), abs=1e-5)
    down = heights <= 0.0019
    both = down[:-1] & down[1:]
    speed = -np.diff(world[..., 2], axis=0)[both].mean() * walk["fps"]
    assert walk["speed_m_s"] == pytest.approx(speed, rel=0.05)
    # The treadmill's speed tools/game_rig.py keys the walk for (0.30 m/s), off by what its
    # Bezier curves and its animator's few millimetres at each stance key leave.
    assert walk["speed_m_s"] == pytest.approx(0.30, rel=0.05)
    idle = entries["Idle"]  # breathing: no foot lifts
    assert all(idle["legs"][name]["duty_factor"] == 1.0 for name in LEGS)
    assert "standing (no foot lifts)" in next(line for line in lines if " Idle: " in line)


def test_a_clip_made_to_slide_a_known_amount_measures_that_slide_at_its_speed(
        fox, tmp_path, cli_run):
    """A trot baked in place onto the fox (its planted feet carried back at the bake's speed
    v0, sliding under 1 mm: the test above), then the whole rig pushed forward 20 mm along
    the facing while only the left hind and right fore are down, and back 20 mm while only
    the other pair is: every planted foot slides 20 mm a stance, and the pushes cancel in the
    fit (equal and opposite, each under two feet for equally long), so the fitted speed is
    v0. Tolerances: 1 mm on the slide (the bake's own slide is under it), 0.5 % on the speed
    (the bake's in-place trot fits within 0.1 % of its speed)."""
    path, rig_map = fox
    skeleton = api.load_skeleton(path, rig_map)
    clip = api.bake("dog/trot", skeleton, root_motion="in_place", fps=60).clip
    footfalls = clip.metadata["footfalls"]  # s: the bake's stances, as it keyed them
    push = 0.02  # m

    def alone(first: str, second: str) -> tuple[float, float]:
        """Whole frames (s) inside both legs' stances, a frame and a half in from their
        ends."""
        (a0, a1), (b0, b1) = footfalls[first][0], footfalls[second][0]
        return np.ceil((max(a0, b0) + 1.5 / 60) * 60) / 60, np.floor(
            (min(a1, b1) - 1.5 / 60) * 60) / 60

    forward, back = alone("hind_left", "front_right"), alone("hind_right", "front_left")
    span = min(forward[1] - forward[0], back[1] - back[0])
    assert span >= 4 / 60 and forward[0] + span < back[0]  # two separate pushes
    breaks = [0.0, forward[0], forward[0] + span, back[0], back[0] + span, clip.times[-1]]
    shift = np.interp(clip.times, breaks, [0.0, 0.0, push, push, 0.0, 0.0])
    translations = clip.local_translations.copy()
    top = np.flatnonzero(skeleton.parents == 0)  # the hip: every other joint hangs from it
    translations[:, top, 2] += shift[:, None]
    pushed = Clip("pushed", clip.fps, clip.times, translations, clip.local_rotations,
                  dict(clip.metadata))
    out = tmp_path / "pushed.glb"
    gltf.write_onto(out, skeleton, [pushed])
    entries, _ = measured(cli_run, out, rig_map, tmp_path / "report.json")
    entry = entries["pushed"]
    assert entry["in_place"] is True
    assert entry["speed_m_s"] == pytest.approx(clip.metadata["speed_m_s"], rel=0.005)
    for name in LEGS:
        assert entry["legs"][name]["max_stance_slip_m"] == pytest.approx(push, abs=1e-3), name


def test_bad_rig_input_is_one_line_exit_2(fox, tmp_path, cli_run):
    """A rig with no animations, a map that names joints the rig lacks, and --plot beside
    --rig-map: one line each, exit 2, no traceback, no report. (A rig given no map is mapped
    as --rig maps it: test_game_rig_bakes.py measures each game rig so.)"""
    path, rig_map = fox
    document = gl.GLTF2().load(str(path))
    document.animations = []
    bare = tmp_path / "bare.glb"
    document.save(str(bare))
    other = tmp_path / "other.yaml"
    other.write_text(FOX_MAP.replace("b_Hip_01", "hips"))
    report = tmp_path / "report.json"
    for args, words in (
            (("--measure", bare, "--rig-map", rig_map), "has no animation"),
            (("--measure", path, "--rig-map", other), "'hips' is not a joint of fox.glb"),
            (("--measure", path, "--rig-map", rig_map, "--plot", tmp_path / "p.png"),
             "--plot")):
        result = cli_run(*args, "--report", report)
        lines = result.stderr.splitlines()
        assert result.exit_code == 2 and len(lines) == 1, result.stderr
        assert lines[0].startswith("quadbake: error: ") and words in lines[0], lines[0]
        assert "Traceback" not in result.stderr and not report.exists()
