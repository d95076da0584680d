"""The documentation site (mkdocs.yml, docs/) builds in strict mode, offline, and the README
links to pages that exist."""

from __future__ import annotations

import re
import subprocess
import sys

import yaml

from conftest import ROOT, documentation_pages


def test_the_site_builds_in_strict_mode_with_the_api_reference(tmp_path):
    # --strict turns every warning into a failure: a broken link or anchor, a page missing from
    # the nav, a docstring mkdocstrings cannot read.
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--config-file",
                           str(ROOT / "mkdocs.yml"), "--site-dir", str(tmp_path / "site")],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "WARNING" not in done.stderr, done.stderr
    reference = (tmp_path / "site" / "reference" / "index.html").read_text()
    # mkdocstrings wrote the API's functions from their docstrings.
    for name in ("bake", "measure", "view", "load_gait", "bake_batch"):
        assert f'id="quadbake.api.{name}"' in reference, name
    # Offline: no page loads a script, a style sheet or a font from elsewhere.
    for page in (tmp_path / "site").rglob("*.html"):
        text = page.read_text()
        assert not re.search(r"<script[^>]+src=\"(https?:)?//", text), page
        assert not re.search(r"<link[^>]+href=\"(https?:)?//", text), page
    for sheet in (tmp_path / "site").rglob("*.css"):
        assert not re.search(r"url\(['\"]?(https?:)?//", sheet.read_text()), sheet


def test_every_page_is_in_the_nav_and_the_readme_links_each_one():
    nav = {page for item in yaml.safe_load((ROOT / "mkdocs.yml").read_text())["nav"]
           for page in item.values()}
    assert nav == {path.name for path in (ROOT / "docs").glob("*.md")}
    readme = (ROOT / "README.md").read_text()
    linked = set(re.findall(r"\]\(docs/([\w-]+\.md)\)", readme))
    assert linked == nav
    assert [page.name for page in documentation_pages()][0] == "README.md"


def test_every_list_and_details_block_renders_in_mkdocs():
    # Python-Markdown, unlike GitHub, starts a list only after a blank line, and reads Markdown
    # inside <details> only with markdown="1": without them the text renders as one paragraph.
    problems = []
    for page in sorted((ROOT / "docs").glob("*.md")):
        lines = page.read_text().splitlines()
        fenced = False
        for number, line in enumerate(lines, start=1):
            if line.startswith("```"):
                fenced = not fenced
            if fenced or number == 1:
                continue
            before = lines[number - 2]
            if re.match(r"(- |\d+\. )", line) and before.strip() \
                    and not re.match(r"(\s*- |\s+|\d+\. )", before):
                problems.append(f"{page.name}:{number}: a list with no blank line before it")
            if line.startswith("<details") and 'markdown="1"' not in line:
                problems.append(f"{page.name}:{number}: <details> without markdown=\"1\"")
    assert not problems, "\n".join(problems)
