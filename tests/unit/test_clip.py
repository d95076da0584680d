"""Loop timing (quadbake/rig/clip.py): strides rounded to whole frames."""

from __future__ import annotations

import numpy as np
import pytest

from quadbake.rig import clip


def test_the_stride_is_rounded_to_whole_frames():
    timing = clip.loop_timing(4 / (2 * np.pi), 30, 2)
    assert timing.frames_per_stride == 47
    assert timing.key_count == 95
    assert timing.stride_frequency == pytest.approx(30 / 47)
    assert clip.loop_timing(100.0, 30, 1).frames_per_stride == 2
