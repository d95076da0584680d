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


def test_a_temporary_name_already_taken_is_passed_over(tmp_path, monkeypatch):
    """The temporary name a write would take first is another writer's: the write takes the
    next name, renames it into place, and leaves the other writer's file as it was."""
    import itertools
    import os

    from quadbake import files
    monkeypatch.setattr(files, "_TEMPORARIES", itertools.count())
    monkeypatch.setattr(os, "urandom", lambda count: b"\x00" * count)
    taken = tmp_path / f".horse.{os.getpid()}-0-00000000.partial.glb"
    taken.write_bytes(b"another writer's")
    files.write_bytes(tmp_path / "horse.glb", b"the bake")
    assert (tmp_path / "horse.glb").read_bytes() == b"the bake"
    assert taken.read_bytes() == b"another writer's"
    assert sorted(path.name for path in tmp_path.iterdir()) == sorted(["horse.glb", taken.name])
