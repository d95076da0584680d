"""Writers, picked by output suffix. Each knows its format, the Clip and the Skeleton, nothing
else; a writer's module is imported only when that format is written."""

from __future__ import annotations

import importlib
from pathlib import Path

from ..clip import Clip
from ..errors import QuadbakeError
from ..skeleton import Skeleton

# suffix -> (module, whether the format holds several clips in one file)
WRITERS = {
    "glb": ("quadbake.export.gltf", True),
    "gltf": ("quadbake.export.gltf", True),
}


def format_of(path: Path) -> str:
    """The format named by a path's suffix, or a QuadbakeError listing the known ones."""
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in WRITERS:
        known = ", ".join(f".{name}" for name in WRITERS)
        raise QuadbakeError(f"unknown output format {path.suffix or '(no suffix)'!r}; "
                            f"expected one of {known}", file=str(path))
    return suffix


def write(path: Path, skeleton: Skeleton, clips: list[Clip]) -> None:
    """Write clips of one skeleton to `path` in the format its suffix names (atomically)."""
    module_name, holds_several = WRITERS[format_of(path)]
    if len(clips) > 1 and not holds_several:
        raise QuadbakeError(f"holds one clip per file; give a folder for {len(clips)} clips",
                            file=str(path))
    importlib.import_module(module_name).write(path, skeleton, clips)
