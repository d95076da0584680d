"""The package type-checks: `python -m mypy quadbake` with the [tool.mypy] config of
pyproject.toml reports no error."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _mypy(*arguments: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    # The project's own cache (.mypy_cache, ignored by git): a run after a small change takes
    # about a second, a first run some 20 s.
    return subprocess.run([sys.executable, "-m", "mypy", *arguments], cwd=cwd,
                          capture_output=True, text=True, timeout=900)


def test_mypy_finds_no_error_in_the_package():
    done = _mypy("quadbake")
    assert done.returncode == 0, done.stdout + done.stderr
    checked = re.search(r"Success: no issues found in (\d+) source files", done.stdout)
    assert checked, done.stdout
    assert int(checked.group(1)) == len(list((ROOT / "quadbake").rglob("*.py")))


def test_mypy_as_configured_reports_a_wrong_type(tmp_path):
    # The same configuration fails on an error, so a clean run above means something.
    (tmp_path / "pyproject.toml").write_text((ROOT / "pyproject.toml").read_text())
    (tmp_path / "wrong.py").write_text("def half(x: float) -> float:\n    return x / 2\n\n\n"
                                       "half('two')\n")
    done = _mypy("--cache-dir", str(tmp_path / "cache"), "wrong.py", cwd=tmp_path)
    assert done.returncode == 1
    assert 'wrong.py:5: error: Argument 1 to "half" has incompatible type "str"' in done.stdout
