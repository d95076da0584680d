"""The command line: options -> library calls; errors become one line on stderr and exit 2."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from . import __version__, bake, export, files, resources, skeleton, spec
from .errors import QuadbakeError
from .files import write_bytes

EXAMPLES = """
\b
Examples:
  quadbake --gait amble -o horse.glb
  quadbake --gait gaits/trot.yaml --fps 60 --cycles 4 -o trot.gltf
  quadbake --gait walk --in-place --report walk.json -o walk.glb
  quadbake --print-spec-reference > my_gait.yaml
"""


class _OneLineErrors(click.Command):
    """A command whose every user-caused failure is one line on stderr and exit status 2.

    Click's own usage errors print the usage text around the message; a bake's errors are
    QuadbakeErrors naming file, line and key. Both end up as `quadbake: error: ...`.
    """

    def main(self, args=None, prog_name=None, **extra):
        try:
            super().main(args=args, prog_name=prog_name or "quadbake", standalone_mode=False,
                         **extra)
        except click.exceptions.Exit as done:
            sys.exit(done.exit_code)
        except QuadbakeError as error:
            _fail(error.one_line())
        except click.ClickException as error:
            _fail(error.format_message())
        except click.exceptions.Abort:
            _fail("aborted")
        except KeyboardInterrupt:
            sys.exit(130)
        sys.exit(0)


def _fail(message: str) -> None:
    click.echo(f"quadbake: error: {' '.join(message.split())}", err=True)
    sys.exit(2)


@click.command(cls=_OneLineErrors, epilog=EXAMPLES,
               context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--gait", "gait_name", metavar="NAME|FILE",
              help="Gait spec: a YAML file or a bundled preset name.")
@click.option("--skeleton", "skeleton_name", metavar="NAME|FILE", default="horse",
              show_default=True, help="Skeleton template: a YAML file or a bundled name.")
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path),
              help="Output file; the suffix picks the format (.glb, .gltf).")
@click.option("--fps", type=click.IntRange(1, 1000), default=30, show_default=True,
              help="Keys per second.")
@click.option("--cycles", type=click.IntRange(1, 100000), default=1, show_default=True,
              help="Strides in the clip (it loops either way).")
@click.option("--in-place", is_flag=True,
              help="Keep the root at the origin; the speed goes in the file's metadata.")
@click.option("--report", type=click.Path(dir_okay=False, path_type=Path), metavar="FILE.json",
              help="Write what the bake measured: duty factors, touchdowns, slip, IK, Froude.")
@click.option("--print-spec-reference", is_flag=True,
              help="Print every gait spec key with its default, unit and meaning, and exit.")
@click.option("--list-presets", is_flag=True, help="List the bundled gaits and skeletons.")
@click.version_option(__version__, prog_name="quadbake")
def main(gait_name, skeleton_name, output, fps, cycles, in_place, report,
            print_spec_reference, list_presets):
    """Bake a procedural quadruped gait (Bhatti et al.) into a looping animation clip."""
    if print_spec_reference:
        click.echo(spec.reference_text(), nl=False)
        return
    if list_presets:
        click.echo("gaits: " + " ".join(resources.names(resources.gaits_folder())))
        click.echo("skeletons: " + " ".join(resources.names(resources.skeletons_folder())))
        return
    if gait_name is None:
        raise click.UsageError("missing --gait (a preset name or a YAML file)")
    if output is None:
        raise click.UsageError("missing -o/--output (a .glb or .gltf file)")
    export.format_of(output)
    files.check_folder(output)
    if report is not None and report.suffix.lower() != ".json":
        raise click.UsageError(f"--report {report}: expected a .json file")

    gait = spec.load(resources.find_gait(gait_name))
    rig = skeleton.load(resources.find_skeleton(skeleton_name))
    result = bake.bake(gait, rig, bake.Settings(fps=fps, cycles=cycles, in_place=in_place))
    export.write(output, rig, [result.clip])
    if report is not None:
        write_bytes(report, (json.dumps(result.report, indent=2) + "\n").encode("utf-8"))
    clip = result.clip
    click.echo(f"quadbake: wrote {output} ({gait.name}: {clip.frame_count} keys at {fps} fps, "
               f"{cycles} stride{'s' if cycles > 1 else ''} of "
               f"{1.0 / result.report['stride_frequency_hz']:.3f} s)", err=True)


