"""The preset table: every bundled gait baked and measured, beside the published figures."""

from __future__ import annotations

from .. import pipeline
from ..inputs import gait_file, resources, skeleton_file
from ..model.spec import GaitSpec
from ..settings import Settings
from . import reference

# Columns: heading, the measured value (from a bake report), the published key.
_FPS = 60


def _range(value) -> str:
    if value is None:
        return ""
    if isinstance(value, list):
        return f"{value[0]:g}-{value[1]:g}"
    if isinstance(value, dict):
        return " / ".join(f"{key} {_range(item)}" for key, item in value.items())
    return f"{value:g}"


def _cell(measured: str, published) -> str:
    text = published if isinstance(published, str) else _range(published)
    return f"{measured} ({text})" if text else measured


def _sequence(value) -> str:
    """[LH, [RH, LF], RF] -> 'LH RH+LF RF'; a word ('lateral') stays as it is."""
    if not isinstance(value, list):
        return value or ""
    return " ".join("+".join(item) if isinstance(item, list) else item for item in value)


def rows() -> list[dict]:
    """One row per preset: its measured figures and the published ones, as text."""
    rig = skeleton_file.load(resources.find_skeleton("horse"))
    table = []
    for name in resources.names(resources.gaits_folder()):
        gait = gait_file.load(resources.find_gait(name))
        if not (isinstance(gait, GaitSpec) and gait.is_steady and gait.speed > 0):
            continue  # sequences and the standing horse are not gaits to measure against
        report = pipeline.bake(gait, rig, Settings(fps=_FPS, cycles=2)).report
        published = reference.gait(name)
        duty = published.get("duty_factor")
        lateral = report["lateral_phase"]
        table.append({
            "Preset": f"`{name}`",
            "Stride (Hz)": _cell(f"{report['stride_frequency_hz']:.2f}",
                                 published.get("stride_hz")),
            "Speed (m/s)": _cell(f"{report['speed_m_s']:.2f}", published.get("speed_m_s")),
            "Duty factor fore / hind": _cell(
                f"{report['duty_factor']['fore']:.2f} / {report['duty_factor']['hind']:.2f}",
                duty),
            "Lateral phase": _cell("" if lateral is None else f"{lateral:.2f}",
                                   published.get("lateral_phase")),
            "Footfalls": _cell(_sequence(report["footfall_order"]),
                               _sequence(published.get("sequence")) or None),
            "Beats": str(report["beats"]),
            "Suspensions / stride": f"{report['suspensions_per_stride']:g} "
                                    f"({report['suspension_share']:.0%})",
            "Head nods / stride": _cell(f"{report['head_nods_per_stride']:g}",
                                        published.get("head_nods_per_stride")),
            "Froude": f"{report['froude']:.2f}",
        })
    return table


def markdown() -> str:
    """The table in Markdown, measured figures first, published ones in brackets."""
    table = rows()
    headings = list(table[0])
    lines = ["| " + " | ".join(headings) + " |", "|" + "---|" * len(headings)]
    lines += ["| " + " | ".join(row[heading] for heading in headings) + " |" for row in table]
    return "\n".join(lines) + "\n"
