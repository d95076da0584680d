"""quadbake's Python API: what the command line does, as functions.

    import quadbake
    result = quadbake.bake("trot", skeleton="horse", fps=60, cycles=2)
    result.report            # what --report writes for the clip, measured on first read
    result.save("trot.glb")  # any format, by suffix: glb, gltf, usda, usdc, usdz, bvh, html
    quadbake.measure("trot.glb")
    quadbake.view("any.glb", "any.html")  # a viewer page for any glTF file

Every problem with an argument or a file is a QuadbakeError naming the file, line and key, or
the argument (`gait`, `fps`, ...). Units: metres, seconds; speeds in m/s.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from . import batch, export, interrupts
from .errors import QuadbakeError
from .inputs import resources
from .settings import Settings, number, whole_number

if TYPE_CHECKING:
    from .model.spec import GaitSpec, Sequence
    from .pipeline import BakeResult
    from .rig.skeleton import Skeleton

# Below a micrometre the glTF's float32 keys could not hold the bound (they resolve about
# 0.5 um at 10 m from the origin).
TOLERANCE_MM_RANGE = (0.001, 1000.0)
JOBS_RANGE = (1, 256)


def load_gait(gait: str | os.PathLike, species: str = "horse") -> GaitSpec | Sequence:
    """A gait spec or a sequence, validated, in code units (m, s, rad, stride fractions): a
    bundled preset's name (`"trot"`, of `species`: `load_gait("trot", "dog")`) or a YAML
    file's path."""
    from .inputs import gait_file
    return gait_file.load(resources.find_gait(os.fspath(gait), species))


def load_skeleton(skeleton: str | os.PathLike = "horse",
                  rig_map: str | os.PathLike | None = None,
                  rig_units: str | None = None) -> Skeleton:
    """A skeleton, validated: a bundled name (`"horse"`), a template's YAML file, or a user's
    rig, a skinned .glb or .gltf file (with `rig_map`, a YAML file naming its joints, where
    they are not quadbake's names; `rig_units`, "m", "cm" or "mm", the file's length unit where
    it is not metres)."""
    from .inputs import rig_file
    return rig_file.load_any(os.fspath(skeleton), None if rig_map is None else os.fspath(rig_map),
                             rig_units)


def bake(gait: str | os.PathLike | GaitSpec | Sequence | None = None,
         skeleton: str | os.PathLike | Skeleton | None = None, *, fps: int = 30, cycles: int = 1,
         seconds: float | None = None, root_motion: str = "travel",
         speed: float | None = None, turn: float | None = None, slope: float | None = None,
         layers: bool = False, rig_map: str | os.PathLike | None = None,
         godot_loop_names: bool = False, rig_units: str | None = None) -> BakeResult:
    """Bake one gait into a clip.

    gait: a preset name, a spec file, or a spec from load_gait; None with a `speed`: the gait
    the skeleton's species uses at that speed. skeleton: a bundled name, a template file, or a Skeleton (None:
    the one the spec names, else the horse); a preset name is that skeleton's species'. fps:
    keys per second. cycles: strides of a steady gait's clip (it loops). seconds: the clip's
    length (a steady gait: the whole strides nearest it). root_motion: "travel", "in_place"
    (or "in-place") or "pelvis". speed (m/s): move the gait there by dynamic similarity.
    turn (deg/s, left +) and slope (deg, uphill +): the gait's turn_deg_s and slope_deg.
    layers: also bake the procedural base alone (`result.base`), to compare with a user_layer.
    A skeleton that is a user's rig (a .glb or .gltf, `rig_map` naming its joints) bakes onto
    its own joints; `.save` writes the rig's file back with the clip added; rig_units ("m",
    "cm", "mm") is the rig file's length unit, where it is not metres. godot_loop_names:
    a looping clip is named `<name>-loop`, which Godot's importer loops.
    Returns a BakeResult: `.clip`, `.base`, `.report`, `.save(path)`.
    """
    from . import pipeline
    from .model import speed as speeds
    from .model.spec import GaitSpec, Sequence
    from .rig.skeleton import Skeleton, hip_height
    settings = Settings(fps=fps, cycles=cycles, seconds=seconds, base_layer=layers,
                        root_motion=str(root_motion).replace("-", "_"),
                        godot_loop_names=godot_loop_names)
    if gait is None and speed is None:
        raise QuadbakeError("missing; expected a preset name, a spec file or a spec, or a "
                            "speed", argument="gait")
    for name, given, what in (("rig_map", rig_map, "maps a rig's joints"),
                              ("rig_units", rig_units, "is a rig file's unit")):
        if given is not None and (skeleton is None or isinstance(skeleton, Skeleton)):
            raise QuadbakeError(f"{what}; expected skeleton= a .glb or .gltf rig beside it",
                                argument=name)
    rig = skeleton if isinstance(skeleton, Skeleton) else (
        None if skeleton is None else load_skeleton(skeleton, rig_map, rig_units))
    if gait is None:
        assert speed is not None  # checked above: a gait or a speed
        moving = rig or load_skeleton()
        gait = speeds.gait_for(speed, hip_height(moving), moving.species)
    spec = gait if isinstance(gait, (GaitSpec, Sequence)) else load_gait(
        gait, rig.species if rig else "horse")
    if rig is None:  # none asked for: the one the spec names
        rig = load_skeleton(spec.skeleton or "horse")
    from .inputs.skeleton_file import fit
    spec = fit(spec, rig)
    spec = speeds.steered(spec, hip_height(rig), speed, turn, slope)
    return pipeline.bake(spec, rig, settings)


def measure(paths: str | os.PathLike | Iterable[str | os.PathLike],
            plot: str | None = None, rig_map: str | os.PathLike | None = None,
            rig_units: str | None = None) -> list[dict]:
    """What `--measure` reports of glTF files (a path or several): one entry per animation
    (duty factors, phases, footfalls, slip, speed, Froude, kinematics), read from the file
    alone by forward kinematics. plot: a PNG (one animation) or a folder ending in "/"
    (`<file>_<clip>.png` each) for footfall diagrams. rig_map: each file is a user's rig
    whose joints the map names (as for `bake(..., rig_map=)`): its own clips, and any
    quadbake wrote onto it, measured on its feet's skinned mesh; an in-place clip against the
    ground speed that best keeps its planted feet planted (`speed_m_s`, `in_place`).
    rig_units: the rig files' length unit where it is not metres, as for `bake`."""
    paths = [paths] if isinstance(paths, (str, os.PathLike)) else list(paths)
    return batch.measure_files([Path(path) for path in paths], plot,
                               None if rig_map is None else Path(os.fspath(rig_map)),
                               rig_units)


def view(gltf_file: str | os.PathLike, output: str | os.PathLike) -> Path:
    """What `--view` writes: a self-contained viewer page (.html) playing every animation of
    any glTF file (a .glb, or a .gltf with its buffers embedded), with the hoof prints and
    footfall diagram where its joints carry quadbake's hoof or paw names and its animations
    quadbake's `extras.footfalls`. Written to a temporary file and renamed. Returns the path."""
    from .formats import html
    from .files import check_folder
    source, path = Path(gltf_file), Path(output)
    resources.check_name(os.fspath(gltf_file), "gltf_file")
    resources.check_name(os.fspath(output), "output")
    if path.suffix.lower() != ".html":
        raise QuadbakeError("expected a .html file for the viewer page", file=str(path),
                            argument="output")
    check_folder(path)
    html.write_view(source, path)
    return path


def bake_batch(gaits: str | os.PathLike | Iterable[str | os.PathLike] | None, output: str,
               *, formats: Iterable[str] | None = None, skeleton: str | None = None,
               fps: int = 30, cycles: int = 1, seconds: float | None = None,
               root_motion: str = "travel", speed: float | Iterable[float] | None = None,
               turn: float | Iterable[float] | None = None,
               slope: float | Iterable[float] | None = None, layers: bool = False,
               tolerance_mm: float | None = None, bvh_units: str = "m", report: bool = False,
               plot: str | None = None, jobs: int | None = 1, strict: bool = False,
               rig_map: str | os.PathLike | None = None, godot_loop_names: bool = False,
               rig_units: str | None = None,
               on_outcome: Callable[[batch.Outcome, int, int], None] | None = None
               ) -> list[batch.Outcome]:
    """Bake gaits and write them, as the command line does.

    gaits: preset names, spec files or folders of them (None with a `speed`: the gait for it).
    speed (m/s), turn (deg/s, left +), slope (deg, uphill +): each gait at that value, or at
    each of several: a family of clips for a blend space, each named for its values
    (`trot_turn_l30`), all starting at the same footfall with the same strides.
    output: a file (its suffix picks the format; several gaits go into one glTF as one
    animation each) or a folder ending in "/" (`<folder>/<gait>.<format>` for each format in
    `formats`, default glb). tolerance_mm: glTF key reduction. report: measure each clip (the
    Outcome's `reports`). plot: a PNG file or a folder for footfall diagrams. jobs: processes
    (None: the machine's cores); the files are byte-identical either way. strict: a gait whose
    bake measured a problem (its Outcome's `warnings`) writes nothing, its warnings its
    errors. rig_map, rig_units: a rig file's map and length unit ("m", "cm", "mm"), as
    load_skeleton takes them. on_outcome: called
    as each job finishes, in order, with its Outcome, the jobs finished and the jobs in all
    (one job per gait for a folder, one for a file). A failing gait or file is an error line
    in its Outcome; the others are still written. Returns every Outcome, in order.
    """
    settings = Settings(fps=fps, cycles=cycles, seconds=seconds, base_layer=layers,
                        root_motion=str(root_motion).replace("-", "_"),
                        godot_loop_names=godot_loop_names)
    if tolerance_mm is not None:
        number("tolerance_mm", tolerance_mm, *TOLERANCE_MM_RANGE, unit="mm")
    workers = (os.cpu_count() or 1) if jobs is None else jobs
    whole_number("jobs", workers, *JOBS_RANGE)
    if bvh_units not in export.BVH_UNITS:
        raise QuadbakeError(f"{bvh_units!r}; expected one of {', '.join(export.BVH_UNITS)}",
                            argument="bvh_units")
    names = [] if gaits is None else [os.fspath(gaits)] if isinstance(
        gaits, (str, os.PathLike)) else [os.fspath(gait) for gait in gaits]
    if not names and speed is None:
        raise QuadbakeError("missing; expected a preset name, a spec file or a folder, or a "
                            "speed", argument="gait")
    planned = batch.plan(names, os.fspath(output), list(formats) if formats else None,
                         plot=plot, speeds=_values(speed), turns=_values(turn),
                         slopes=_values(slope), skeleton_name=skeleton, base_layer=layers,
                         rig_map=None if rig_map is None else os.fspath(rig_map),
                         rig_units=rig_units)
    if tolerance_mm is not None and not any(export.FORMATS[name].several_clips
                                            for job in planned for _, name in job.outputs):
        raise QuadbakeError("reduces glTF keys, and no output is glTF (USD and BVH key every "
                            "frame)", argument="tolerance_mm")
    options = export.Options(bvh_units_per_metre=export.BVH_UNITS[bvh_units])
    outcomes = []
    with interrupts.held():
        from . import parallel
    results = parallel.run_all(planned, workers, skeleton, settings, options, report,
                               None if tolerance_mm is None else tolerance_mm / 1000.0, strict,
                               None if rig_map is None else os.fspath(rig_map), rig_units)
    try:
        for outcome in results:
            outcomes.append(outcome)
            if on_outcome is not None:
                on_outcome(outcome, len(outcomes), len(planned))
    finally:
        results.close()  # a batch's workers stop with it, however it ends
    return outcomes


def _values(given: float | Iterable[float] | None) -> list[float] | None:
    """One value or several as a list (None: none given)."""
    if given is None:
        return None
    return [float(given)] if isinstance(given, (int, float)) else [float(v) for v in given]
