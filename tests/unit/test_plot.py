"""Footfall plots (quadbake/analysis/plot.py): PNG diagrams for one clip or a folder, and a clear
word where matplotlib is missing."""

from __future__ import annotations

import sys


def test_plots_are_png_diagrams_for_one_clip_or_a_folder(tmp_path, cli_run):
    single = tmp_path / "walk.png"
    assert cli_run("--gait", "walk", "-o", str(tmp_path / "walk.glb"), "--plot",
                   str(single)).exit_code == 0
    assert single.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and single.stat().st_size > 10000
    out = tmp_path / "out"
    result = cli_run("--gait", "walk", "--gait", "trot", "-o", f"{out}/", "--plot", f"{out}/")
    assert result.exit_code == 0, result.stderr
    assert {p.name for p in out.iterdir()} == {"walk.glb", "trot.glb", "walk.png", "trot.png"}
    bad = cli_run("--gait", "walk", "--gait", "trot", "-o", f"{out}/", "--plot", "one.png")
    assert bad.exit_code == 2 and "give a folder" in bad.stderr


def test_plotting_without_matplotlib_says_how_to_install_it(tmp_path, monkeypatch, cli_run):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    result = cli_run("--gait", "walk", "-o", str(tmp_path / "walk.glb"), "--plot",
                     str(tmp_path / "walk.png"))
    assert result.exit_code == 2
    assert "pip install 'quadbake[plot]'" in result.stderr
    assert not (tmp_path / "walk.png").exists()
