"""Rigs and rig maps a user gets wrong, through the command line: each is one line on stderr
naming the file, the key and what was expected, exit 2 and no output file; and what a user may
leave out (a map's tail) or must say (the rig's units) is taken.

The rigs are tests/synthetic_rigs.py's: a 3ds Max Biped-named quadruped with clavicles and
horse links (legs of five, which the leg roles take today), or the same with no names."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import synthetic_rigs
from conftest import validate_gltf
from readers import gltf_document
from synthetic_rigs import quadruped


@pytest.fixture
def biped(tmp_path):
    return synthetic_rigs.write(tmp_path / "biped.glb",
                                quadruped("biped", 5, 5, clavicles_on_neck=True))


def printed_map(cli_run, rig, tmp_path, *extra):
    printed = cli_run("--rig", rig, "--print-rig-map", *extra)
    assert printed.exit_code == 0, printed.stderr
    path = tmp_path / "map.yaml"
    path.write_text(printed.stdout)
    return path, printed.stdout


def one_error(result, out, *words):
    assert result.exit_code == 2, (result.exit_code, result.stderr)
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("quadbake: error: "), result.stderr
    for word in words:
        assert word in lines[0], lines[0]
    assert not out.exists()
    return lines[0]


@pytest.mark.parametrize("family", ["biped", None])
def test_the_printed_map_bakes_the_same_file_as_no_map(tmp_path, cli_run, family):
    """Named (Biped) or not (found by its shape): the printed map, read back, bakes the same
    bytes as the rig read without it."""
    rig = synthetic_rigs.write(tmp_path / "rig.glb",
                               quadruped(family, 5, 5, clavicles_on_neck=family == "biped"))
    path, text = printed_map(cli_run, rig, tmp_path)
    assert ("# name: Bip01 L Thigh is a left thigh" if family else
            "# topology: ends at the ground nearer the tail, left of the midline") in text
    baked = []
    for extra in ([], ["--rig-map", path]):
        out = tmp_path / f"out{len(baked)}.glb"
        result = cli_run("--gait", "walk", "--rig", rig, *extra, "-o", out)
        assert result.exit_code == 0 and "warning" not in result.stderr, result.stderr
        baked.append(out.read_bytes())
    assert baked[0] == baked[1]


@pytest.mark.parametrize("tail", ["", "tail: []", "tail:"])
def test_a_map_may_leave_out_its_tail(tmp_path, cli_run, biped, tail):
    path, text = printed_map(cli_run, biped, tmp_path)
    line = next(line for line in text.splitlines() if line.startswith("tail:"))
    path.write_text(text.replace(line, tail))
    out = tmp_path / "out.glb"
    result = cli_run("--gait", "walk", "--rig", biped, "--rig-map", path, "-o", out)
    assert result.exit_code == 0, result.stderr
    assert out.exists()


def leg_line(text: str, leg: str) -> str:
    return next(line for line in text.splitlines() if line.startswith(f"  {leg}:"))


def chain_of(line: str) -> list[str]:
    return line.split("[", 1)[1].split("]", 1)[0].split(", ")


def with_leg(text: str, leg: str, chain: list[str]) -> str:
    return text.replace(leg_line(text, leg), f"  {leg}: [{', '.join(chain)}]")


def test_map_mistakes_are_one_line_naming_the_key(tmp_path, cli_run, biped):
    path, text = printed_map(cli_run, biped, tmp_path)
    out = tmp_path / "out.glb"
    fore = chain_of(leg_line(text, "front_left"))
    hind = chain_of(leg_line(text, "hind_left"))
    cases = [
        # two legs on one bone
        (with_leg(text, "front_right", fore),
         [f"{path}:", "legs.front_right", "'Bip01 L Clavicle' is legs.front_left's too; "
          "expected each joint in one part"]),
        # a joint named twice in a leg
        (with_leg(text, "front_left", fore + [fore[-1]]),
         ["legs.front_left", "names 'Bip01 L Finger0' twice; expected each joint once"]),
        # a chain that does not run down: a joint of the other hind leg
        (with_leg(text, "hind_left", hind[:2] + ["Bip01 R Foot"] + hind[3:]),
         ["legs.hind_left[2]", "'Bip01 R Foot' does not hang from 'Bip01 L Calf'; a chain "
          "runs from each joint to one below it"]),
        # a chain listed upward
        (with_leg(text, "hind_left", list(reversed(hind))),
         ["legs.hind_left[1]", "'Bip01 L Foot' is above 'Bip01 L Toe0'"]),
        # units the map's reader does not know
        (text.replace("units: m ", "units: inch "),
         ["units", "'inch'; expected the file's length unit: m, cm, mm"]),
    ]
    for broken, words in cases:
        path.write_text(broken)
        one_error(cli_run("--gait", "walk", "--rig", biped, "--rig-map", path, "-o", out),
                  out, *words)


def test_a_leg_that_skips_a_joint_but_runs_down_is_taken(tmp_path, cli_run, biped):
    """The horse link left out: the chain still runs down (the foot hangs from the calf
    through it), so the map is read and the leg baked."""
    path, text = printed_map(cli_run, biped, tmp_path)
    hind = chain_of(leg_line(text, "hind_left"))
    assert hind[2] == "Bip01 L HorseLink"
    path.write_text(with_leg(text, "hind_left", hind[:2] + hind[3:]))
    out = tmp_path / "out.glb"
    result = cli_run("--gait", "walk", "--rig", biped, "--rig-map", path, "-o", out)
    assert result.exit_code == 0, result.stderr


def test_a_foot_with_no_mesh_is_one_line_where_the_contact_is_the_mesh(tmp_path, cli_run):
    rig = synthetic_rigs.write(tmp_path / "bare.glb",
                               quadruped("biped", 5, 5, clavicles_on_neck=True),
                               unskinned=("Bip01 L Finger0",))
    out = tmp_path / "out.glb"
    one_error(cli_run("--gait", "walk", "--rig", rig, "-o", out), out,
              f"{rig}: legs.front_left: no skinned mesh moves front left's last joint (its "
              "foot); expected the mesh skinned to it, or a rig map's `contact: [x, y, z]` "
              "offset")
    # With the contact an offset in the map, the mesh is not needed.
    path, text = printed_map(cli_run, rig, tmp_path)
    path.write_text(text.replace("contact: mesh ", "contact: [0, 0, 0] "))
    assert cli_run("--gait", "walk", "--rig", rig, "--rig-map", path, "-o", out).exit_code == 0


def test_a_leg_renamed_out_of_recognition_and_not_at_the_ground_is_one_line(tmp_path, cli_run):
    """Three legs on the ground and the fourth named as none: one line naming the leg and
    the joints looked at (on main, a rig missing its names was a KeyError)."""
    rig = synthetic_rigs.write(tmp_path / "three.glb", quadruped(
        "biped", 5, 5, clavicles_on_neck=True, legs=("fore_l", "hind_l", "hind_r")))
    out = tmp_path / "out.glb"
    one_error(cli_run("--gait", "walk", "--rig", rig, "-o", out), out,
              f"{rig}: legs.front_right: not found: by name (joints named for it: none) nor "
              "by shape (3 of the leaf joints")
    printed = cli_run("--rig", rig, "--print-rig-map")
    assert printed.exit_code == 0 and "# Not recognised" in printed.stdout
    assert "legs.front_right: not found" in printed.stdout


def animation(path, name="walk"):
    """Each channel of the animation `name`: (node name, path, times, values)."""
    document, accessor = gltf_document(path)
    (clip,) = [a for a in document.animations if a.name == name]
    return {(document.nodes[c.target.node].name, c.target.path):
            (accessor(clip.samplers[c.sampler].input), accessor(clip.samplers[c.sampler].output))
            for c in clip.channels}


@pytest.mark.tools  # the npm tools of tests/tools
def test_a_rig_in_centimetres_is_warned_of_and_baked_at_its_true_size(tmp_path, cli_run):
    """The Biped rig written in centimetres with no scale node reads 46 m tall: one warning
    line naming the fix. Told --rig-units cm (or units: cm in its map), it bakes the clip of
    the rig in metres, keyed in centimetres: every rotation the same, every translation 100
    times the metre file's, the same key times (the gait timed for a 0.46 m hip)."""
    joints = quadruped("biped", 5, 5, clavicles_on_neck=True)
    metres = synthetic_rigs.write(tmp_path / "metres.glb", joints)
    centimetres = synthetic_rigs.write(tmp_path / "centimetres.glb", joints, unit_m=0.01)
    out = tmp_path / "out.glb"
    warned = cli_run("--gait", "walk", "--rig", centimetres, "-o", out)
    assert warned.exit_code == 0
    assert warned.stderr.splitlines()[0] == (
        f"quadbake: warning: {centimetres}: its hip stands 46 m high read with its nodes' "
        "scales; expected 2 cm to 5 m: give --rig-units cm (or units: cm in its rig map) if "
        "it is in centimetres")
    assert "hip height 46 m)" in warned.stderr
    strict = tmp_path / "strict.glb"
    assert cli_run("--gait", "walk", "--rig", centimetres, "--strict",
                   "-o", strict).exit_code == 2
    assert not strict.exists()
    reference = tmp_path / "reference.glb"
    result = cli_run("--gait", "walk", "--rig", metres, "-o", reference)
    assert result.exit_code == 0 and "hip height 0.46 m)" in result.stderr, result.stderr
    told = tmp_path / "told.glb"
    result = cli_run("--gait", "walk", "--rig", centimetres, "--rig-units", "cm", "-o", told)
    assert result.exit_code == 0 and "warning" not in result.stderr, result.stderr
    assert "hip height 0.46 m)" in result.stderr
    path, text = printed_map(cli_run, centimetres, tmp_path, "--rig-units", "cm")
    assert "units: cm " in text
    mapped = tmp_path / "mapped.glb"
    assert cli_run("--gait", "walk", "--rig", centimetres, "--rig-map", path,
                   "-o", mapped).exit_code == 0
    assert mapped.read_bytes() == told.read_bytes()
    (report,) = validate_gltf(told)
    assert (report["errors"], report["warnings"]) == (0, 0), report
    expected, got = animation(reference), animation(told)
    assert expected.keys() == got.keys()
    for key, (times, values) in expected.items():
        assert np.array_equal(got[key][0], times)
        scale = 100.0 if key[1] == "translation" else 1.0
        np.testing.assert_allclose(got[key][1], values * scale, rtol=1e-5, atol=1e-4,
                                   err_msg=str(key))
    # The map and the command line saying different units: one line.
    bad = tmp_path / "bad.glb"
    one_error(cli_run("--gait", "walk", "--rig", centimetres, "--rig-map", path,
                      "--rig-units", "mm", "-o", bad), bad,
              f"{path}: units: --rig-units mm and the map's units: cm disagree")


def test_rig_units_without_a_rig_is_a_usage_error(tmp_path, cli_run):
    out = tmp_path / "out.glb"
    one_error(cli_run("--gait", "walk", "--rig-units", "cm", "-o", out), out,
              "--rig-units is a rig file's unit; expected --rig FILE.glb")


# --- a rig map given anything -----------------------------------------------------------------

from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from quadbake.errors import QuadbakeError  # noqa: E402
from quadbake.inputs import rig_file  # noqa: E402

JOINTS = [name for name, _, _ in quadruped("biped", 5, 5, clavicles_on_neck=True)]
values = st.recursive(
    st.one_of(st.sampled_from(JOINTS), st.none(), st.booleans(), st.integers(-3, 3),
              st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
              st.sampled_from(["mesh", "cm", "m", "horse", "dog", "[", "{"])),
    lambda inner: st.lists(inner, max_size=7) | st.dictionaries(
        st.sampled_from(["front_left", "front_right", "hind_left", "hind_right", "x"]), inner,
        max_size=5), max_leaves=12)
KEYS = ["pelvis", "spine", "neck", "head", "tail", "legs", "contact", "species", "units",
        "other"]


@settings(deadline=None, derandomize=True, database=None, max_examples=60,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(changes=st.dictionaries(st.sampled_from(KEYS), values, max_size=3),
       dropped=st.lists(st.sampled_from(KEYS), max_size=2))
def test_a_rig_map_given_anything_is_read_or_refused_in_a_line(tmp_path_factory, changes,
                                                                dropped):
    """The printed map of the Biped rig, some keys dropped and some given random values: it
    loads, or it is a QuadbakeError (one line, naming the map), never another exception."""
    folder = tmp_path_factory.getbasetemp()
    rig = folder / "rig.glb"
    if not rig.exists():
        synthetic_rigs.write(rig, quadruped("biped", 5, 5, clavicles_on_neck=True))
    document = yaml.safe_load(rig_file.guessed_map(rig))
    for key in dropped:
        document.pop(key, None)
    document.update(changes)
    path = folder / "map.yaml"
    path.write_text(yaml.safe_dump(document))
    try:
        rig_file.load(rig, path)
    except QuadbakeError as error:
        assert "\n" not in str(error)


def test_the_api_and_a_batch_on_two_processes_take_the_rig_units(tmp_path):
    from quadbake import api
    rig = synthetic_rigs.write(tmp_path / "cm.glb", quadruped("biped", 5, 5,
                                                              clavicles_on_neck=True),
                               unit_m=0.01)
    warned = api.bake("walk", skeleton=rig).warnings()
    assert warned[0].startswith(f"{rig}: its hip stands 46 m high")
    assert api.bake("walk", skeleton=rig, rig_units="cm").warnings() == []
    with pytest.raises(QuadbakeError, match="is a rig file's unit"):
        api.bake("walk", rig_units="cm")
    outcomes = api.bake_batch(["walk", "trot"], f"{tmp_path / 'out'}/", skeleton=str(rig),
                              rig_units="cm", jobs=2)
    assert [o.hip_height_m for o in outcomes] == [pytest.approx(0.46)] * 2
    assert all(not o.warnings and not o.errors for o in outcomes)
