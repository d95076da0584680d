"""Writing files (quadbake/files.py): a failed write leaves no partial file and keeps what was
there."""

from __future__ import annotations

from pathlib import Path

import pytest


def test_a_failed_write_leaves_no_partial_file(tmp_path):
    from quadbake.files import write_atomically

    def half_then_fail(temporary: Path) -> None:
        temporary.write_bytes(b"half a fi")
        raise OSError(28, "No space left on device")
    output = tmp_path / "horse.glb"
    output.write_bytes(b"keep me")
    with pytest.raises(Exception, match="No space left on device"):
        write_atomically(output, half_then_fail)
    assert output.read_bytes() == b"keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["horse.glb"]
