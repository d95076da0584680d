"""The viewer pictures of docs/: each preset the filmstrips show (quadbake.showcase.figures'
presets) baked to a viewer page and photographed in headless chromium by view_page.mjs, paused
a third of the way through its clip, as docs/img/view_<gait>.png (`make figures`).

    python tests/tools/view_figures.py [FOLDER]     (default docs/img)
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import quadbake
from quadbake.showcase.figures import presets

TOOLS = Path(__file__).resolve().parent
SIZE = (800, 520)  # px: the view, its controls and the footfall diagram


def main(argv: list[str]) -> int:
    folder = Path(argv[0] if argv else "docs/img")
    folder.mkdir(parents=True, exist_ok=True)
    node = shutil.which("node")
    if node is None or shutil.which("chromium") is None:
        print("view_figures: needs node and chromium (make figures installs chromium)",
              file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as scratch:
        for name in presets():
            result = quadbake.bake(name, fps=30)
            page = Path(scratch) / "page.html"
            result.save(page)
            duration = float(result.clip.times[-1] - result.clip.times[0])
            steps = {"width": SIZE[0], "height": SIZE[1],
                     "shots": [{"name": "shot", "clip": 0, "time": duration / 3}]}
            done = subprocess.run([node, str(TOOLS / "view_page.mjs"), str(page), scratch,
                                   json.dumps(steps)], capture_output=True, text=True)
            seen = json.loads(done.stdout.splitlines()[-1]) if done.returncode == 0 else {}
            if not seen.get("ready") or seen.get("console") or seen.get("page_errors"):
                print(f"view_figures: {name}: {done.stderr[-500:] or seen}", file=sys.stderr)
                return 1
            target = folder / f"view_{name.replace('/', '_')}.png"
            shutil.move(Path(scratch) / "shot.png", target)
            print(f"{target} ({target.stat().st_size // 1024} KB)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
