"""Photographs quadbake studio's page in headless chromium (tests/tools/studio_page.mjs) for the
README and docs/studio.md: the trot, its panel open, paused a third of the way through.

    python tests/tools/studio_figure.py docs/img     -> docs/img/studio.png
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

from quadbake import cli
from quadbake.studio import server

HERE = Path(__file__).resolve().parent


def main(folder: str) -> None:
    with tempfile.TemporaryDirectory() as out:
        config = server.Config(out=out, flags=cli.STUDIO_FLAGS)
        http_server, state = server.make_server(config)
        threading.Thread(target=http_server.serve_forever, daemon=True).start()
        try:
            steps = [{"do": "call", "name": "pause"}, {"do": "shot", "name": "studio"}]
            done = subprocess.run(["node", str(HERE / "studio_page.mjs"),
                                   server.address(config), out, json.dumps(steps)],
                                  capture_output=True, text=True, timeout=600, check=True)
            shot = json.loads(done.stdout.splitlines()[-1])["shots"]["studio"]
            Path(folder).mkdir(parents=True, exist_ok=True)
            Path(folder, "studio.png").write_bytes(Path(shot).read_bytes())
        finally:
            http_server.shutdown()
            state.close()


if __name__ == "__main__":
    main(sys.argv[1])
