"""The library speaks the library's language (issue 27, item 4).

An error raised through the Python API names the API's arguments: `speed: ...`, never
`--speed: ...`. The command line names the same errors by its flags. One table, cli.FLAGS, says
which flag each argument is; errors.renamed applies it to the arguments a message names.
"""

from __future__ import annotations

import inspect
import re

import pytest

import quadbake
from quadbake import api, cli
from quadbake.errors import QuadbakeError, renamed

from conftest import ROOT

# A command-line flag as a message would print it: --speed, or -o on its own.
FLAG = re.compile(r"(?<![\w-])(--[a-z]|-o\b)")


def raised(call) -> QuadbakeError:
    with pytest.raises(QuadbakeError) as caught:
        call()
    return caught.value


def spec_naming_a_rig(tmp_path) -> str:
    path = tmp_path / "rigged.yaml"
    path.write_text((ROOT / "gaits" / "walk.yaml").read_text() + "skeleton: fox.glb\n")
    return str(path)


# Each case: a call through the API, and the start of the line its error prints.
CASES = {
    "speed too high": (lambda tmp_path: quadbake.bake("walk", speed=30),
                       "speed: 30 m/s is out of range; expected"),
    "speed too low": (lambda tmp_path: quadbake.bake(speed=0.01),
                      "speed: 0.01 m/s is out of range; expected"),
    "several speeds and no gait": (
        lambda tmp_path: quadbake.bake_batch(None, str(tmp_path / "out.glb"), speed=[2, 3]),
        "speed: several speeds make a family of one gait; expected `gaits`"),
    "no gait": (lambda tmp_path: quadbake.bake_batch(None, str(tmp_path / "out.glb")),
                "gaits: missing; expected a preset name"),
    "a map without a rig": (
        lambda tmp_path: quadbake.load_skeleton("horse", rig_map=tmp_path / "map.yaml"),
        'rig_map: maps a rig\'s joints; expected `skeleton="FILE.glb"` beside it'),
    "a unit without a rig": (
        lambda tmp_path: quadbake.load_skeleton("horse", rig_units="cm"),
        'rig_units: is a rig file\'s unit; expected `skeleton="FILE.glb"` beside it'),
    "a plot of a rig's clips": (
        lambda tmp_path: quadbake.measure(tmp_path / "fox.glb", plot=str(tmp_path / "p.png"),
                                          rig_map=tmp_path / "map.yaml"),
        "plot: draws clips of quadbake's own joint names; expected no `plot` beside a rig's "
        "file"),
    "a spec naming a rig": (
        lambda tmp_path: quadbake.load_gait(spec_naming_a_rig(tmp_path)),
        "skeleton: 'fox.glb' is a rig; a spec names a skeleton template (a rig is given to "
        'the bake: `skeleton="FILE.glb"`)'),
    "an empty folder of gaits": (
        lambda tmp_path: quadbake.bake_batch([str(tmp_path)], str(tmp_path / "out.glb")),
        "gaits: holds no .yaml gait specs"),
    "one name twice in a file": (
        lambda tmp_path: quadbake.bake_batch(["walk", "walk"], str(tmp_path / "out.glb")),
        "gaits: two animations in one file would both be named walk"),
    "a bad fps": (lambda tmp_path: quadbake.bake("walk", fps=0), "fps: 0 is out of range"),
    "a bad tolerance": (lambda tmp_path: quadbake.bake_batch("walk", str(tmp_path / "o.bvh"),
                                                             tolerance_mm=1.0),
                        "tolerance_mm: reduces glTF keys"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_an_api_error_names_the_api_argument_and_no_flag(tmp_path, case):
    call, start = CASES[case]
    error = raised(lambda: call(tmp_path))
    line = str(error)
    assert start in line, line
    assert not FLAG.search(line), line


def test_the_speed_error_is_labelled_by_its_argument_not_a_key():
    error = raised(lambda: quadbake.bake("walk", speed=30))
    assert (error.argument, error.key) == ("speed", None)
    assert str(error).startswith("speed: 30 m/s is out of range")


def test_renamed_turns_each_mention_into_its_flag():
    names = {"fps": "--fps", "rig_units": "--rig-units", 'skeleton="FILE.glb"': "--rig FILE.glb",
             "skeleton": "--skeleton"}
    assert renamed("a higher `fps` holds them closer", names) == \
        "a higher --fps holds them closer"
    assert renamed('give `rig_units="cm"` (or units: cm)', names) == \
        "give --rig-units cm (or units: cm)"
    assert renamed('expected `skeleton="FILE.glb"` beside it', names) == \
        "expected --rig FILE.glb beside it"
    assert renamed('give `skeleton="dog"`', names) == "give --skeleton dog"
    # What is no argument stays as written: a joint called `spine`, a path with backticks.
    assert renamed("joint `spine` in `a b`.glb and `fps", names) == \
        "joint `spine` in `a b`.glb and `fps"


def test_an_error_renames_its_label_and_its_message_only_when_asked():
    error = QuadbakeError("has no effect (or `seconds`)", file="walk.yaml", argument="cycles")
    assert str(error) == "walk.yaml: cycles: has no effect (or `seconds`)"
    assert error.one_line(cli.FLAGS) == "walk.yaml: --cycles: has no effect (or --seconds)"
    # A key in a file is the file's word, not an argument: it stays.
    keyed = QuadbakeError("`rig_units=\"mm\"` and the map's units: cm disagree", file="m.yaml",
                          key="units")
    assert keyed.one_line(cli.FLAGS) == \
        "m.yaml: units: --rig-units mm and the map's units: cm disagree"


# The API's arguments the command line has no flag for: a callback, and the API's own
# choices that the command line makes by other means.
NO_FLAG = {"on_outcome", "species", "frames_only", "path", "format", "argument_names"}


@pytest.mark.parametrize("function", [api.bake, api.bake_batch, api.measure, api.view,
                                      api.load_gait, api.load_skeleton])
def test_every_api_argument_has_a_flag_that_the_command_takes(function):
    options = {option for parameter in cli.main.params for option in parameter.opts}
    for name in inspect.signature(function).parameters:
        if name in NO_FLAG:
            continue
        assert name in cli.FLAGS, f"{function.__name__}({name}=) has no entry in cli.FLAGS"
        assert cli.FLAGS[name].split()[0] in options, cli.FLAGS[name]


def test_every_flag_in_the_table_is_an_option_of_the_command():
    options = {option for parameter in cli.main.params for option in parameter.opts}
    for name, flag in cli.FLAGS.items():
        assert flag.split()[0] in options, (name, flag)
