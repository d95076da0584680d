"""The five game rigs of tests/game_rigs.py (built in Blender's bpy, exported by its glTF
exporter), read without a map: --print-rig-map finds each leg as the rig was designed
(game_rigs.LEGS, written by hand beside the build script), says why on every line, and the fox,
written in centimetres with no scale node, is warned of. The legs' lengths the leg roles do not
take yet (2 to 4 joints) are tested here through the printed map, not a bake; the Biped horse's
(6 and 5) bakes, and its printed map bakes the same bytes."""

from __future__ import annotations

import pytest
import yaml

from game_rigs import HIP_HEIGHT_M, KINDS, LEGS, MAPS, game_rig
from quadbake.rig.legs import LEG_NAMES


@pytest.mark.parametrize("kind", KINDS)
def test_each_game_rig_is_mapped_as_it_was_built(cli_run, kind):
    printed = cli_run("--rig", game_rig(kind), "--print-rig-map")
    assert printed.exit_code == 0, printed.stderr
    lines = printed.stdout.splitlines()
    assert all("#" in line for line in lines), printed.stdout
    read = yaml.safe_load(printed.stdout)
    assert {leg: tuple(read["legs"][leg]) for leg in LEG_NAMES} == LEGS[kind]
    assert {key: read[key] for key in MAPS[kind]} == MAPS[kind]
    for leg in LEG_NAMES:
        line = next(line for line in lines if line.startswith(f"  {leg}:"))
        side = leg.split("_")[1]
        assert f"# name: {LEGS[kind][leg][0]} is a {side} " in line, line
    assert read["tail"] and read["neck"] and read["spine"]
    units = next(line for line in lines if line.startswith("units:"))
    if kind == "fox":  # 0.38 m at the hip, in centimetres with no scale node: 38 m read so
        assert "its hip stands 38 m high" in units and "give --rig-units cm" in units, units
        assert HIP_HEIGHT_M[kind] == 0.38
    else:
        assert units.endswith("# default: metres"), units


def test_the_biped_horses_printed_map_bakes_the_same_file(tmp_path, cli_run):
    rig = game_rig("biped")
    printed = cli_run("--rig", rig, "--print-rig-map")
    path = tmp_path / "map.yaml"
    path.write_text(printed.stdout)
    baked = []
    for extra in ([], ["--rig-map", path]):
        out = tmp_path / f"out{len(baked)}.glb"
        result = cli_run("--gait", "walk", "--rig", rig, *extra, "-o", out)
        assert result.exit_code == 0, result.stderr
        assert "hip height 1.32 m)" in result.stderr, result.stderr
        baked.append(out.read_bytes())
    assert baked[0] == baked[1]


def nameless(source, path):
    """The rig file with every joint renamed j<node>; and the old name of each new one."""
    import pygltflib as gl
    document = gl.GLTF2().load(str(source))
    old = {}
    for number in document.skins[0].joints:
        old[f"j{number}"] = document.nodes[number].name
        document.nodes[number].name = f"j{number}"
    document.save_binary(str(path))
    return old


@pytest.mark.parametrize("kind", KINDS)
def test_each_game_rig_stripped_of_its_names_is_mapped_the_same_by_its_shape(tmp_path, kind):
    """Every joint renamed j<node>: the shape alone (Z-up under a turned armature for the fox,
    a 0.01 armature scale for the Biped) finds every part the names found, and says so."""
    from quadbake.inputs import rig_file
    source = game_rig(kind)
    path = tmp_path / f"{kind}.glb"
    old = nameless(source, path)
    named = rig_file._map(source, None, rig_file._read(source)).parts
    shaped = rig_file._map(path, None, rig_file._read(path))

    def renamed(value):
        if isinstance(value, dict):
            return {key: renamed(item) for key, item in value.items()}
        if isinstance(value, list):
            return [old[name] for name in value]
        return old[value]
    assert renamed(shaped.parts) == named
    assert all(shaped.reasons[f"legs.{leg}"].startswith("topology: ") for leg in LEG_NAMES)
