"""Filmstrips (quadbake/analysis/filmstrip.py): a side view of one stride as evenly spaced poses,
written as a deterministic PNG; matplotlib imported only to draw."""

from __future__ import annotations

import struct
import subprocess
import sys

import numpy as np
import pytest

from quadbake import QuadbakeError
from quadbake.analysis import filmstrip
from quadbake.showcase import figures
from quadbake.rig.clip import on_frames

from conftest import PRESETS, SPECIES_STEADY, baked


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_poses_are_evenly_spaced_whole_frames_of_one_stride():
    result = baked("trot")  # 20 frames a stride at 30 fps
    clip = on_frames(result.clip)
    frames = filmstrip.pose_frames(result.clip, 8)
    assert len(frames) == 8 and frames[0] == 0
    assert np.all(np.diff(frames) > 0) and frames[-1] < result.frames_per_stride
    assert np.allclose(np.diff(frames), result.frames_per_stride / 8, atol=0.5)
    assert np.allclose(filmstrip.pose_times(result.clip, 8), clip.times[frames])
    assert len(filmstrip.pose_frames(result.clip, 3)) == 3
    # Two strides: the poses still span the first one.
    two = baked("trot", cycles=2)
    assert np.array_equal(filmstrip.pose_frames(two.clip, 8), frames)


def test_the_strip_is_a_png_of_a_sensible_size_and_the_same_every_time(tmp_path):
    result = baked("trot")
    first, second = tmp_path / "trot.png", tmp_path / "again.png"
    filmstrip.write(first, result.clip, result.skeleton, frames=8)
    filmstrip.write(second, result.clip, result.skeleton, frames=8)
    data = first.read_bytes()
    width, height = png_size(data)
    assert 600 <= width <= 2000 and 80 <= height <= 300 and width > 4 * height
    assert 5_000 < len(data) < 80_000
    assert second.read_bytes() == data
    assert not list(tmp_path.glob(".*partial*"))  # written atomically, nothing left over
    fewer = tmp_path / "four.png"
    filmstrip.write(fewer, result.clip, result.skeleton, frames=4)
    assert png_size(fewer.read_bytes())[0] < width * 0.6  # fixed spacing: half the poses


def test_the_presets_drawn_are_the_steady_moving_gaits_and_the_stand():
    assert figures.presets() == sorted([*PRESETS, "stand"]) + SPECIES_STEADY


def test_matplotlib_is_imported_only_to_draw(tmp_path, monkeypatch):
    code = ("import sys, quadbake.analysis.filmstrip as f; "
            "print('matplotlib' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    result = baked("walk")
    with pytest.raises(QuadbakeError, match=r"pip install 'quadbake\[plot\]'"):
        filmstrip.write(tmp_path / "walk.png", result.clip, result.skeleton)
    assert not (tmp_path / "walk.png").exists()
