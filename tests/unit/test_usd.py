"""The USD writer (quadbake/formats/usd.py): one clip per file. (OpenUSD's validators and UsdSkel
queries: consumers/test_openusd.py.)"""

from __future__ import annotations

import pytest

from quadbake import export

from conftest import baked, horse


def test_usd_holds_one_clip_per_file(tmp_path):
    from quadbake.errors import QuadbakeError
    with pytest.raises(QuadbakeError, match="one clip per file"):
        export.write(tmp_path / "two.usdc", horse(), [baked("walk").clip, baked("trot").clip])
    assert list(tmp_path.iterdir()) == []
