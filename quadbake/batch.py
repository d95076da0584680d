"""From what the user asked (gaits, an output file or folder, formats) to independent jobs, and
running one job. A job bakes its gaits and writes each of its outputs; a failing job reports its
error and leaves the other jobs to run.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from pathlib import Path

from . import bake, export, resources, skeleton, spec, speed
from .clip import Clip
from .errors import QuadbakeError
from .files import check_folder


@dataclass(frozen=True)
class Job:
    """Bake `gaits` (spec files) into one clip each and write them all to every output; draw
    each clip's footfall plot where `plots` names a file for it; move each gait to `speed`
    (m/s) by dynamic similarity where one is given."""

    gaits: tuple[Path, ...]
    outputs: tuple[tuple[Path, str], ...]  # (path, format name)
    plots: tuple[Path | None, ...] = ()
    speed: float | None = None


@dataclass(frozen=True)
class Outcome:
    job: Job
    written: tuple[Path, ...]
    clips: tuple[tuple[str, int], ...]  # (name, keys) of each clip baked
    reports: tuple[dict, ...]  # what each bake measured, where asked
    error: str | None  # one line, or None when every output was written


def expand_gaits(names: list[str]) -> list[Path]:
    """Each --gait: a folder (every *.yaml in it, sorted), a spec file, or a preset name."""
    paths: list[Path] = []
    for name in names:
        path = Path(name)
        if path.is_dir():
            found = sorted(path.glob("*.yaml"))
            if not found:
                raise QuadbakeError("holds no .yaml gait specs", file=name, key="--gait")
            paths.extend(found)
        else:
            paths.append(resources.find_gait(name))
    return paths


def is_folder_output(output: str) -> bool:
    return output.endswith(("/", os.sep)) or Path(output).is_dir()


def plan(gait_names: list[str], output: str, formats: list[str] | None,
         plot: str | None = None, speed_m_s: float | None = None,
         skeleton_name: str = "horse", base_layer: bool = False) -> list[Job]:
    """The jobs for one command line; every usage problem is a QuadbakeError before any bake.

    A folder output gets `<folder>/<gait>.<format>` for each gait and format, one job per gait.
    A file output gets one job: the format from --format or the suffix; several gaits only where
    the format holds several clips (glTF), one animation each. A plot folder gets
    `<folder>/<gait>.png` for each gait; a plot file takes one gait. With a speed and no gait,
    the gait is the one a horse uses at that speed.
    """
    if not gait_names:
        rig = skeleton.load(resources.find_skeleton(skeleton_name))
        gait_names = [speed.gait_for(speed_m_s, skeleton.hip_height(rig))]
    elif speed_m_s is not None:
        speed.check(speed_m_s)
    gaits = expand_gaits(gait_names)
    plots = _plots(plot, gaits)
    jobs = _outputs(gaits, output, formats)
    if base_layer:
        single = sorted({name for job in jobs for _, name in job.outputs
                         if not export.FORMATS[name].several_clips})
        if single:
            raise QuadbakeError(f"--layers writes the base as a second animation, which "
                                f"{', '.join(single)} cannot hold; expected glTF (glb, gltf)",
                                key="--layers")
    return [replace(job, plots=tuple(plots[gaits.index(gait)] for gait in job.gaits),
                    speed=speed_m_s) for job in jobs]


def _plots(plot: str | None, gaits: list[Path]) -> list[Path | None]:
    if plot is None:
        return [None] * len(gaits)
    if is_folder_output(plot):
        folder = Path(plot)
        if not folder.parent.is_dir():
            raise QuadbakeError(f"folder {str(folder.parent)!r} does not exist", file=plot,
                                key="--plot")
        return [folder / f"{gait.stem}.png" for gait in gaits]
    if len(gaits) > 1:
        raise QuadbakeError(f"one plot file for {len(gaits)} gaits; give a folder (--plot out/)",
                            file=plot, key="--plot")
    if Path(plot).suffix.lower() != ".png":
        raise QuadbakeError("expected a .png file or a folder", file=plot, key="--plot")
    check_folder(Path(plot))
    return [Path(plot)]


def _outputs(gaits: list[Path], output: str, formats: list[str] | None) -> list[Job]:
    names = [format_name.strip() for format_name in formats or [] if format_name.strip()]
    chosen = [export.check_format(name) for name in names]
    if len(set(chosen)) != len(chosen):
        raise QuadbakeError(f"--format names a format twice: {','.join(names)}")
    if is_folder_output(output):
        folder = Path(output)
        if folder.exists() and not folder.is_dir():
            raise QuadbakeError("is a file; expected a folder", file=output)
        if not folder.parent.is_dir():
            raise QuadbakeError(f"folder {str(folder.parent)!r} does not exist", file=output)
        stems = [gait.stem for gait in gaits]
        twice = sorted({stem for stem in stems if stems.count(stem) > 1})
        if twice:
            raise QuadbakeError(f"two gaits would write the same files: {', '.join(twice)}",
                                key="--gait")
        chosen = chosen or ["glb"]
        return [Job((gait,), tuple((folder / f"{gait.stem}.{name}", name) for name in chosen))
                for gait in gaits]
    path = Path(output)
    if len(chosen) > 1:
        raise QuadbakeError(f"several formats ({', '.join(chosen)}) need a folder: -o out/",
                            file=output)
    name = chosen[0] if chosen else export.format_of(path)
    if len(gaits) > 1 and not export.FORMATS[name].several_clips:
        raise QuadbakeError(f"{name} holds one clip per file; give a folder (-o out/) for "
                            f"{len(gaits)} gaits", file=output)
    check_folder(path)
    return [Job(tuple(gaits), ((path, name),))]


@dataclass(frozen=True)
class Started:
    """A job with its clips baked and every output but the slow-starting formats' written (see
    export.Format.slow_start); `finish` writes the rest, in this process or another."""

    outcome: Outcome  # so far: the files written, the clips baked and measured, or the error
    rest: tuple[tuple[Path, str], ...]  # the outputs still to write
    clips: tuple[Clip, ...]  # every clip for the rest
    rig: skeleton.Skeleton | None  # the clips' skeleton; None when nothing is left to write

    @property
    def clip_bytes(self) -> int:
        return sum(clip.times.nbytes + clip.local_translations.nbytes
                   + clip.local_rotations.nbytes for clip in self.clips)


def start(job: Job, skeleton_name: str, settings: bake.Settings, options: export.Options,
          measure: bool = False, tolerance_m: float | None = None) -> Started:
    """Bake a job's clips (measuring each where asked), draw its plots and write its outputs but
    the slow-starting ones; a QuadbakeError becomes the outcome's error line."""
    written: list[Path] = []
    reports: list[dict] = []
    baked: list[tuple[str, int]] = []
    clips: list[Clip] = []
    quick = tuple(output for output in job.outputs
                  if not export.FORMATS[output[1]].slow_start)
    try:
        rig = skeleton.load(resources.find_skeleton(skeleton_name))
        for gait, plot_path in zip(job.gaits, job.plots or [None] * len(job.gaits)):
            gait_spec = spec.load(gait)
            if job.speed is not None:
                if not (isinstance(gait_spec, spec.GaitSpec) and gait_spec.is_steady):
                    raise QuadbakeError("--speed moves a steady gait; this is a sequence or has "
                                        "animated values", file=str(gait))
                gait_spec = speed.at_speed(gait_spec, job.speed, skeleton.hip_height(rig))
            result = bake.bake(gait_spec, rig, settings)
            clips.append(result.clip)
            baked.append((result.clip.name, result.clip.frame_count))
            if result.base is not None:
                clips.append(result.base)
            if measure:
                reports.append(result.report)
            if plot_path is not None:
                from . import plot  # matplotlib: only for plots
                plot_path.parent.mkdir(exist_ok=True)
                plot.write(plot_path, result.clip, rig)
                written.append(plot_path)
        _write(quick, rig, clips, options, tolerance_m, written)
    except QuadbakeError as error:
        return Started(Outcome(job, tuple(written), tuple(baked), tuple(reports),
                               error.one_line()), (), (), None)
    rest = tuple(output for output in job.outputs if output not in quick)
    return Started(Outcome(job, tuple(written), tuple(baked), tuple(reports), None), rest,
                   tuple(clips) if rest else (), rig if rest else None)


def finish(started: Started, options: export.Options,
           tolerance_m: float | None = None) -> Outcome:
    """Write the outputs a started job has left; a QuadbakeError becomes the error line. The
    files written are listed plots first, then in the job's order of outputs."""
    if not started.rest:
        return started.outcome
    written = list(started.outcome.written)
    error = None
    try:
        _write(started.rest, started.rig, list(started.clips), options, tolerance_m, written)
    except QuadbakeError as failure:
        error = failure.one_line()
    order = {path: index for index, (path, _) in enumerate(started.outcome.job.outputs)}
    return replace(started.outcome, error=error,
                   written=tuple(sorted(written, key=lambda path: order.get(path, -1))))


def run(job: Job, skeleton_name: str, settings: bake.Settings, options: export.Options,
        measure: bool = False, tolerance_m: float | None = None) -> Outcome:
    """Bake and write one job: its quick outputs first, then the slow-starting ones (so when
    a quick one fails, the slow ones are not written)."""
    return finish(start(job, skeleton_name, settings, options, measure, tolerance_m), options,
                  tolerance_m)


def _write(outputs: tuple[tuple[Path, str], ...], rig: skeleton.Skeleton, clips: list[Clip],
           options: export.Options, tolerance_m: float | None, written: list[Path]) -> None:
    """Write each output, appending its path to `written` once it is in place."""
    reduced = None
    for path, name in outputs:
        path.parent.mkdir(exist_ok=True)
        chosen = clips
        if tolerance_m is not None and export.FORMATS[name].several_clips:
            # Only glTF keeps keys per channel; the other formats key every frame.
            from .reduce import reduce_keys
            reduced = reduced or [reduce_keys(clip, rig, tolerance_m) for clip in clips]
            chosen = reduced
        export.write(path, rig, chosen, name, options)
        written.append(path)


def run_all(jobs: list[Job], skeleton_name: str, settings: bake.Settings,
            options: export.Options, measure: bool = False, workers: int = 1,
            tolerance_m: float | None = None):
    """Outcomes of every job, in order, as they finish; on `workers` processes where more than
    one (each job is independent and deterministic, so the files are the same either way)."""
    if workers <= 1 or len(jobs) <= 1:
        for job in jobs:
            yield run(job, skeleton_name, settings, options, measure, tolerance_m)
        return
    from . import parallel
    yield from parallel.run_all(jobs, min(workers, len(jobs)), skeleton_name, settings, options,
                                measure, tolerance_m)


def measure_files(paths: list[Path], plot_to: str | None = None) -> list[dict]:
    """Measure every animation of existing glTF files; draw each where `plot_to` names a PNG
    (one clip) or a folder (`<folder>/<file>_<clip>.png`)."""
    from . import metrics, plot
    from .export import gltf
    measured = []
    read = [(path, *gltf.read(path)) for path in paths]
    clip_count = sum(len(clips) for _, _, clips in read)
    if plot_to is not None and not is_folder_output(plot_to) and clip_count > 1:
        raise QuadbakeError(f"one plot file for {clip_count} clips; give a folder "
                            "(--plot out/)", file=plot_to, key="--plot")
    for path, rig, clips in read:
        for clip in clips:
            measured.append({"file": str(path), "clip": clip.name, "fps": clip.fps,
                             "frames": clip.frame_count, **metrics.measure(clip, rig)})
            if plot_to is not None:
                target = (Path(plot_to) / f"{path.stem}_{clip.name}.png"
                          if is_folder_output(plot_to) else Path(plot_to))
                target.parent.mkdir(exist_ok=True)
                plot.write(target, clip, rig)
    return measured
