"""three.js as a consumer (the viewer page's own loader): every bundled preset's glb, loaded in
Node by three's GLTFLoader and played by its AnimationMixer (tests/tools/three_probe.mjs), puts
every joint, the hooves and paws among them, where quadbake's forward kinematics of the clip
played as engines play it puts them, within 1 mm: at keys, between keys and at the clip's
ends."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pytest

from quadbake import export
from quadbake.rig import kinematics, playback

from conftest import ALL_PRESETS, SPECIES_PRESETS, TOOLS, baked, skeleton_for

EVERY_PRESET = ALL_PRESETS + SPECIES_PRESETS


def probe_times(times: np.ndarray) -> np.ndarray:
    """Where to play a clip: its first and last keys, the keys either side of its middle and the
    middle of the spans between them, and 12 times spread over it at no key (a fixed,
    irrational step)."""
    middle = len(times) // 2
    spread = times[0] + (times[-1] - times[0]) * ((np.arange(12) * 0.6180339887 + 0.05) % 1.0)
    return np.concatenate([[times[0], times[-1]], times[middle - 1:middle + 1],
                           (times[middle - 1:middle] + times[middle:middle + 1]) / 2, spread])


@pytest.fixture(scope="module")
def played(tmp_path_factory):
    node = shutil.which("node")
    assert node, "node is needed for the three.js tests"
    assert (TOOLS / "node_modules" / "three").is_dir(), \
        "run `make test`: it installs the npm package three into tests/tools"
    folder = tmp_path_factory.mktemp("three")
    jobs, expected = [], {}
    for name in EVERY_PRESET:
        clip = baked(name).clip
        path = folder / f"{name.replace('/', '_')}.glb"
        export.write(path, skeleton_for(name), [clip])
        at = probe_times(clip.times)
        jobs.append({"file": str(path), "times": {clip.name: [float(t) for t in at]}})
        expected[str(path)] = (name, clip, at)
    done = subprocess.run([node, str(TOOLS / "three_probe.mjs"), json.dumps(jobs)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return {result["file"]: result for result in json.loads(done.stdout)}, expected


@pytest.mark.parametrize("name", EVERY_PRESET)
def test_three_plays_each_preset_with_every_joint_within_a_millimetre(played, name):
    results, expected = played
    (path,) = [path for path, (preset, *_) in expected.items() if preset == name]
    _, clip, at = expected[path]
    result = results[path]
    assert result["animations"] == [clip.name]
    rig = skeleton_for(name)
    positions, _ = kinematics.forward_kinematics(
        rig.parents, *playback.sample(clip.times, clip.local_translations, clip.local_rotations,
                                      at))
    seen = result["positions"][clip.name]
    assert len(seen) == len(at)
    worst = 0.0
    for step, pose in enumerate(seen):
        for joint, joint_name in enumerate(rig.joint_names):
            worst = max(worst, float(np.linalg.norm(np.array(pose[joint_name])
                                                    - positions[step, joint])))
    assert worst < 1e-3, (name, worst)
    # The contacts themselves, named: the hooves or paws, each within 1 mm at every time.
    for leg, joint in enumerate(rig.hoof_joints):
        errors = [np.linalg.norm(np.array(pose[rig.joint_names[joint]]) - positions[step, joint])
                  for step, pose in enumerate(seen)]
        assert max(errors) < 1e-3, (name, rig.joint_names[joint], max(errors))
