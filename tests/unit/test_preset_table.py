"""The preset tables of the documentation (quadbake/showcase/preset_table.py) are the ones the
code makes, wherever their markers stand (docs/gaits.md, docs/kinematics.md, docs/species.md)."""

from __future__ import annotations

import re

from quadbake.showcase import preset_table

from conftest import ROOT, documentation_pages


def marked_table(marker: str) -> str:
    """The text between `<!-- marker -->` and `<!-- /marker -->`, in the one page holding them."""
    pattern = rf"<!-- {marker} -->\n(.*?)<!-- /{marker} -->"
    found = [(page, match) for page in documentation_pages()
             if (match := re.search(pattern, page.read_text(), re.S))]
    assert len(found) == 1, \
        f"the {marker} markers stand in {[str(p.relative_to(ROOT)) for p, _ in found]}: " \
        "expected one page"
    return found[0][1].group(1)


def test_the_documented_table_is_the_generated_one():
    assert marked_table("preset-table") == preset_table.markdown(), \
        "run `make readme` to regenerate the table"


def test_the_documented_kinematics_table_is_the_one_the_code_makes():
    assert marked_table("kinematics-table") == preset_table.kinematics_markdown(), \
        "run `make readme` to regenerate the table"


def test_the_documented_species_table_is_the_one_the_code_makes():
    assert marked_table("species-table") == \
        preset_table.markdown(preset_table.species_rows()), \
        "run `make readme` to regenerate the table"


def test_published_figures_are_read_as_the_file_means_them():
    assert preset_table.published_band("walk", ("range_of_motion_deg", "tarsus")) == \
        ("sd", 40, 9)
    assert preset_table.published_band("trot", ("range_of_motion_deg", "tarsus")) == (51, 55)
    assert preset_table.published_band("trot", ("range_of_motion_deg", "fore_fetlock")) == \
        ("sd", 80.6, 7.1)
    assert preset_table.published_band("walk", ("stance_peak_extension_deg", "fore_fetlock")) \
        == (221, 222)
    assert preset_table.published_band("gallop", ("pitch_range_deg", "head")) == ("max", 20.0)
    assert preset_table.published_band("gallop", ("stance_ms", "fore"), 13.0) == 104
    assert preset_table.published_band("walk", ("*", "shoulder_joint_deg", "max_extension")) \
        == ("max", 145)
