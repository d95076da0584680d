"""The package's layout: no module imports another that imports it back, at any depth and by
any import (at the top, inside a function, or for type checking only)."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "quadbake"


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports() -> dict[str, set[str]]:
    """Each quadbake module and the quadbake modules it imports."""
    modules = {module_name(path): path for path in PACKAGE.rglob("*.py")}
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        found = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                base = package.split(".")
                target = ".".join(base[:len(base) - node.level + 1] if node.level else [])
                target = ".".join(filter(None, [target, node.module or ""])) if node.level \
                    else node.module
                for alias in node.names:
                    whole = f"{target}.{alias.name}"
                    found.add(whole if whole in modules else target)
            elif isinstance(node, ast.Import):
                found.update(alias.name for alias in node.names)
        graph[name] = {other for other in found if other in modules and other != name}
    return graph


def test_no_import_circle_anywhere():
    graph = imports()
    assert "quadbake.pipeline" in graph["quadbake.api"]  # the graph sees function-level imports
    done: set[str] = set()

    def visit(name: str, path: list[str]) -> None:
        for other in graph[name]:
            assert other not in path, " -> ".join(path[path.index(other):] + [other])
            if other not in done:
                visit(other, path + [other])
        done.add(name)

    for name in graph:
        visit(name, [name])


def test_format_code_never_imports_the_model_and_the_model_never_a_format():
    graph = imports()
    for name, imported in graph.items():
        if name.startswith("quadbake.export"):
            assert not any(other.startswith(("quadbake.model", "quadbake.pipeline"))
                           for other in imported), name
        if name.startswith("quadbake.model"):
            assert not any(other.startswith(("quadbake.export", "quadbake.inputs"))
                           for other in imported), name
