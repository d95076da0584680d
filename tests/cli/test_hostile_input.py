"""Hostile input, property-based (hypothesis): every key of a gait spec, of the animator's layer
and of a sequence, and every option of the command line, given random values of random types
(huge, tiny, negative, zero, NaN, infinities, text, lists, mappings, keys over time at odd
times, booleans, null, and raw YAML that only a hand could write), as a user out to break the
tool would. Whatever comes in, the command line, run in this process:

- never shows a traceback: it exits 0 or 2, and exit 2 is exactly one line on stderr,
  `quadbake: error: ...`;
- leaves nothing behind when it fails (no file, no `.partial` temporary), and nothing but what
  it wrote when it succeeds;
- writes no NaN or infinity: every float32 accessor of a glTF, every JSON number, every BVH
  number and every number of a USD text file is finite.

The keys come from the spec's own schema (gait_file.SCHEMA, made from model/parameters.py), so
a new key is probed without editing this file. Runs are deterministic (derandomize) and bounded
for CI: a value that would only make a long clip (a slow stride, many seconds or cycles) is
drawn small, while values out of range, however large, are drawn as they come: those must be
refused at once.
"""

from __future__ import annotations

import base64
import copy
import json
import os
import re
import struct
import tempfile
import traceback
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner
from hypothesis import (HealthCheck, Phase, event, example, given, reject, settings,
                        strategies as st)
from hypothesis.configuration import set_hypothesis_home_dir

from quadbake import cli
from quadbake.inputs import gait_file
from quadbake.inputs.yaml_reader import Field, Section
from quadbake.model.parameters import PARAMETERS
from quadbake.settings import CYCLES_RANGE, FPS_RANGE, LONGEST_S

from conftest import ROOT

# Hypothesis keeps its caches (unicode tables, the constants it reads from the source) out of
# the checkout; with no example database (database=None below) nothing else is stored.
set_hypothesis_home_dir(Path(tempfile.gettempdir()) / "quadbake-hypothesis")
# QUADBAKE_HOSTILE_SCALE=20 runs twenty times the examples (and other ones), to search deeper
# than CI's time allows.
SCALE = int(os.environ.get("QUADBAKE_HOSTILE_SCALE", "1"))
HOSTILE = settings(deadline=None, derandomize=True, database=None, print_blob=False,
                   suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                          HealthCheck.filter_too_much])
SPEC_NAME = "hostile.yaml"

# --- what the command line must do with anything ------------------------------------------------


# Tracebacks these tests found outside input validation, fixed since, would be listed here as
# (exception, file, function) of the frame that raised -> what sets it off, and pinned below; the
# three found (a hoof never down, a stride of minutes, a blend of no time) are fixed, and the
# tests below hold them fixed.
KNOWN_BUGS: dict[tuple[str, str, str], str] = {}


# Warnings Python shows on stderr, from outside input validation (file, message) -> what sets
# it off: left out of the check (none today).
KNOWN_WARNINGS: dict[tuple[str, str], str] = {}


def shown_warnings(caught) -> list[str]:
    """The warnings a run of the command would show on stderr, less KNOWN_WARNINGS."""
    def place(filename: str) -> str:
        path = Path(filename).resolve()
        return path.relative_to(ROOT).as_posix() if path.is_relative_to(ROOT) else filename
    return [f"{place(w.filename)}:{w.lineno}: {w.category.__name__}: {w.message}"
            for w in caught
            if not issubclass(w.category, (DeprecationWarning, PendingDeprecationWarning))
            and (place(w.filename), str(w.message)) not in KNOWN_WARNINGS]


def known_bug(result) -> str | None:
    """The KNOWN_BUGS entry of the traceback a run ended with, if any."""
    if result.exception is None or isinstance(result.exception, SystemExit):
        return None
    frame = traceback.extract_tb(result.exc_info[2])[-1]
    place = Path(frame.filename).resolve().relative_to(ROOT).as_posix() \
        if Path(frame.filename).resolve().is_relative_to(ROOT) else frame.filename
    return KNOWN_BUGS.get((type(result.exception).__name__, place, frame.name))


def run_cli(args: list[str], folder: Path):
    """The command line in this process; then the properties every run must have, whatever it
    was given. `folder` holds nothing before the run but what the run may write."""
    with warnings.catch_warnings(record=True) as caught:
        # Python warns on stderr, once a place, where a run of the command would show them.
        warnings.simplefilter("always")
        result = CliRunner().invoke(cli.main, [str(arg) for arg in args])
    if known_bug(result):
        reject()
    shown = shown_warnings(caught)
    assert not shown, (args, shown)
    trace = "".join(traceback.format_exception(*result.exc_info)) if result.exc_info and not \
        isinstance(result.exception, SystemExit) else ""
    assert result.exit_code in (0, 2), f"exit {result.exit_code} for {args!r}\n{trace}" \
                                       f"{result.stderr}"
    assert "Traceback" not in result.stderr, (args, result.stderr)
    assert result.stdout == "", (args, result.stdout)
    event(f"exit {result.exit_code}")  # --hypothesis-show-statistics: how many reached a bake
    lines = result.stderr.splitlines()
    left = sorted(path for path in folder.rglob("*") if not path.is_dir())
    assert not [path for path in left if PARTIAL.match(path.name)], (args, left)
    if result.exit_code == 2:
        assert len(lines) == 1 and lines[0].startswith("quadbake: error: "), (args, lines)
        assert left == [], (args, lines, left)
        return result
    assert all(line.startswith("quadbake: ") for line in lines), (args, lines)
    assert left, (args, lines)
    said = " ".join(result.stderr.split())
    for path in left:  # each file is one the summary says it wrote
        assert " ".join(path.name.split()) in said, (args, path, lines)
        assert_finite(path)
    return result


# The temporary a write goes to before its rename (files.write_atomically):
# `.<stem>.<process id>-<count>-<8 hex digits>.partial<suffix>`.
PARTIAL = re.compile(r"\..*\.\d+-\d+-[0-9a-f]{8}\.partial", re.S)


def assert_finite(path: Path) -> None:
    """Every number the file holds is finite (glTF: its JSON and float32 accessors; BVH: every
    number; USD text: no nan or inf token)."""
    data = path.read_bytes()
    if data[:4] == b"glTF":
        _, _, total = struct.unpack_from("<4sII", data, 0)
        assert total == len(data), path
        length, kind = struct.unpack_from("<I4s", data, 12)
        assert kind == b"JSON", path
        document = _strict_json(data[20:20 + length], path)
        start = 20 + length
        binary = b""
        if start < len(data):
            size, kind = struct.unpack_from("<I4s", data, start)
            assert kind == b"BIN\0", path
            binary = data[start + 8:start + 8 + size]
        _assert_finite_accessors(document, binary, path)
    elif data[:1] == b"{":
        document = _strict_json(data, path)
        uri = document["buffers"][0]["uri"]
        assert uri.startswith("data:"), path
        _assert_finite_accessors(document, base64.b64decode(uri.split(",", 1)[1]), path)
    elif data.startswith(b"HIERARCHY"):
        tokens = data.decode("utf-8").split()
        numbers = [float(token) for token in tokens if _is_number(token)]
        assert numbers and np.isfinite(numbers).all(), path
    elif data.startswith(b"#usda"):
        assert not re.search(rb"(?i)\b(nan|inf|infinity)\b", data), path
    else:  # usdc, usdz: binary crates, read by the consumer tests
        assert data[:8] == b"PXR-USDC" or data[:2] == b"PK", (path, data[:16])


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def _strict_json(text: bytes, path: Path) -> dict:
    def refuse(constant: str):
        raise AssertionError(f"{path}: JSON holds {constant}")
    return json.loads(text, parse_constant=refuse)


def _assert_finite_accessors(document: dict, binary: bytes, path: Path) -> None:
    widths = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
    floats = [accessor for accessor in document["accessors"] if accessor["componentType"] == 5126]
    assert floats, path
    for index, accessor in enumerate(floats):
        view = document["bufferViews"][accessor["bufferView"]]
        width = widths[accessor["type"]]
        start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
        values = np.frombuffer(binary, dtype="<f4", count=accessor["count"] * width,
                               offset=start)
        assert np.isfinite(values).all(), f"{path}: float accessor {index} holds " \
                                          f"{values[~np.isfinite(values)][:3]}"


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    """A fresh empty folder per example, removed after it (tmp_path is one per test, and a
    hypothesis test runs many examples)."""
    base = tmp_path_factory.mktemp("hostile")

    def make():
        return tempfile.TemporaryDirectory(dir=base)
    return make


# --- hostile values -----------------------------------------------------------------------------

NAN, INF = float("nan"), float("inf")
# Numbers at the edges: zeros, the smallest and largest floats (and float32's), integers past
# float64 (10**400 cannot be converted to a float at all), NaN and infinities.
EDGE_NUMBERS = [0, 0.0, -0.0, 1, -1, 0.5, -0.5, 2, 1e-300, -1e-300, 5e-324, 1e-45, 1e-12,
                3.4e38, 3.5e38, -3.5e38, 1e39, 1e300, -1e300, 1.7976931348623157e308,
                2 ** 31, 2 ** 53 + 1, 2 ** 63, 2 ** 64, -(2 ** 63), 10 ** 400, -(10 ** 400),
                NAN, INF, -INF]
# Text a spec could be given: numbers YAML 1.1 reads as text, names of things that exist, the
# spec's own file, paths that go nowhere or too far.
EDGE_STRINGS = ["", " ", "nan", ".nan", ".inf", "-.inf", "inf", "1e400", "-1e400", "1e-400",
                "1e3", "0x10", "1_000", "12:30:00", "2001-12-14", "yes", "no", "~", "null",
                "true", "add", "replace", "head", "root", "hind_hoof_l", "walk", "trot",
                "stand", "walk_trot_canter", SPEC_NAME, f"./{SPEC_NAME}", "../", ".", "/",
                "gaits/", "no_such_gait", "a" * 300, "é€𝄞", "\t", "line\nbreak", "-" * 3]
numbers = st.one_of(st.sampled_from(EDGE_NUMBERS), st.integers(), st.floats(),
                    st.floats(-1000, 1000), st.integers(-1000, 1000))
strings = st.one_of(st.sampled_from(EDGE_STRINGS), st.text(max_size=12))
scalars = st.one_of(numbers, strings, st.booleans(), st.none())
anything = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4),
    st.dictionaries(st.one_of(strings, numbers, st.booleans()), inner, max_size=4)),
    max_leaves=8)


@dataclass(frozen=True)
class InRange:
    """A value the key accepts, chosen by fractions 0..1 of its range (mapped in `resolve`,
    which knows the key): so that hostile draws also reach the bake, and values at the very
    edges of a range meet it."""

    fractions: tuple[float, ...]


@dataclass(frozen=True)
class Keyed:
    """Keys over time, {seconds: value}, at odd times and with any values."""

    entries: tuple[tuple[object, object], ...]


@dataclass(frozen=True)
class Raw:
    """YAML text, spliced in as written: what no dump of a value would give."""

    text: str


fractions = st.tuples(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1)).map(InRange)
# Key times: short clips (the last key is the clip's length), and times no clip may have.
times = st.one_of(st.floats(0, 5), st.integers(0, 5),
                  st.sampled_from([-1, -0.0, -1e-300, LONGEST_S + 0.5, 1e6, 1e300, 10 ** 400,
                                   NAN, INF, -INF, "x", "", "1e400", "0.5", " 2 ", True, None]))
keyed = st.lists(st.tuples(times, st.one_of(fractions, numbers, scalars)), max_size=4).map(
    lambda entries: Keyed(tuple(entries)))
RAW_YAML = [".nan", ".NaN", ".inf", "-.inf", "+.inf", ".Inf", "1e400", "1.0e+400", "-1.0e+400",
            "1.0e-400", "0x7fffffffffffffffffff", "0o17", "0b101", "1_0", "190:20:30",
            "2001-12-14", "2001-12-14t21:59:43.10-05:00", "@@5000 nines@@", "-@@5000 nines@@",
            "!!binary aGVsbG8=", "!!python/tuple [1, 2]", "!!float nan", "!!float 1",
            "!!int 1.5", "!!str 1", "!!bool 1", "!!null 0", "!!set {a, b}",
            "!!omap [a: 1, b: 2]", "!!timestamp 2001-12-14", "&a [*a]", "&b {x: *b}",
            "*undefined", "{1: a, 1: b}", "{0: 1, 0.0: 2}", "{? [1, 2] : 3}", "{? {a: 1} : 2}",
            "[", "{", "'unterminated", '"\\x00"', '"\\uD800"', "!!merge <<", "<<: {a: 1}",
            "{<<: {speed_m_s: 1}}", "@reserved", "`reserved", "%TAG", "? complex",
            "@@nested 500 deep@@", "@@nested 2000 deep@@", "@@a billion laughs@@",
            "{0: 1, 1e6: 2}", "{.nan: 1}", "{-.inf: 1}", "{1e400: 1}", "{~: 1}", "{true: 1}",
            "{0: .nan}", "{0: 1, 2001-12-14: 2}", "{}", "[]", "''", "~", "!!str", "-", "- 1"]
# Long snippets by name (hypothesis prints its strategies and examples).
LONG_YAML = {"@@5000 nines@@": "9" * 5000, "@@nested 500 deep@@": "[" * 500 + "]" * 500,
             "@@nested 2000 deep@@": "[" * 2000 + "]" * 2000,
             "@@a billion laughs@@": "[" + ", ".join(
                 [f"&l0 [{', '.join(['lol'] * 9)}]"]
                 + [f"&l{level} [{', '.join([f'*l{level - 1}'] * 9)}]" for level in range(1, 9)])
             + "]"}
raw = st.sampled_from(RAW_YAML).map(Raw)
values = st.one_of(fractions, anything, keyed, raw)


# --- the documents and their keys ---------------------------------------------------------------

LAYER = [{"joint": "head", "rotate_deg": [-5, 0, 0], "translate_m": [0, 0, 0], "mode": "add",
          "weight": 0.5}]
GAIT = {**yaml.safe_load((ROOT / "gaits" / "walk.yaml").read_text()), "user_layer": LAYER}
SEQUENCE = {"name": "hostile_sequence",
            "sequence": [{"gait": "walk", "seconds": 1}, {"gait": "trot", "seconds": 1,
                                                          "blend": 0.5}],
            "user_layer": LAYER}
# A key that lengthens the clip (a slow stride, a long gait of a sequence): its values in range
# are drawn from, or clamped into, this part of it, so that a bake stays short (a value out of
# range is given as it comes, and must be refused at once).
CLIP_LENGTH = {"stride_frequency_hz": (0.2, 5.0), "paper_motion_frequency": (1.3, 30.0),
               "seconds": (0.05, 3.0)}
# The other of two keys for one number (stride_frequency_hz, paper_motion_frequency): removed
# where one is set, so that the one set can be read.
ALTERNATIVE = {first.key: second.key for first in PARAMETERS for second in PARAMETERS
               if first.attribute == second.attribute and first.key != second.key}


def schema_keys(section: Section, prefix: tuple = ()) -> list[tuple[tuple, Field | Section]]:
    """(path, member) of every section and field of the spec's schema, depth first."""
    keys = []
    for member in section.members:
        path = prefix + (member.key,)
        keys.append((path, member))
        if isinstance(member, Section):
            keys.extend(schema_keys(member, path))
    return keys


def layer_keys(prefix: tuple) -> list[tuple[tuple, Field | None]]:
    keys = [(prefix, None), (prefix + (0,), None)]
    for name, field in gait_file.LAYER_FIELDS.items():
        keys.append((prefix + (0, name), field))
        if field.kind == "vector3":
            keys.append((prefix + (0, name, 1), Field(name, "number", None, field.unit, "")))
    return keys


KEYS = ([("gait", (), None)]
        + [("gait", path, member) for path, member in schema_keys(gait_file.SCHEMA)]
        + [("gait", path, field) for path, field in layer_keys(("user_layer",))]
        + [("sequence", ("name",), gait_file.NAME), ("sequence", ("sequence",), None),
           ("sequence", ("sequence", 1), None)]
        + [("sequence", ("sequence", index, name), field) for index in (0, 1)
           for name, field in gait_file.SEQUENCE_FIELDS.items()]
        + [("sequence", path, field) for path, field in layer_keys(("user_layer",))[:3]])


def key_id(key) -> str:
    kind, path, _ = key
    return f"{kind}:" + (".".join(str(step) for step in path) or "(document)")


def resolve(value, field: Field | Section | None, key: str):
    """A drawn value as the YAML document holds it: InRange mapped into the key's range, Keyed
    as a mapping, Raw as a placeholder for its text."""
    if isinstance(value, InRange):
        return in_range(value.fractions, field, key)
    if isinstance(value, Keyed):
        resolved = {time: resolve(entry, field, key) for time, entry in value.entries}
        return {time: 0.5 if entry is KEEP else entry for time, entry in resolved.items()}
    if isinstance(value, Raw):
        return PLACEHOLDER
    if key in CLIP_LENGTH and isinstance(value, (int, float)) and not isinstance(value, bool) \
            and field.low < value <= field.high:
        return min(max(value, CLIP_LENGTH[key][0]), CLIP_LENGTH[key][1])
    return value


def in_range(fractions: tuple[float, ...], field: Field | Section | None, key: str):
    if not hasattr(field, "kind"):  # a Field, or a Parameter (the schema's own fields)
        return KEEP  # a section or a list: as it is
    u = fractions[0]
    if field.kind == "string":
        names = field.choices or {"joint": ("head", "neck_1", "root", "hind_hoof_l"),
                                  "gait": ("walk", "trot", "stand")}.get(field.key, ("x",))
        return names[min(int(u * len(names)), len(names) - 1)]
    if field.kind == "vector3":
        return [in_range((f,), Field(field.key, "number", None, "", ""), key)
                for f in fractions]
    low, high = CLIP_LENGTH.get(field.key, (field.low, field.high))
    low = -1000.0 if low is None else low
    high = 1000.0 if high is None else high
    if field.kind == "integer":
        return int(round(low + u * (high - low)))
    return low + u * (high - low)


PLACEHOLDER = "HOSTILE-PLACEHOLDER-9f2c"
KEEP = object()


def document_text(kind: str, path: tuple, value, field) -> str:
    """The document of `kind` with the value at `path` replaced by `value`, as YAML."""
    document = copy.deepcopy(GAIT if kind == "gait" else SEQUENCE)
    resolved = resolve(value, field, path[-1] if path else "")
    if not path:
        document = document if resolved is KEEP else resolved
    elif resolved is not KEEP:
        parent = document
        for step in path[:-1]:
            parent = parent.setdefault(step, {}) if isinstance(parent, dict) else parent[step]
        if isinstance(parent, list) and path[-1] >= len(parent):
            parent.append(resolved)
        else:
            parent[path[-1]] = resolved
        if len(path) == 1 and path[0] in ALTERNATIVE:
            document.pop(ALTERNATIVE[path[0]], None)
    text = yaml.safe_dump(document, sort_keys=False, allow_unicode=True)
    if isinstance(value, Raw):
        snippet = re.sub("@@[^@]*@@", lambda name: LONG_YAML[name[0]], value.text)
        text = text.replace(PLACEHOLDER, snippet)
    return text


def bake_spec(text: str, scratch, *options: str):
    with scratch() as folder:
        folder = Path(folder)
        spec = folder / "spec" / SPEC_NAME
        spec.parent.mkdir()
        spec.write_text(text, encoding="utf-8")
        out = folder / "run" / "out"
        out.mkdir(parents=True)
        return run_cli(["--gait", spec, "-o", out / "x.glb", *options], out.parent)


# --- 1. every key of a spec, given anything -----------------------------------------------------


@pytest.mark.slow  # 15 examples of about 100 keys, each a bake: 60-190 s
@pytest.mark.parametrize("key", KEYS, ids=key_id)
@settings(HOSTILE, max_examples=15 * SCALE)
@given(value=values)
def test_every_spec_key_given_anything_fails_in_one_line_or_bakes_finite_numbers(
        key, value, scratch):
    kind, path, field = key
    bake_spec(document_text(kind, path, value, field), scratch)


KEY = {key_id(key): key for key in KEYS}


# What these tests found, each at the key it was found at (a traceback, or a NaN in the file,
# before the fix named beside it), run on every run.
@settings(HOSTILE, phases=[Phase.explicit])
# An integer past float64 (math.isfinite raised OverflowError): yaml_reader.Reader.number.
@example(key=KEY["gait:speed_m_s"], value=10 ** 400)
@example(key=KEY["gait:body.bounces_per_stride"], value=-(10 ** 400))
@example(key=KEY["gait:user_layer.0.rotate_deg.1"], value=10 ** 400)
# An integer past Python's 4300 digits (ValueError from PyYAML), a date that is none,
# tags no value can be made of: yaml_reader._scalar.
@example(key=KEY["gait:cycle"], value=Raw("@@5000 nines@@"))
@example(key=KEY["gait:legs.hind_left.lift_m"], value=Raw("2001-13-45"))
@example(key=KEY["gait:tail.swing_deg"], value=Raw("!!python/name:os.system"))
@example(key=KEY["gait:body.pitch_deg"], value=Raw("!!bool 1"))
@example(key=KEY["gait:head"], value=Raw("!!timestamp garbage"))
# An alias of the list that holds it (RecursionError), lists nested 500 deep (RecursionError),
# aliases of aliases, 9**9 values from a line (ran for hours): yaml_reader._locate.
@example(key=KEY["gait:body"], value=Raw("&a [*a]"))
@example(key=KEY["gait:spine.wave_lag"], value=Raw("@@nested 500 deep@@"))
@example(key=KEY["gait:user_layer"], value=Raw("@@a billion laughs@@"))
# A sequence naming itself (RecursionError): gait_file._load_sequence reads a gait's root first.
@example(key=KEY["sequence:sequence.1.gait"], value=SPEC_NAME)
# A gait name longer than a file name can be (OSError from pathlib): resources.check_name.
@example(key=KEY["sequence:sequence.0.gait"], value="a" * 300)
# A sequence's name not a name (TypeError: unhashable dict): gait_file reads it as a field.
@example(key=KEY["sequence:name"], value=Keyed(()))
@example(key=KEY["sequence:name"], value=[1])
# A layer moving a joint 1e39 m (inf in the glTF's float32): translate_m within [-100, 100].
@example(key=KEY["gait:user_layer.0.translate_m"], value=[0, 1e39, 0])
@example(key=KEY["gait:user_layer.0.translate_m.1"], value=3.5e38)
# A key with a line break in it (an error of two lines): cli._say.
@example(key=KEY["gait:tail"], value={"line\nbreak": None})
@given(key=st.sampled_from(KEYS), value=values)
def test_what_the_hostile_values_found_stays_fixed(key, value, scratch):
    kind, path, field = key
    bake_spec(document_text(kind, path, value, field), scratch)


def test_every_key_of_the_schema_is_probed():
    """The keys probed are made from the schema: every parameter and every layer and sequence
    field is among them."""
    probed = {path[-1] for _, path, _ in KEYS if path}
    assert {p.key for p in PARAMETERS} <= probed
    assert set(gait_file.LAYER_FIELDS) | set(gait_file.SEQUENCE_FIELDS) <= probed


# --- 2. every option of the command line, given anything ----------------------------------------

# Text an option could be given: numbers in every spelling click might or might not take.
OPTION_TEXT = ["", " ", "nan", "NaN", "inf", "-inf", "+inf", "infinity", "1e400", "-1e400",
               "1e-400", "0", "-0", "0.0", "1", "-1", "3", "3.0", "3e0", "0x3", "1_0",
               " 3 ", "３", "1/2", "true", "none", "--fps", "-", "9" * 400, "1e308",
               "4.9e-324", "glb", "m", "travel"]
option_text = st.one_of(st.sampled_from(OPTION_TEXT), st.text(max_size=10))


def mostly(valid: st.SearchStrategy, hostile: st.SearchStrategy) -> st.SearchStrategy:
    """Valid five times in six: a run given several options still often bakes."""
    return st.integers(0, 5).flatmap(lambda draw: hostile if draw == 0 else valid)


def whole(valid: st.SearchStrategy, low: int, high: int) -> st.SearchStrategy:
    """A whole-number option: valid values; integers out of [low, high], however large (a
    value in range but large would only make a long clip); text."""
    return mostly(valid.map(str), st.one_of(
        st.integers(max_value=low - 1).map(str), st.integers(min_value=high + 1).map(str),
        st.sampled_from([2 ** 31, 2 ** 63, 10 ** 30, -(10 ** 30)]).map(str), option_text))


def real(valid: st.SearchStrategy, out_of_range=lambda value: True) -> st.SearchStrategy:
    """A number option: valid values; floats (NaN, infinities, huge: those out_of_range, where
    a value in range could make a long clip); text."""
    return mostly(valid.map(repr), st.one_of(
        st.floats().filter(lambda value: not value == value or out_of_range(value)).map(repr),
        st.integers().filter(out_of_range).map(str), option_text))


def choice(valid: list[str], hostile: list[str]) -> st.SearchStrategy:
    return mostly(st.sampled_from(valid), st.sampled_from(hostile) | option_text)


OPTIONS = {
    "--fps": whole(st.integers(*FPS_RANGE), *FPS_RANGE),
    # Clips that bake stay short: up to 4 strides, 3 s (at most 5 s at 1000 fps).
    "--cycles": whole(st.integers(1, 4), *CYCLES_RANGE),
    "--seconds": real(st.floats(0.05, 3), lambda value: not 0 < value <= LONGEST_S),
    "--speed": real(st.floats(0.3, 17)),
    "--tolerance": real(st.floats(0.001, 1000)),
    "--jobs": whole(st.integers(1, 256), 1, 256),
    "--root-motion": choice(["travel", "in-place", "pelvis"], ["in_place", "TRAVEL", ""]),
    "--format": choice(["glb", "gltf", "usda", "usdc", "usdz", "bvh"],
                       ["GLB", ".glb", "glb,bvh", "glb,glb", "glb,", ",", " glb", "fbx"]),
    "--bvh-units": choice(["m", "cm"], ["M", "mm", "in"]),
}
# -o: a name in the run's folder, hostile in itself.
stems = mostly(st.sampled_from(["x", "horse", "out/x", "x y"]), st.one_of(
    st.sampled_from(["", ".", "..", " ", "-", "a" * 300, "é€𝄞", "nul\0l", "new/folder/x",
                     "x.glb/", "x.partial", ".x.1.partial", "line\nbreak", "\r"]),
    st.text(st.characters(blacklist_categories=["Cs"], blacklist_characters="/"), max_size=12)))
suffixes = mostly(st.sampled_from([".glb", ".gltf", ".usda", ".usdc", ".usdz", ".bvh", "/"]),
                  st.sampled_from([".GLB", ".Bvh", "", ".fbx", ".json", ".glb.glb", ".glb/",
                                   ".yaml", ".partial.glb"]))
names = st.tuples(stems, suffixes).map("".join)


@pytest.mark.slow  # 500 examples, each a bake: 60 s
@settings(HOSTILE, max_examples=500 * SCALE)
# What this test found (a traceback, or a two-line message, before the fix named beside it).
# A name too long for the system (OSError from pathlib), a NUL in it (ValueError from
# tempfile): resources.check_name.
@example(gait="walk", options={}, name="a" * 300 + ".glb", in_place=False)
@example(gait="walk", options={}, name="nul\0l.glb", in_place=False)
# A control character in a .usdz's name (pxr.Tf.ErrorException): batch.plan refuses it.
@example(gait="walk", options={}, name="\x1f.usdz", in_place=False)
@example(gait="walk", options={"--format": "usdz"}, name="x\x85/", in_place=False)
# A line break in a name (the summary on two lines): cli._say.
@example(gait="walk", options={}, name="\r.glb", in_place=False)
# A standing gait moved to a speed (ZeroDivisionError in model/speed.py): batch.bake_job.
@example(gait="stand", options={"--speed": "1.0"}, name="x.glb", in_place=False)
@given(gait=st.sampled_from(["walk", "trot", "stand", None]),
       options=st.fixed_dictionaries({}, optional=OPTIONS), name=names,
       in_place=st.booleans())
def test_every_option_given_anything_fails_in_one_line_or_writes_finite_numbers(
        gait, options, name, in_place, scratch):
    with scratch() as folder:
        out = Path(folder) / "out"  # a name may climb out of it, by one `..`
        out.mkdir()
        args = (["--gait", gait] if gait else []) + ["-o", f"{out}/{name}"]
        for option, value in options.items():
            args += [option, value]
        run_cli(args + (["--in-place"] if in_place else []), Path(folder))


# --- bugs found outside input validation, fixed and held -------------------------------------


def run_plain(args: list[str]):
    """A run that must exit 0 or 2, with no traceback."""
    result = CliRunner().invoke(cli.main, [str(arg) for arg in args])
    assert result.exit_code in (0, 2) and (result.exception is None
                                           or isinstance(result.exception, SystemExit)), \
        result.exc_info
    return result


WALK = (ROOT / "gaits" / "walk.yaml").read_text()


@pytest.mark.parametrize("spec, options", [
    (None, ["--fps", "1"]),
    (WALK + "user_layer:\n  - joint: root\n    translate_m: [0, 0.3, 0]\n", []),
    (WALK.replace("cycle: 1 ", "cycle: 125 "), []),
], ids=["fps 1", "layer lifting the root", "cycle 125"])
def test_a_hoof_never_down_is_not_a_traceback(tmp_path, spec, options):
    """Found by the properties above: measuring a clip in which a hoof is never down."""
    gait = "walk"
    if spec is not None:
        gait = tmp_path / "hoof.yaml"
        gait.write_text(spec)
    assert run_plain(["--gait", gait, "-o", tmp_path / "x.glb", *options]).exit_code == 0


@pytest.mark.parametrize("frequency", ["0.005", "{0: 0.015625}"])
def test_a_stride_of_minutes_is_refused_by_its_key(tmp_path, frequency):
    """Found by the properties above: a stride longer than the timeline's padding (IndexError);
    strides of over 20 s are now out of range."""
    gait = tmp_path / "slow.yaml"
    gait.write_text(WALK.replace("stride_frequency_hz: 0.9 ",
                                 f"stride_frequency_hz: {frequency} "))
    result = run_plain(["--gait", gait, "-o", tmp_path / "x.glb"])
    assert result.exit_code == 2 and "stride_frequency_hz" in result.stderr
    assert "[0.05, 5]" in result.stderr


def test_a_blend_of_no_time_warns_nothing(tmp_path):
    """Found by the properties above: a blend of 5e-324 s overflowed a division (a Python
    warning on stderr); a blend under a microsecond is a change at once."""
    sequence = tmp_path / "blend.yaml"
    sequence.write_text("sequence:\n  - {gait: walk, seconds: 1}\n"
                        "  - {gait: trot, seconds: 1, blend: 5e-324}\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert run_plain(["--gait", sequence, "-o", tmp_path / "x.glb"]).exit_code == 0
    assert [str(w.message) for w in caught
            if not issubclass(w.category, DeprecationWarning)] == []
