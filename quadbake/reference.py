"""The published horse gait figures bundled with quadbake (reference/horse_gaits.yaml), and the
scaling laws it cites."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import yaml

FILE = Path(__file__).resolve().parent / "reference" / "horse_gaits.yaml"
GRAVITY = 9.81  # m/s^2, for Froude numbers
# Stride length from the Froude number (Alexander 1976, the file's scaling.stride_vs_speed):
# stride / hip height = 2.3 * Froude^0.3.
STRIDE_LAW_GAIN = 2.3
STRIDE_LAW_POWER = 0.3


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


def stride_length(froude: float, hip_height: float) -> float:
    """Metres per stride at a Froude number, by the stride-length law."""
    return STRIDE_LAW_GAIN * hip_height * froude ** STRIDE_LAW_POWER
