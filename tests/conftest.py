"""Shared fixtures: the bundled skeleton, every preset, bakes, the real glTF-Validator, and the
command line (`cli_run`, in this process; SCRIPT, the installed entry point)."""

from __future__ import annotations

import shutil
import signal
import sys
import threading
from contextlib import contextmanager
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from quadbake import cli, pipeline
from quadbake.settings import Settings
from quadbake.inputs import resources
from quadbake.inputs import skeleton_file
from quadbake.rig import skeleton
from quadbake.inputs import gait_file
from quadbake.model import spec

from served import gltf_validator_reports

ROOT = Path(__file__).resolve().parent.parent
# A shell starts a background job (`make test &` in a script) with Ctrl-C ignored, and every
# process the tests start would inherit that. The Ctrl-C tests stand for a user at a terminal:
# they get Python's own handler back, as an interactive shell leaves it.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)
TOOLS = Path(__file__).resolve().parent / "tools"
SCRIPT = Path(sys.executable).parent / "quadbake"  # the console script, installed by `make test`
REFERENCE = yaml.safe_load((ROOT / "quadbake" / "reference" / "horse_gaits.yaml").read_text())
ALL_PRESETS = resources.names(resources.gaits_folder())
# The steady locomotion presets (each loops); the others are sequences and the standing horse.
PRESETS = [name for name in ALL_PRESETS
           if isinstance(gait := gait_file.load(resources.find_gait(name)), spec.GaitSpec)
           and gait.is_steady and gait.speed > 0]
# Every other species' presets, as `<species>/<gait>` (each names its skeleton).
SPECIES_PRESETS = [f"{species}/{name}" for species in resources.species_with_presets()[1:]
                   for name in resources.names(resources.species_folder(species))]
SPECIES_STEADY = [name for name in SPECIES_PRESETS
                  if isinstance(gait := gait_file.load(resources.find_gait(name)), spec.GaitSpec)
                  and gait.is_steady and gait.speed > 0]


def documentation_pages(root: Path = ROOT) -> list[Path]:
    """The README, then the documentation site's pages in the order of mkdocs.yml's nav."""
    nav = yaml.safe_load((root / "mkdocs.yml").read_text())["nav"]
    return [root / "README.md"] + [root / "docs" / page for item in nav
                                   for page in item.values()]


@cache
def horse() -> skeleton.Skeleton:
    return skeleton_file.load(resources.find_skeleton("horse"))


@cache
def skeleton_for(gait: str) -> skeleton.Skeleton:
    """The skeleton a preset (or spec file) is made for: the one it names, else the horse."""
    named = gait_file.load(resources.find_gait(str(gait))).skeleton
    return skeleton_file.load(Path(named)) if named else horse()


@cache
def baked(gait: str, fps: int = 30, cycles: int = 1, root_motion: str = "travel",
          base_layer: bool = False) -> pipeline.BakeResult:
    return pipeline.bake(gait_file.load(resources.find_gait(gait)), skeleton_for(gait),
                     Settings(fps=fps, cycles=cycles, root_motion=root_motion,
                                   base_layer=base_layer))


def baked_spec(gait: str, **settings) -> pipeline.BakeResult:
    """A bake, not cached, of a preset name or spec file, with Settings(**settings), on the
    skeleton it is made for."""
    return pipeline.bake(gait_file.load(resources.find_gait(str(gait))), skeleton_for(str(gait)),
                         Settings(**settings))


def skinned_points(mesh, rig, local_translations, local_rotations):
    """The proxy mesh's vertices (V, 3) posed by linear blend skinning, as every engine skins:
    each vertex taken into each of its joints' rest frames, carried by that joint's posed
    global transform and weighted; the pose (J, 3) and (J, 4) local, as a clip keys it."""
    from quadbake.rig import kinematics, quat
    rest_positions, rest_rotations = skeleton.rest_model_transforms(rig)
    positions, rotations = kinematics.forward_kinematics(
        rig.parents, local_translations[None], local_rotations[None])
    posed = np.zeros_like(mesh.positions)
    for slot in range(mesh.joints.shape[1]):
        joint = mesh.joints[:, slot]
        in_joint = quat.rotate(quat.conjugate(rest_rotations[joint]),
                               mesh.positions - rest_positions[joint])
        moved = positions[0, joint] + quat.rotate(rotations[0, joint], in_joint)
        posed += mesh.weights[:, slot, None] * moved
    return posed


def validate_gltf(*paths: Path) -> list[dict]:
    """Reports of the Khronos glTF-Validator (installed by the Makefile) for each file."""
    node = shutil.which("node")
    assert node, "node is needed for the glTF-Validator (the Makefile installs it with npm)"
    assert (TOOLS / "node_modules" / "gltf-validator").is_dir(), \
        "run `make test`: it installs the npm package gltf-validator into tests/tools"
    return gltf_validator_reports(paths)  # one validator serves the test process


@pytest.fixture
def write_yaml(tmp_path):
    """Write text to a YAML file in a temporary folder and return its path."""
    def write(text: str, name: str = "gait.yaml") -> Path:
        path = tmp_path / name
        path.write_text(text)
        return path
    return write


@pytest.fixture
def cli_run():
    """Run the command line in this process with click's runner: cli_run("--gait", "walk",
    "-o", path) gives click's Result (exit_code, stdout, stderr apart)."""
    def run(*args: str):
        return CliRunner().invoke(cli.main, [str(arg) for arg in args])
    return run


@contextmanager
def running_studio(out: Path, **options):
    """A studio server writing into `out`, serving on a thread of this process; yields its
    Config (its port and token). `options`: more of its Config (rig, rig_units, gait)."""
    from quadbake.studio import server
    config = server.Config(out=str(out), flags=cli.STUDIO_FLAGS, **options)
    http_server, state = server.make_server(config)
    thread = threading.Thread(target=http_server.serve_forever, kwargs={"poll_interval": 0.05},
                              daemon=True)
    thread.start()
    try:
        yield config
    finally:
        http_server.shutdown()
        http_server.server_close()
        state.close()
