"""The viewer page writer (quadbake/formats/html.py) without a browser: what the page holds, the
three.js it ships against the pinned npm package, and its bad inputs. The page in a real
browser is tests/consumers/test_viewer.py."""

from __future__ import annotations

import base64
import json
import re
import shutil
import subprocess

import pytest

from quadbake import export

from conftest import ROOT, TOOLS, baked, horse

VIEWER = ROOT / "quadbake" / "viewer"


def embedded(page: str) -> tuple[dict, bytes]:
    """The page's JSON and the glTF bytes it holds."""
    data = re.search(r'<script id="quadbake-page" type="application/json">(.*?)</script>',
                     page, re.S).group(1)
    gltf = re.search(r'<script id="quadbake-gltf" type="application/octet-stream">(.*?)'
                     r'</script>', page, re.S).group(1)
    return json.loads(data), base64.b64decode(gltf)


def test_the_page_holds_the_glb_the_gltf_writer_writes_and_the_hooves(tmp_path):
    clips = [baked("walk").clip, baked("trot").clip]
    export.write(tmp_path / "horse.glb", horse(), clips)
    export.write(tmp_path / "horse.html", horse(), clips)
    page = (tmp_path / "horse.html").read_text(encoding="utf-8")
    data, gltf = embedded(page)
    assert gltf == (tmp_path / "horse.glb").read_bytes()
    document = json.loads(gltf[20:20 + int.from_bytes(gltf[12:16], "little")])
    names = [node["name"] for node in document["nodes"]]
    assert {leg: names[item["node"]] for leg, item in data["contacts"].items()} == {
        "front_left": "front_hoof_l", "front_right": "front_hoof_r",
        "hind_left": "hind_hoof_l", "hind_right": "hind_hoof_r"}
    assert [names[node] for node in data["follow"]] == ["root", "pelvis"]


@pytest.mark.tools  # the npm tools of tests/tools
def test_the_page_is_self_contained_and_carries_threes_licence(tmp_path):
    path = tmp_path / "trot.html"
    export.write(path, horse(), [baked("trot").clip])
    page = path.read_text(encoding="utf-8")
    licence = (TOOLS / "node_modules" / "three" / "LICENSE").read_text(encoding="utf-8")
    assert "Permission is hereby granted" in licence and licence.strip() in page
    # No element that loads a file (three's loaders can fetch, but the page hands them bytes:
    # the browser test counts the requests a page makes).
    assert not re.search(r"<(script|link|img|iframe)[^>]*\s(src|href)=", page)
    assert (VIEWER / "three.min.js").read_text(encoding="utf-8") in page
    assert path.stat().st_size < 3_000_000


def test_the_page_is_byte_identical_on_a_second_run(tmp_path):
    for name in ("a.html", "b.html"):
        export.write(tmp_path / name, horse(), [baked("gallop").clip])
    assert (tmp_path / "a.html").read_bytes() == (tmp_path / "b.html").read_bytes()


@pytest.mark.tools  # the npm tools of tests/tools
def test_the_shipped_three_is_what_the_pinned_npm_package_bundles(tmp_path):
    """quadbake/viewer/three.min.js and three.LICENSE, as `make viewer` regenerates them from
    tests/tools' pinned three and esbuild."""
    node = shutil.which("node")
    assert node, "node is needed (the Makefile's npm install brings three and esbuild)"
    pinned = json.loads((TOOLS / "package.json").read_text())["dependencies"]
    installed = json.loads((TOOLS / "node_modules" / "three" / "package.json").read_text())
    assert installed["version"] == pinned["three"]
    subprocess.run([node, str(TOOLS / "bundle_three.mjs"), str(tmp_path)], check=True)
    for name in ("three.min.js", "three.LICENSE", "lil-gui.min.js"):
        assert (tmp_path / name).read_bytes() == (VIEWER / name).read_bytes(), \
            f"quadbake/viewer/{name} is stale: run `make viewer`"


def test_the_shipped_lil_gui_names_its_version_and_licence():
    """quadbake studio's panel: lil-gui as three's examples ship it, an IIFE (its first line
    says which and under what licence; the bundle test above checks the bytes)."""
    text = (VIEWER / "lil-gui.min.js").read_text(encoding="utf-8")
    first = text.split("\n", 1)[0]
    assert first.startswith("// lil-gui 0.") and "MIT licence" in first and "Brower" in first
    assert "var QUADBAKE_GUI=" in text and "</script" not in text.lower()


def test_a_rigs_page_points_at_its_own_hoof_nodes(tmp_path):
    """--rig: the page holds the rig's file (with the new clip) and each leg's contact is the
    rig's last leg joint, its offset in the file's units."""
    from quadbake import api
    rig = tmp_path / "rig.glb"
    export.write(rig, horse(), [baked("walk").clip])
    api.bake("trot", skeleton=str(rig)).save(tmp_path / "rig_trot.html")
    data, gltf = embedded((tmp_path / "rig_trot.html").read_text(encoding="utf-8"))
    document = json.loads(gltf[20:20 + int.from_bytes(gltf[12:16], "little")])
    names = [node["name"] for node in document["nodes"]]
    assert [animation["name"] for animation in document["animations"]] == ["walk", "trot"]
    assert names[data["contacts"]["hind_right"]["node"]] == "hind_hoof_r"
    for item in data["contacts"].values():  # quadbake's hooves are their own contacts
        assert max(map(abs, item["offset"])) < 1e-6
    assert [names[node] for node in data["follow"]] == ["pelvis"]


def test_view_writes_a_page_for_an_embedded_gltf(tmp_path, cli_run):
    source = tmp_path / "walk.gltf"
    export.write(source, horse(), [baked("walk").clip])
    result = cli_run("--view", source, "-o", tmp_path / "walk.html")
    assert result.exit_code == 0, result.stderr
    data, gltf = embedded((tmp_path / "walk.html").read_text(encoding="utf-8"))
    assert gltf == source.read_bytes()
    assert set(data["contacts"]) == {"front_left", "front_right", "hind_left", "hind_right"}


@pytest.mark.parametrize("case, expected", [
    ("missing", "no such file"),
    ("text", "is not a readable glTF file"),
    ("external", "refers to the file 'walk.bin'"),
    ("png", "expected a .html file"),
])
def test_view_refuses_bad_input_in_one_line_and_writes_nothing(tmp_path, cli_run, case,
                                                                expected):
    source = tmp_path / "walk.glb"
    output = tmp_path / ("page.png" if case == "png" else "page.html")
    if case == "text":
        source.write_text("not a glTF file\n")
    elif case in ("external", "png"):
        export.write(tmp_path / "walk.gltf", horse(), [baked("walk").clip])
        document = json.loads((tmp_path / "walk.gltf").read_text())
        document["buffers"][0]["uri"] = "walk.bin"
        source = tmp_path / "external.gltf"
        source.write_text(json.dumps(document))
    result = cli_run("--view", source, "-o", output)
    assert result.exit_code == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("quadbake: error: ") and expected in lines[0]
    assert "Traceback" not in result.stderr
    assert not output.exists()


def test_view_needs_an_output_and_takes_no_bake_options(cli_run, tmp_path):
    for args, expected in ((["--view", "x.glb"], "expected -o FILE.html"),
                           (["--view", "x.glb", "-o", tmp_path / "x.html", "--fps", "60"],
                            "--view takes no --fps")):
        result = cli_run(*args)
        assert result.exit_code == 2 and expected in result.stderr, result.stderr
