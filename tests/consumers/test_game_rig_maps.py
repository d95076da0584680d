"""The five game rigs of tests/game_rigs.py (built in Blender's bpy, exported by its glTF
exporter), read without a map: --print-rig-map finds each leg as the rig was designed
(game_rigs.LEGS, written by hand beside the build script), says why on every line, and the fox,
written in centimetres with no scale node, is warned of. The legs' lengths the leg roles do not
take yet (2 to 4 joints) are tested here through the printed map, not a bake; the Biped horse's
(6 and 5) bakes, and its printed map bakes the same bytes."""

from __future__ import annotations

import pytest
import yaml

from game_rigs import HIP_HEIGHT_M, KINDS, LEGS, game_rig
from quadbake.rig.legs import LEG_NAMES


@pytest.mark.parametrize("kind", KINDS)
def test_each_game_rig_is_mapped_as_it_was_built(cli_run, kind):
    printed = cli_run("--rig", game_rig(kind), "--print-rig-map")
    assert printed.exit_code == 0, printed.stderr
    lines = printed.stdout.splitlines()
    assert all("#" in line for line in lines), printed.stdout
    read = yaml.safe_load(printed.stdout)
    assert {leg: tuple(read["legs"][leg]) for leg in LEG_NAMES} == LEGS[kind]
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
