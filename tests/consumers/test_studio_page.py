"""quadbake studio's page in headless chromium (tests/tools/studio_page.mjs, as the viewer's
tests drive theirs), served by the studio's server in a thread of this process. A user drags
the stride frequency and the clip's duration follows; changes a duty factor and the footfall
diagram changes; types an out-of-range value and reads the message in the page; saves, and
the command line bakes the saved file to the bytes the page exported. The page asks nothing
of any other host."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib import image

from quadbake.studio import server

from conftest import TOOLS, running_studio


@pytest.fixture
def studio(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    with running_studio(out) as config:
        yield config


def drive(config, folder: Path, steps: list) -> dict:
    node = shutil.which("node")
    assert node and shutil.which("chromium"), "run `make test`: it installs chromium and node"
    done = subprocess.run([node, str(TOOLS / "studio_page.mjs"), server.address(config),
                           str(folder), json.dumps(steps)], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    seen = json.loads(done.stdout.splitlines()[-1])
    assert seen["page_errors"] == [], seen["page_errors"]
    # Quiet, but for chromium's own line on each answer of 400 or 409 (a refused spec or
    # name, which the page shows as it is told).
    refused = re.compile(r"error: Failed to load resource: the server responded with a status "
                         r"of (400|409) ")
    assert [line for line in seen["console"] if not refused.match(line)] == [], seen["console"]
    # Nothing from any other host: every request is to this server.
    own = f"http://127.0.0.1:{config.port}/"
    assert seen["requests"] and all(url.startswith(own) for url in seen["requests"]), \
        seen["requests"]
    return seen


def test_the_panel_has_every_key_with_its_unit_bounds_and_default(studio, tmp_path):
    seen = drive(studio, tmp_path, [{"do": "state", "name": "opened"}])
    opened = seen["states"]["opened"]
    assert opened["error"] is None and opened["clip"]["name"] == "trot"
    controls = {item["key"]: item for item in opened["controls"]}
    for key in ("stride_frequency_hz", "speed_m_s", "body.bounce_m", "head.nod_deg",
                "legs.hind_left.impact_duration", "leg_action.carpus_flex_deg", "cycle"):
        assert key in controls, key
    bounce = controls["body.bounce_m"]
    assert bounce["label"] == "bounce_m (m)"
    assert "Bounds: 0 to 0.3 m" in bounce["title"] and "Default: 0.02" in bounce["title"]
    assert "Bounce: vertical amplitude" in bounce["title"]
    assert controls["stride_frequency_hz"]["label"] == "stride_frequency_hz (strides/s)"
    assert "paper_motion_frequency" not in controls  # the other of two ways to say it
    # The report, the bands and the warnings beside the clip.
    assert opened["report"]["strides"] == 2 and opened["warnings"] == []
    assert any(row["in"] is not None for row in opened["kinematics"])


def test_dragging_the_stride_frequency_changes_the_duration(studio, tmp_path):
    seen = drive(studio, tmp_path, [{"do": "state", "name": "before"},
                                    {"do": "drag", "key": "stride_frequency_hz", "to": 0.6,
                                     "state": "after"}])
    before, after = seen["states"]["before"], seen["states"]["after"]
    frequency = after["spec"]["stride_frequency_hz"]
    assert frequency != 1.5 and after["bakes"] > before["bakes"]
    # Two strides of whole frames: the duration follows the frequency (rounded to a frame).
    assert after["duration"] == pytest.approx(2 / frequency, abs=2 / 30)
    assert after["duration"] == pytest.approx(after["report"]["duration_s"], abs=1e-6)
    assert after["duration"] < before["duration"]


def pixels(path) -> np.ndarray:
    return image.imread(str(path))[..., :3]


def test_a_duty_factor_changes_the_footfall_diagram(studio, tmp_path):
    seen = drive(studio, tmp_path, [
        {"do": "shot", "name": "before", "selector": "#footfalls"},
        {"do": "state", "name": "before"},
        {"do": "type", "key": "legs.hind_left.impact_duration", "value": "0.55",
         "state": "after"},
        {"do": "shot", "name": "after", "selector": "#footfalls"}])
    before, after = seen["states"]["before"], seen["states"]["after"]
    assert after["error"] is None
    assert after["spec"]["legs"]["hind_left"]["impact_duration"] == 0.55
    measured = [state["report"]["legs"]["hind_left"]["duty_factor"] for state in (before, after)]
    assert measured[1] > measured[0] + 0.05
    first, later = pixels(seen["shots"]["before"]), pixels(seen["shots"]["after"])
    # The left hind's row (the top one) is filled longer; the other rows stay as they were.
    changed = np.abs(first - later).max(axis=-1) > 0.05
    rows = changed.any(axis=1)
    assert changed.mean() > 0.005
    assert rows[: first.shape[0] // 3].any()


def test_an_out_of_range_value_is_told_in_the_page(studio, tmp_path):
    seen = drive(studio, tmp_path, [
        {"do": "state", "name": "good"},
        {"do": "type", "key": "legs.hind_left.impact_duration", "value": "1.5", "state": "bad"}])
    good, bad = seen["states"]["good"], seen["states"]["bad"]
    assert bad["problem"].startswith("quadbake: error: ")
    assert "legs.hind_left.impact_duration: 1.5 is out of range" in bad["problem"]
    assert bad["clip"] == good["clip"]  # the last good clip plays on


def test_save_then_the_command_line_bakes_the_exported_bytes(studio, tmp_path, cli_run):
    out = Path(studio.out)
    seen = drive(studio, tmp_path, [
        {"do": "drag", "key": "stride_frequency_hz", "to": 0.4},
        {"do": "type", "key": "legs.front_left.impact_duration", "value": "0.47"},
        {"do": "call", "name": "save", "arg": "tuned.yaml", "state": "saved"},
        {"do": "call", "name": "export", "arg": "tuned.glb", "state": "exported"},
        {"do": "call", "name": "save", "arg": "tuned.yaml", "state": "refused"},
        {"do": "call", "name": "save", "arg": "tuned.yaml", "confirm": True,
         "state": "replaced"}])
    assert seen["states"]["saved"]["written"] == str(out / "tuned.yaml")
    exported = seen["states"]["exported"]
    assert exported["written"] == str(out / "tuned.glb")
    assert "quadbake --gait tuned.yaml --fps 30 --cycles 2 -o tuned.glb" in \
        exported["written_text"]
    # The second save asked first; dismissed, the file stayed; accepted, it was replaced.
    assert len(seen["dialogs"]) == 2 and "exists" in seen["dialogs"][0]
    assert "exists" in seen["states"]["refused"]["problem"]
    result = cli_run("--gait", out / "tuned.yaml", "--fps", "30", "--cycles", "2", "-o",
                     tmp_path / "cli.glb")
    assert result.exit_code == 0, result.stderr
    assert (tmp_path / "cli.glb").read_bytes() == (out / "tuned.glb").read_bytes()
    text = (out / "tuned.yaml").read_text()
    assert "impact_duration: 0.47  # cycle units" in text
    assert sorted(path.name for path in out.iterdir()) == ["tuned.glb", "tuned.yaml"]


def test_a_preset_picked_bakes_at_once(studio, tmp_path):
    seen = drive(studio, tmp_path, [{"do": "pick", "id": "preset", "value": "gallop",
                                     "state": "gallop"},
                                    {"do": "pick", "id": "preset", "value": "dog/trot",
                                     "state": "dog"}])
    assert seen["states"]["gallop"]["clip"]["name"] == "gallop"
    assert seen["states"]["dog"]["report"]["skeleton"] == "dog"


def test_a_head_offset_on_the_top_layer_moves_the_head_and_base_only_shows_the_base(
        studio, tmp_path):
    seen = drive(studio, tmp_path, [
        {"do": "call", "name": "pause", "state": "before"},
        {"do": "pick", "id": "layer-joint", "value": "head"},
        {"do": "click", "selector": "#layer-add"},
        {"do": "type", "key": "user_layer.0.rotate_x", "value": "30", "state": "layered"},
        {"do": "click", "selector": "#base-only", "state": "base"},
        {"do": "click", "selector": "#base-only", "state": "again"}])
    before, layered, base, again = (seen["states"][name] for name in
                                    ("before", "layered", "base", "again"))
    assert layered["error"] is None
    assert layered["spec"]["user_layer"] == [{"joint": "head", "rotate_deg": [30, 0, 0],
                                              "mode": "add", "weight": 1}]
    assert layered["clips"] == ["trot", "trot_base"] and layered["shown"] == 0
    assert layered["time"] == pytest.approx(before["time"], abs=1e-6)
    # The head turns on its joint: a point 40 cm along it (toward the muzzle) moves, by
    # 2 sin(15 deg) x 0.4 m, about 0.2 m, where the joint itself stays.
    assert np.linalg.norm(np.subtract(layered["head"], before["head"])) < 1e-4
    moved = np.linalg.norm(np.subtract(layered["muzzle"], before["muzzle"]))
    assert moved == pytest.approx(2 * np.sin(np.radians(15)) * 0.4, abs=0.01), moved
    # Base only: the procedural layer alone, the head where it was before the offset.
    assert base["shown"] == 1
    assert np.linalg.norm(np.subtract(base["muzzle"], before["muzzle"])) < 1e-4
    assert again["shown"] == 0 and again["muzzle"] == pytest.approx(layered["muzzle"])
