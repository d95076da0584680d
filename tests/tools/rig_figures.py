"""The pictures of docs/rigs.md: each game rig of the tests (tests/game_rigs.py, built by
Blender's Python and cached) baked auto-mapped onto a gait of its species by the command line,
imported by Blender and rendered three quarters of the way through the clip by render_figure.py,
as docs/img/rig_<kind>.png (a 64-colour palette, under 150 KB).

    python tests/tools/rig_figures.py [FOLDER]     (default docs/img; needs .venv-blender)

Prints, per rig, the bake's own lines (its warnings too) and the lowest point of the mesh in the
picture (below 0: under the ground).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

TOOLS = Path(__file__).resolve().parent
sys.path.insert(0, str(TOOLS.parent))
from game_rigs import BLENDER_PYTHON, FILE_UNITS_PER_M, game_rig  # noqa: E402

# Each rig's gait (its species' trot; the bear's species, the lion, has a walk only) and the
# options it needs (the fox is in centimetres with no scale node).
BAKES = {
    "fox": ("dog/trot", ["--rig-units", "cm"]),
    "biped": ("trot", []),
    "unreal": ("dog/trot", []),
    "toy": ("dog/trot", []),
    "bear": ("lion/walk", []),
}
SHARE = 0.75  # of the clip: the near fore foot in stance, the near hind in swing (a trot)


def main(argv: list[str]) -> int:
    folder = Path(argv[0] if argv else "docs/img")
    folder.mkdir(parents=True, exist_ok=True)
    if not BLENDER_PYTHON.is_file():
        print("rig_figures: needs .venv-blender (make test installs it)", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as scratch:
        for kind, (gait, options) in BAKES.items():
            baked, report = Path(scratch) / f"{kind}.glb", Path(scratch) / f"{kind}.json"
            done = subprocess.run(
                [sys.executable, "-m", "quadbake", "--gait", gait, "--rig", str(game_rig(kind)),
                 *options, "-o", str(baked), "--report", str(report)],
                capture_output=True, text=True)
            print(f"{kind}: {done.stderr.strip()}")
            if done.returncode != 0:
                return 1
            clip = json.loads(report.read_text())["clips"][0]
            seconds = SHARE * clip["duration_s"]
            shot = Path(scratch) / f"{kind}.png"
            rendered = subprocess.run(
                [str(BLENDER_PYTHON), str(TOOLS / "render_figure.py"), str(baked), str(shot),
                 clip["gait"], f"{seconds:.6f}"], capture_output=True, text=True)
            bounds = re.search(r"QUADBAKE_FIGURE bounds \(([^)]*)\)", rendered.stdout)
            if rendered.returncode != 0 or bounds is None or not shot.is_file():
                print(f"rig_figures: {kind}: {rendered.stderr[-1000:]}", file=sys.stderr)
                return 1
            lowest = float(bounds.group(1).split(",")[2]) / FILE_UNITS_PER_M[kind]
            target = folder / f"rig_{kind}.png"
            Image.open(shot).convert("RGB").quantize(64, dither=Image.Dither.NONE).save(
                target, optimize=True)
            print(f"{target} ({target.stat().st_size // 1024} KB): {clip['gait']} at "
                  f"{seconds:.3f} s, the mesh's lowest point {lowest * 1000:+.1f} mm")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
