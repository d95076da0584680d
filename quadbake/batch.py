"""From what the user asked (gaits, an output file or folder, formats) to independent jobs, and
running one job. A job bakes its gaits and writes each of its outputs; a failing job reports its
error and leaves the other jobs to run.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from . import bake, export, resources, skeleton, spec
from .errors import QuadbakeError
from .files import check_folder


@dataclass(frozen=True)
class Job:
    """Bake `gaits` (spec files) into one clip each and write them all to every output."""

    gaits: tuple[Path, ...]
    outputs: tuple[tuple[Path, str], ...]  # (path, format name)


@dataclass(frozen=True)
class Outcome:
    job: Job
    written: tuple[Path, ...]
    reports: tuple[dict, ...]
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


def plan(gait_names: list[str], output: str, formats: list[str] | None) -> list[Job]:
    """The jobs for one command line; every usage problem is a QuadbakeError before any bake.

    A folder output gets `<folder>/<gait>.<format>` for each gait and format, one job per gait.
    A file output gets one job: the format from --format or the suffix; several gaits only where
    the format holds several clips (glTF), one animation each.
    """
    gaits = expand_gaits(gait_names)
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


def run(job: Job, skeleton_name: str, settings: bake.Settings,
        options: export.Options) -> Outcome:
    """Bake and write one job; a QuadbakeError becomes the outcome's error line."""
    written: list[Path] = []
    reports: list[dict] = []
    try:
        rig = skeleton.load(resources.find_skeleton(skeleton_name))
        clips = []
        for gait in job.gaits:
            result = bake.bake(spec.load(gait), rig, settings)
            clips.append(result.clip)
            reports.append(result.report)
        for path, name in job.outputs:
            path.parent.mkdir(exist_ok=True)
            export.write(path, rig, clips, name, options)
            written.append(path)
    except QuadbakeError as error:
        return Outcome(job, tuple(written), tuple(reports), error.one_line())
    return Outcome(job, tuple(written), tuple(reports), None)
