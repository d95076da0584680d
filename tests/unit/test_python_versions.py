"""The package runs on Python 3.10 to 3.13: its modules parse as 3.10 and use no later API, and
its runtime dependencies install as binary wheels on each of those versions."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "quadbake"

# Names that Python 3.10 lacks, each with the version that brought it. A module that imports or
# reads one of them fails on 3.10 (sometimes only on the code path that uses it).
NEWER_NAMES = {
    "tomllib": "3.11",
    "wsgiref.types": "3.11",
    "typing.Self": "3.11",
    "typing.LiteralString": "3.11",
    "typing.Never": "3.11",
    "typing.assert_never": "3.11",
    "typing.assert_type": "3.11",
    "typing.reveal_type": "3.11",
    "typing.Required": "3.11",
    "typing.NotRequired": "3.11",
    "typing.TypeVarTuple": "3.11",
    "typing.Unpack": "3.11",
    "typing.dataclass_transform": "3.11",
    "typing.override": "3.12",
    "typing.TypeAliasType": "3.12",
    "ExceptionGroup": "3.11",
    "BaseExceptionGroup": "3.11",
    "datetime.UTC": "3.11",
    "enum.StrEnum": "3.11",
    "enum.ReprEnum": "3.11",
    "enum.verify": "3.11",
    "enum.member": "3.11",
    "enum.nonmember": "3.11",
    "enum.global_enum": "3.11",
    "hashlib.file_digest": "3.11",
    "asyncio.TaskGroup": "3.11",
    "asyncio.timeout": "3.11",
    "asyncio.Runner": "3.11",
    "contextlib.chdir": "3.11",
    "operator.call": "3.11",
    "math.cbrt": "3.11",
    "math.exp2": "3.11",
    "sys.exception": "3.11",
    "itertools.batched": "3.12",
    "sys.monitoring": "3.12",
}
# Methods that 3.10's objects lack: an exception's add_note (3.11), a path's walk (3.12).
NEWER_METHODS = {"add_note": "3.11", "walk": "3.12"}
# Receivers of .walk that are not paths (os.walk is as old as os).
WALK_RECEIVERS = {"os", "ast"}


def _dotted(node: ast.expr) -> str | None:
    """`a.b.c` for an attribute chain on a bare name, else None."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name):
        return None
    parts.append(node.id)
    return ".".join(reversed(parts))


def newer_than_310(source: str, filename: str = "<source>") -> list[str]:
    """Every use of syntax or a name that Python 3.10 lacks, one line each as
    `file:line: name (3.X)`; empty when the source runs on 3.10."""
    try:
        tree = ast.parse(source, filename, feature_version=(3, 10))
    except SyntaxError as error:
        return [f"{filename}:{error.lineno}: {error.msg}"]
    # Names bound by `import x as y` and `from x import y as z`, to their dotted origin; read
    # first, so that a use is resolved wherever its import stands.
    aliases: dict[str, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                aliases[alias.asname or alias.name.split(".")[0]] = (
                    alias.name if alias.asname else alias.name.split(".")[0])
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            for alias in node.names:
                aliases[alias.asname or alias.name] = f"{node.module}.{alias.name}"
    found = []
    for node in ast.walk(tree):
        used: list[str] = []
        if isinstance(node, ast.Import):
            used.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            used.append(node.module)
            used.extend(f"{node.module}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Attribute):
            dotted = _dotted(node)
            if dotted is not None:
                head, _, rest = dotted.partition(".")
                origin = aliases.get(head, head)
                used.append(f"{origin}.{rest}" if rest else origin)
            receiver = _dotted(node.value)
            if node.attr in NEWER_METHODS and receiver not in WALK_RECEIVERS:
                found.append(f"{filename}:{node.lineno}: .{node.attr} "
                             f"({NEWER_METHODS[node.attr]})")
        elif isinstance(node, ast.Name):
            used.append(aliases.get(node.id, node.id))
        for name in used:
            if name in NEWER_NAMES:
                found.append(f"{filename}:{node.lineno}: {name} ({NEWER_NAMES[name]})")
    return found


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*.py")),
                         ids=lambda path: str(path.relative_to(PACKAGE)))
def test_every_module_runs_on_python_310(path):
    assert newer_than_310(path.read_text(), str(path.relative_to(ROOT))) == []


@pytest.mark.parametrize("source, expected", [
    ("import tomllib\n", "tomllib (3.11)"),
    ("from typing import Self\n", "typing.Self (3.11)"),
    ("import typing as t\nx: t.Self\n", "typing.Self (3.11)"),
    ("import datetime\nnow = datetime.datetime.now(datetime.UTC)\n", "datetime.UTC (3.11)"),
    ("from enum import StrEnum as S\n", "enum.StrEnum (3.11)"),
    ("raise ExceptionGroup('x', [])\n", "ExceptionGroup (3.11)"),
    ("try:\n    pass\nexcept* ValueError:\n    pass\n", # 3.10's own parser knows no except* at all.
     "only supported in Python 3.11|invalid syntax"),
    ("import hashlib\nhashlib.file_digest(f, 'sha256')\n", "hashlib.file_digest (3.11)"),
    ("error.add_note('more')\n", ".add_note (3.11)"),
    ("for top, dirs, files in folder.walk():\n    pass\n", ".walk (3.12)"),
    ("type Vector = list[float]\n", "invalid syntax"),
])
def test_the_check_finds_what_310_lacks(source, expected):
    # The check above passes only if it can fail: each snippet breaks on 3.10.
    found = newer_than_310(source)
    # `expected` is one or more alternatives, split at `|`.
    assert found and any(part in found[0] for part in expected.split("|")), found


def test_the_check_passes_what_310_has():
    source = ("import os\nfrom typing import Any\nfor top, dirs, files in os.walk('.'):\n"
              "    pass\nmatch 1:\n    case 1:\n        pass\nx: int | None = None\n"
              "walk = 1\n")
    assert newer_than_310(source) == []


def test_pyproject_states_310_to_313():
    text = (ROOT / "pyproject.toml").read_text()
    assert 'requires-python = ">=3.10"' in text
    for minor in (10, 11, 12, 13):
        assert f'"Programming Language :: Python :: 3.{minor}"' in text


def runtime_dependencies() -> list[str]:
    """The `dependencies` list of pyproject.toml's [project] table. Read with a pattern, since
    tomllib is 3.11's and the tests run on 3.10 too; a TOML array of basic strings is also a
    Python list literal."""
    text = (ROOT / "pyproject.toml").read_text()
    block = re.search(r"^\[project\]$(.*?)^\[", text, re.M | re.S)
    assert block, "pyproject.toml has no [project] table"
    array = re.search(r"^dependencies = (\[.*?\])", block.group(1), re.M | re.S)
    assert array, "[project] has no dependencies list"
    return ast.literal_eval(array.group(1))


def test_runtime_dependencies_are_read():
    names = {re.match(r"[A-Za-z0-9_.-]+", requirement).group(0).lower()
             for requirement in runtime_dependencies()}
    assert {"numpy", "pygltflib", "usd-core", "click", "pyyaml"} <= names


@pytest.mark.network
@pytest.mark.parametrize("version", ["3.10", "3.12", "3.13"])
def test_runtime_dependencies_install_as_wheels(version, tmp_path):
    # pip resolves the dependencies and theirs for that interpreter, wheels only (no builds from
    # source), on this machine's platform; the package registry is reachable here and in CI.
    minor = version.replace(".", "")
    result = subprocess.run(
        [sys.executable, "-m", "pip", "download", "--quiet", "--disable-pip-version-check",
         "--only-binary=:all:", "--python-version", version, "--dest", str(tmp_path),
         *runtime_dependencies()],
        capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    wheels = sorted(path.name for path in tmp_path.iterdir())
    assert all(name.endswith(".whl") for name in wheels), wheels
    # numpy, pyyaml and usd-core have compiled parts: their wheels carry that version's tag.
    for name in ("numpy-", "pyyaml-", "usd_core-"):
        matches = [wheel for wheel in wheels if wheel.lower().startswith(name)]
        assert len(matches) == 1 and f"-cp{minor}-" in matches[0], (name, wheels)
