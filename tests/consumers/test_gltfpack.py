"""A file another tool rewrote (gltfpack, npm, installed by the Makefile) still measures as the
gait."""

from __future__ import annotations

import json

import pytest

from quadbake import export

from conftest import baked, horse


def test_measure_reads_a_file_another_tool_rewrote(tmp_path, cli_run):
    """gltfpack (npm, installed by the Makefile) resamples and quantizes the keys; measuring its
    file still finds the gait."""
    import shutil
    import subprocess
    from conftest import TOOLS
    packer = TOOLS / "node_modules" / "gltfpack" / "cli.js"
    assert packer.is_file(), "run `make test`: it installs gltfpack into tests/tools"
    source, packed = tmp_path / "trot.glb", tmp_path / "packed.glb"
    export.write(source, horse(), [baked("trot", fps=60, cycles=2).clip])
    subprocess.run([shutil.which("node"), str(packer), "-i", str(source), "-o", str(packed)],
                   check=True, capture_output=True, timeout=120)
    result = cli_run("--measure", str(packed))
    assert result.exit_code == 0, result.stderr
    (entry,) = json.loads(result.stdout)["clips"]
    assert entry["stride_frequency_hz"] == pytest.approx(1.5, rel=0.02)
    assert entry["footfall_order"] == [["LH", "RF"], ["RH", "LF"]]
    assert entry["speed_m_s"] == pytest.approx(3.25, rel=0.02)
