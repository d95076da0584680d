"""What the user chose for every bake: sampling and where the forward motion goes. A module of
its own, free of numpy, so that the command line parses and plans before it imports the bake."""

from __future__ import annotations

from dataclasses import dataclass

ROOT_MOTIONS = ("travel", "in_place", "pelvis")


@dataclass(frozen=True)
class Settings:
    """How to sample and where the forward motion goes.

    root_motion: "travel" (the root joint carries it), "in_place" (nothing does; the speed goes
    in the metadata) or "pelvis" (the pelvis carries it, for tools that expect motion on the
    hips). seconds: the clip's length (a steady gait: whole strides nearest it, looping).
    base_layer: also return the procedural base alone.
    """

    fps: int = 30
    cycles: int = 1
    root_motion: str = "travel"
    seconds: float | None = None
    base_layer: bool = False

    def __post_init__(self) -> None:
        if self.root_motion not in ROOT_MOTIONS:
            raise ValueError(f"root_motion {self.root_motion!r}; expected one of {ROOT_MOTIONS}")
