"""Bundled presets and skeletons, found by name from a checkout or an installed wheel."""

from __future__ import annotations

from pathlib import Path

from ..errors import QuadbakeError

_PACKAGE = Path(__file__).resolve().parent.parent


def gaits_folder() -> Path:
    """The bundled presets: inside the package when installed from a wheel (the build copies
    the top-level gaits/ there), else the checkout's gaits/ beside the package."""
    inside = _PACKAGE / "gaits"
    return inside if inside.is_dir() else _PACKAGE.parent / "gaits"


def skeletons_folder() -> Path:
    return _PACKAGE / "skeletons"


def names(folder: Path) -> list[str]:
    return sorted(path.stem for path in folder.glob("*.yaml"))


def find(name_or_path: str, folder: Path, what: str) -> Path:
    """A path as given if it exists, else the bundled `<name>.yaml` in `folder`."""
    path = Path(name_or_path)
    if path.exists():
        return path
    bundled = folder / f"{name_or_path}.yaml"
    if path.name == name_or_path and bundled.is_file():
        return bundled
    raise QuadbakeError(f"no such file, and no bundled {what} of that name; bundled: "
                        f"{', '.join(names(folder)) or '(none)'}", file=name_or_path,
                        argument=what)


def find_gait(name_or_path: str) -> Path:
    return find(name_or_path, gaits_folder(), "gait")


def find_skeleton(name_or_path: str) -> Path:
    return find(name_or_path, skeletons_folder(), "skeleton")
