"""The published horse gait figures bundled with quadbake (reference/horse_gaits.yaml)."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import yaml

FILE = Path(__file__).resolve().parent.parent / "reference" / "horse_gaits.yaml"


@cache
def published() -> dict:
    return yaml.safe_load(FILE.read_text(encoding="utf-8"))


def gait(name: str) -> dict:
    """A gait's published block; `<gait>_left` is its right-lead block mirrored."""
    gaits = published()["gaits"]
    if name in gaits:
        return gaits[name]
    if name.endswith("_left") and name[:-5] in gaits:
        block = dict(gaits[name[:-5]])
        if isinstance(block.get("sequence"), list):
            block["sequence"] = _mirror(block["sequence"])
        return block
    return {}


def _mirror(sequence):
    if isinstance(sequence, list):
        return [_mirror(item) for item in sequence]
    return {"L": "R", "R": "L"}[sequence[0]] + sequence[1:]
