"""Every preset of its species baked onto each game rig of issue 26 (tools/game_rig.py: the fox,
the Biped horse, the Unreal dog, the 2-bone toy and the plantigrade bear), each mapped by
quadbake itself (no map; the fox, in centimetres with no scale node, with `rig_units="cm"`).

The files are read back by the tests' own skinning (readers.skinned_vertices, held to Blender's
importer in test_game_rigs.py), not quadbake's, at every key, and at every frame and a third and
two thirds of the way between frames, as an engine plays them:
- no bake warns;
- no vertex of the mesh goes below the ground by more than 0.2 % of the hip height, and a foot
  in the middle half of its swing not at all;
- a vertex that touches the ground does not slide while it touches (under 1 mm at a horse's
  size, scaled by the hip height);
- each steady gait's footfalls, read from the mesh, are the preset's (duty factors, and the
  phases of the legs' touchdowns after the left hind's);
- the files are validator-clean and keep the rig's own clips;
- three.js and Blender play a baked trot (the lion's walk on the bear) where the tests' reader
  does, and `--measure` reads it back planted and on the preset's timing."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from functools import cache
from pathlib import Path

import numpy as np
import pytest

import quadbake
from conftest import ROOT, TOOLS, validate_gltf
from game_rigs import (ANIMATIONS, FILE_UNITS_PER_M, HIP_HEIGHT_M, KINDS, LEGS, MAPS,
                       game_rig)
from readers import (gltf_key_times, load_gltf, skinned_vertices, vertex_joints,
                     world_matrices)
from served import blender_probe

# The only thing the validator says of Blender's files (and so of the rigs written back).
BLENDER_WARNING = "NODE_SKINNED_MESH_NON_ROOT"
UNITS = {kind: "cm" if FILE_UNITS_PER_M[kind] == 100.0 else None for kind in KINDS}
# Issue 26's bounds, as shares of the hip height: the deepest sink in stance; the slide of a
# planted vertex (1 mm at the bundled horse's 1.32 m hip).
SINK_SHARE = 0.002
SLIDE_SHARE = 0.001 / 1.32
# A vertex within this share of the hip height of the ground touches it (0.19 mm on the fox):
# above the mesh's dip between keys, below a landing foot's last approach.
TOUCH_SHARE = 0.0005
# A foot is down where its lowest vertex is this low (a share of the hip height).
DOWN_SHARE = 0.001
# Sequences on a slope: their ground is not the rest level, so the checks against it leave them
# out (test_rigify.py holds a rig's contacts on sloped ground).
SLOPED = {"walk_uphill_trot", "walk_turn_trot"}
# Where a clip is played: every frame and between frames, this many times a frame.
PER_FRAME = 3
# Samples skinned at once (bounds the readers' (F, V, 4, 4) working arrays).
CHUNK = 150


def presets(species: str) -> list[str]:
    """The species' presets by the names the API takes (`walk`, `dog/trot`)."""
    folder = ROOT / "gaits" if species == "horse" else ROOT / "gaits" / species
    prefix = "" if species == "horse" else f"{species}/"
    return [prefix + path.stem for path in sorted(folder.glob("*.yaml"))]


@pytest.fixture(scope="module")
def bakes(tmp_path_factory):
    """{kind: {preset: (file, warnings)}}: every preset of the rig's species on each rig."""
    folder = tmp_path_factory.mktemp("game_rig_bakes")
    found = {}
    for kind in KINDS:
        names = presets(MAPS[kind]["species"])
        outcomes = quadbake.bake_batch(names, f"{folder / kind}/", skeleton=str(game_rig(kind)),
                                       rig_units=UNITS[kind], jobs=2)
        found[kind] = {}
        for name, outcome in zip(names, outcomes):
            assert not outcome.errors, (kind, name, [str(e) for e in outcome.errors])
            (written,) = outcome.written
            found[kind][name] = (written, [str(warning) for warning in outcome.warnings])
    return found


@cache
def rest(kind: str):
    """The rig's ground (file units: its lowest vertex at rest) and each vertex's strongest
    joint by name (V,)."""
    path = game_rig(kind)
    names = [node.name for node in load_gltf(path).nodes]
    vertices = skinned_vertices(path, None, [0.0])[0]
    return float(vertices[:, 1].min()), np.array(names, dtype=object)[vertex_joints(path)]


def played(path: Path, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The baked animation's play times (T,) s: an even grid at PER_FRAME times the frame
    rate, and the keys between frames that quadbake added; which of them are on the grid (T,);
    and every vertex (T, V, 3) in the file's units there, as glTF skins it."""
    document = load_gltf(path)
    index = [animation.name for animation in document.animations].index(name)
    keys = gltf_key_times(path, index)
    fps = document.animations[index].extras["fps"]
    grid = np.arange(round((keys[-1] - keys[0]) * fps * PER_FRAME) + 1) / (fps * PER_FRAME)
    grid = keys[0] + grid
    times = np.union1d(grid, keys)
    on_grid = np.isin(times, grid)
    vertices = np.concatenate([skinned_vertices(path, name, times[start:start + CHUNK])
                               for start in range(0, len(times), CHUNK)])
    return times, on_grid, vertices


def feet(kind: str) -> dict[str, np.ndarray]:
    """Per leg, the (V,) mask of the vertices its last two joints move most (the toy's whole
    2-bone leg)."""
    owners = rest(kind)[1]
    return {leg: np.isin(owners, joints[-2:]) for leg, joints in LEGS[kind].items()}


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) sample of each run of True in mask (T,)."""
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1))


def slide(heights: np.ndarray, plan: np.ndarray, touch: float) -> float:
    """The farthest any vertex moves in plan while it touches the ground: heights (T, V) above
    it, plan (T, V, 2) places; in each run of samples below `touch`, from its second sample to
    its last but one. The first and last are the foot's arrival and departure: a span between a
    planted key and a lifted one carries a vertex on the sole's edge forward as it rises."""
    worst = 0.0
    for vertex in np.flatnonzero((heights < touch).any(axis=0)):
        for first, last in runs(heights[:, vertex] < touch):
            if last - first < 2:
                continue
            held = plan[first + 1:last, vertex]
            worst = max(worst, float(np.linalg.norm(held - held[0], axis=-1).max()))
    return worst


def phase_gap(a: float, b: float) -> float:
    """How far apart two stride phases are, round the cycle (0 to 0.5)."""
    return abs((a - b + 0.5) % 1.0 - 0.5)


CASES = [(kind, name) for kind in KINDS for name in presets(MAPS[kind]["species"])]


@pytest.mark.parametrize("kind, name", CASES)
def test_each_preset_bakes_onto_the_rig_with_its_mesh_planted(bakes, kind, name):
    path, warnings = bakes[kind][name]
    assert warnings == [], warnings
    if name.split("/")[-1] in SLOPED:
        return
    unit, hip = FILE_UNITS_PER_M[kind], HIP_HEIGHT_M[kind]
    ground, _ = rest(kind)
    times, on_grid, vertices = played(path, name.split("/")[-1])
    heights = (vertices[..., 1] - ground) / unit  # (T, V) m
    assert heights.min() > -SINK_SHARE * hip, (heights.min(), -SINK_SHARE * hip)
    moved = slide(heights, vertices[..., [0, 2]] / unit, TOUCH_SHARE * hip)
    assert moved < SLIDE_SHARE * hip, (moved, SLIDE_SHARE * hip)
    spec = quadbake.load_gait(name)
    for leg, foot in feet(kind).items():
        lowest = heights[:, foot].min(axis=1)
        stances = runs(lowest < DOWN_SHARE * hip)
        # The middle half of each swing: nothing of the foot below the ground.
        for (_, lifted), (landed, _) in zip(stances, stances[1:]):
            quarter = (landed - lifted) // 4
            assert lowest[lifted + quarter:landed - quarter].min() > 0.0, (leg, times[lifted])
    print(kind, name, f"sink {-1000 * heights.min():.2f} mm, slide {1000 * moved:.2f} mm")
    if not isinstance(spec, quadbake.GaitSpec) or not spec.is_steady or spec.speed == 0.0:
        return
    _check_footfalls(kind, spec, times[on_grid], heights[on_grid])


def timing_tolerance(stride_s: float, fps: int = 30) -> float:
    """How far (stride fractions) a footfall read from a clip may be from the preset's: 0.05, or
    a frame where a frame is more. An engine plays a foot landing between two keys halfway
    down, so the mesh lands at the next key: the toy's trot strides in 9 frames."""
    return max(0.05, 1.0 / (fps * stride_s))


def _check_footfalls(kind, spec, times, heights) -> None:
    """Read from the mesh (a foot down where its lowest vertex is below DOWN_SHARE of the hip
    height), each leg's duty factor, and its touchdown's phase after the left hind's, within
    timing_tolerance of the preset's. The samples (T,) are evenly spaced over
    the clip's one stride, so the share of them down is the duty factor. (The stride is not the
    preset's own: it is timed for the rig's size and rounded to whole frames.)"""
    hip, stride = HIP_HEIGHT_M[kind], times[-1] - times[0]
    within = timing_tolerance(stride)
    touchdowns, phases = {}, {}
    for (leg, foot), timing in zip(feet(kind).items(), spec.legs):
        down = heights[:, foot].min(axis=1) < DOWN_SHARE * hip
        duty = float(down[:-1].mean())  # the last key repeats the first pose
        assert abs(duty - timing.duty_factor) < within, (leg, duty, timing.duty_factor)
        # The first stance that starts inside the clip (one starting at its first sample may
        # be the end of the last, looped round).
        starts = [first for first, _ in runs(down) if first > 0] or [0]
        touchdowns[leg] = (times[starts[0]] - times[0]) / stride
        phases[leg] = timing.impact_phase
    for leg in touchdowns:
        measured = touchdowns[leg] - touchdowns["hind_left"]
        preset = phases[leg] - phases["hind_left"]
        assert phase_gap(measured, preset) < within, (leg, measured % 1.0, preset % 1.0)


def test_every_file_is_validator_clean_and_keeps_the_rigs_own_clips(bakes):
    """The Khronos glTF-Validator says of each written file only what it says of the rig
    (Blender's skinned-mesh note); each file's animations are the rig's own, then the baked
    one; the rig's own play as they did in the rig's file (every vertex, at 24 Hz)."""
    files = [(kind, name, path) for kind in KINDS for name, (path, _) in bakes[kind].items()]
    for (kind, name, path), report in zip(files, validate_gltf(*(path for *_, path in files))):
        assert report["errors"] == 0, (kind, name, report)
        assert all(message.startswith(BLENDER_WARNING) for message in report["messages"]), \
            (kind, name, report["messages"])
        animations = [a.name for a in load_gltf(path).animations]
        assert animations == [*ANIMATIONS[kind], name.split("/")[-1]], (kind, animations)
    for kind in KINDS:
        path, _ = next(iter(bakes[kind].values()))
        for clip in ANIMATIONS[kind]:
            times = np.arange(25) / 24
            assert np.array_equal(skinned_vertices(path, clip, times),
                                  skinned_vertices(game_rig(kind), clip, times)), (kind, clip)


def showcase(kind: str) -> str:
    """The preset each rig is shown and played elsewhere by: its species' trot, or the lion's
    walk (the only lion preset) on the bear."""
    species = MAPS[kind]["species"]
    return {"horse": "trot", "lion": "lion/walk"}.get(species, f"{species}/trot")


def probe_times(path: Path, name: str) -> np.ndarray:
    """Keys, the middles between them and a few times at no key (s)."""
    document = load_gltf(path)
    index = [animation.name for animation in document.animations].index(name)
    keys = gltf_key_times(path, index)
    spread = keys[0] + (keys[-1] - keys[0]) * ((np.arange(8) * 0.6180339887 + 0.05) % 1.0)
    return np.concatenate([keys[:3], (keys[:-1] + keys[1:])[3:6] / 2, spread])


def test_three_plays_each_rig_with_every_joint_where_the_tests_reader_puts_it(bakes):
    """three.js (GLTFLoader and AnimationMixer, tests/tools/three_probe.mjs) puts every joint
    of each rig, at keys and between them, within 1 mm of the tests' own reading of the file
    (readers.world_matrices)."""
    node = shutil.which("node")
    assert node, "node is needed for the three.js tests"
    jobs, expected = [], {}
    for kind in KINDS:
        name = showcase(kind)
        path, _ = bakes[kind][name]
        clip = name.split("/")[-1]
        at = probe_times(path, clip)
        jobs.append({"file": str(path), "times": {clip: [float(t) for t in at]}})
        expected[str(path)] = (kind, clip, at)
    done = subprocess.run([node, str(TOOLS / "three_probe.mjs"), json.dumps(jobs)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    for result in json.loads(done.stdout):
        kind, clip, at = expected[result["file"]]
        path = Path(result["file"])
        document = load_gltf(path)
        # three.js names a node as PropertyBinding.sanitizeNodeName does: white space made _,
        # and []:./ dropped (the Biped's "Bip01 Pelvis" is "Bip01_Pelvis").
        joints = {re.sub(r"[\[\]\.:/]", "", re.sub(r"\s", "_", document.nodes[j].name)): j
                  for j in document.skins[0].joints}
        ours = world_matrices(path, clip, at)[..., :3, 3]
        seen = result["positions"][clip]
        worst = max(np.linalg.norm(np.array(pose[name]) - ours[step, joint])
                    for step, pose in enumerate(seen) for name, joint in joints.items())
        assert worst < 1e-3 * FILE_UNITS_PER_M[kind], (kind, worst / FILE_UNITS_PER_M[kind])


@pytest.mark.parametrize("kind", KINDS)
def test_blender_imports_each_rig_and_deforms_its_mesh_where_the_tests_reader_does(bakes,
                                                                                   kind):
    """Blender's glTF importer, playing the baked clip, puts every vertex of the rig's mesh
    within 1 mm of readers.skinned_vertices, at a key and between keys."""
    path, _ = bakes[kind][showcase(kind)]
    clip, unit = showcase(kind).split("/")[-1], FILE_UNITS_PER_M[kind]
    fps = load_gltf(path).animations[-1].extras["fps"]
    frames = [3, 7.5]
    seen = blender_probe(path, fps, frames, "--action", clip, timeout=300)
    (body,) = [shape for shape in seen["shapes"] if shape["armature"]]
    ours = skinned_vertices(path, clip, np.array(frames) / fps)
    for frame, mine in zip(frames, ours):
        x, y, z = np.array(body["posed"][str(frame)]).T
        theirs = np.stack([x, z, -y], axis=1)  # Blender's Z up -> glTF's Y up
        assert np.abs(mine - theirs).max() < 1e-3 * unit, (kind, frame)


@pytest.mark.parametrize("kind", KINDS)
def test_measure_reads_each_rigs_baked_clip_planted_and_on_its_timing(bakes, cli_run,
                                                                      tmp_path, kind):
    """`--measure FILE` with no map reads the rig as --rig does and measures the baked clip on
    its mesh: the feet slide under 1 mm at a horse's size (scaled), and each leg's duty factor
    is the preset's within timing_tolerance."""
    name = showcase(kind)
    path, _ = bakes[kind][name]
    units = ["--rig-units", UNITS[kind]] if UNITS[kind] else []
    report = tmp_path / "measured.json"
    result = cli_run("--measure", path, *units, "--report", report)
    assert result.exit_code == 0, result.stderr
    entry = next(entry for entry in json.loads(report.read_text())["clips"]
                 if entry["clip"] == name.split("/")[-1])
    spec = quadbake.load_gait(name)
    hip = HIP_HEIGHT_M[kind]
    within = timing_tolerance(1.0 / entry["stride_frequency_hz"])
    for leg, timing in zip(LEGS[kind], spec.legs):
        measured = entry["legs"][leg]
        assert measured["max_stance_slip_m"] < SLIDE_SHARE * hip, (leg, measured)
        assert abs(measured["duty_factor"] - timing.duty_factor) < within, (leg, measured)
    print(kind, name, result.stderr.strip())
