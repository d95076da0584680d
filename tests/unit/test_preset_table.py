"""The README's preset table (quadbake/analysis/preset_table.py) is the one the code makes."""

from __future__ import annotations

import re

from quadbake.analysis import preset_table

from conftest import ROOT


def test_the_readme_table_is_the_generated_one():
    readme = (ROOT / "README.md").read_text()
    found = re.search(r"<!-- preset-table -->\n(.*?)<!-- /preset-table -->", readme, re.S)
    assert found, "README.md lacks the preset table markers"
    assert found.group(1) == preset_table.markdown(), "run `make readme` to regenerate the table"
