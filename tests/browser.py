"""One headless chromium for many page visits: a node script of tests/tools (view_page.mjs,
studio_page.mjs) run with --serve, which launches chromium once and answers each visit, asked
as a JSON line on its stdin, with a JSON line on its stdout. A browser launched per visit cost
about two seconds each time; the page tests use one such driver per test file.
Each visit still has a browser context of its own (see the scripts)."""

from __future__ import annotations

import json
import queue
import shutil
import subprocess
import tempfile
import threading
from pathlib import Path


class PageDriver:
    """A node script serving page visits; started on the first visit, and again after a visit
    that failed, so that one test's failure leaves the next a fresh browser."""

    def __init__(self, script: Path):
        self.script = script
        self.process: subprocess.Popen | None = None

    def visit(self, *arguments, timeout: float) -> dict:
        """What the script saw of one visit (its arguments, as its command line takes them);
        fails, with the end of node's stderr, if the visit threw or took over `timeout` s."""
        if self.process is not None and self.process.poll() is not None:
            self.close()  # it ended between visits
        if self.process is None:
            self._start()
        self.process.stdin.write(json.dumps(arguments) + "\n")
        self.process.stdin.flush()
        try:
            line = self.answers.get(timeout=timeout)
        except queue.Empty:
            raise AssertionError(f"no answer from {self.script.name} in {timeout} s: "
                                 f"{self.close(kill=True)}") from None
        if line is None:
            raise AssertionError(f"{self.script.name} ended: {self.close()}")
        seen = json.loads(line)
        if "failed" in seen:
            raise AssertionError(f"{seen['failed']}\n{self.close()}")
        return seen

    def close(self, kill: bool = False) -> str:
        """Ends the script and returns the end of its stderr. Its stdin closed, it closes the
        browser and exits; it is killed if it does not within a minute, or at once with `kill`
        (a visit that hangs)."""
        if self.process is None:
            return ""
        process, self.process = self.process, None
        if kill:
            process.kill()
        try:
            process.stdin.close()
        except OSError:  # it had ended: the pipe is broken
            pass
        try:
            process.wait(timeout=60)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
        self.errors.seek(0)
        said = self.errors.read()[-3000:]
        self.errors.close()
        return said

    def _start(self) -> None:
        node = shutil.which("node")
        assert node, "node is needed for the browser tests"
        # Node's stderr, kept for the message of a failure.
        self.errors = tempfile.TemporaryFile(mode="w+")
        self.process = subprocess.Popen([node, str(self.script), "--serve"],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=self.errors, text=True)
        # Read by a thread, so that a visit can wait for its answer with a timeout.
        self.answers: queue.Queue[str | None] = queue.Queue()
        threading.Thread(target=self._read, args=(self.process.stdout, self.answers),
                         daemon=True).start()

    @staticmethod
    def _read(stdout, answers: queue.Queue) -> None:
        for line in stdout:
            answers.put(line)
        answers.put(None)
