"""Every command the README and the documentation pages show runs, in their order, on a fresh
copy of the checkout: the README first, then docs/ in the order of mkdocs.yml's nav.

The pages are parsed when the test runs, so a command added to one is tested without editing
this file. Commands are the lines of their shell code blocks (fenced ```sh / ```bash / ```shell /
```console, and indented four-space blocks such as the one under "Usage") that start with
`quadbake` or `python -m quadbake`. Each runs through `bash -c` (so `> my_gait.yaml` and the
trailing `# comments` behave as in a shell) with the copy as its working directory, `quadbake`
resolved to the console script of the interpreter running the tests and `python` to that
interpreter, so nothing needs installing; later commands may use earlier outputs
(`--measure horse.glb`). A command shown twice (the README's, again in docs/usage.md) runs once.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, SCRIPT, documentation_pages

# Fenced blocks whose lines are shell commands (```console lines may carry a `$ ` prompt).
SHELL_FENCES = {"sh", "bash", "shell", "console", "shell-session", "zsh"}
# A command this test runs: the console script, or the package run as a module.
QUADBAKE = re.compile(r"^(?:quadbake|python(?:3(?:\.\d+)?)? -m quadbake)(?:\s|$)")
# The README's `make` targets are not run: `make test` would run this test again (and the whole
# suite, with Node.js and Blender), `make bench` takes minutes, `make demo` and the others set up
# .venv or rewrite tracked files. What a later command needs from one of them is made instead:
# `make demo` bakes horse.glb from gaits/amble.yaml (its Makefile recipe), which the README's
# `quadbake --measure horse.glb` may rely on.
MAKE = re.compile(r"^make(?:\s|$)")
STAND_INS = {"demo": "quadbake --gait gaits/amble.yaml -o horse.glb"}
# The README shows ten commands and the pages 23 more (33 in all, each run once): finding
# fewer means the parser broke.
FEWEST_README_COMMANDS = 10
FEWEST_COMMANDS = 30


def shell_lines(markdown: str) -> list[tuple[int, str]]:
    """(line number, command) for every line of the shell code blocks of a Markdown text:
    fenced blocks tagged as a shell, and indented (four spaces or a tab) blocks, which start
    after a blank line outside any fence. Backslash continuations are joined and a console
    block's `$ ` prompt removed."""
    found: list[tuple[int, str]] = []
    fence: str | None = None  # the opening fence's backticks or tildes, while inside one
    fence_is_shell = False
    in_indented = False
    previous_blank = True
    pending: tuple[int, str] | None = None  # a line ending in a backslash, and its start

    def add(number: int, text: str) -> None:
        nonlocal pending
        if pending is not None:
            number, text = pending[0], pending[1] + " " + text.strip()
            pending = None
        if text.endswith("\\"):
            pending = (number, text[:-1].rstrip())
            return
        if text.startswith("$ "):
            text = text[2:]
        if text.strip():
            found.append((number, text.strip()))

    for number, line in enumerate(markdown.splitlines(), start=1):
        stripped = line.strip()
        if fence is not None:
            if stripped.startswith(fence) and not stripped[len(fence):].strip():
                fence = None
            elif fence_is_shell:
                add(number, line.strip())
            previous_blank = False
            continue
        opening = re.match(r"^ {0,3}(`{3,}|~{3,})\s*([\w+-]*)", line)
        if opening:
            fence, fence_is_shell = opening.group(1), opening.group(2).lower() in SHELL_FENCES
            in_indented = previous_blank = False
            continue
        indented = line.startswith(("    ", "\t")) and bool(stripped)
        if indented and (in_indented or previous_blank):
            in_indented = True
            add(number, stripped)
        elif stripped:
            in_indented = False
        previous_blank = not stripped
    return found


def readme_commands(markdown: str) -> tuple[list[tuple[int, str]], list[tuple[int, str]]]:
    """The README's quadbake commands to run, in order, and its skipped `make` lines."""
    run, skipped = [], []
    for number, line in shell_lines(markdown):
        if QUADBAKE.match(line):
            run.append((number, line))
        elif MAKE.match(line):
            skipped.append((number, line))
    return run, skipped


def fresh_copy(destination: Path) -> Path:
    """The checkout's tracked files, as they are in the working tree (uncommitted edits
    included, files deleted there left out), copied into `destination`; never .venv."""
    listed = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True,
                            check=True).stdout.decode().split("\0")
    copied = 0
    for name in filter(None, listed):
        if name.split("/")[0].startswith(".venv"):
            continue
        source = ROOT / name
        if source.is_symlink() or source.is_file():  # not a deleted file or a submodule
            target = destination / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target, follow_symlinks=False)
            copied += 1
    assert copied and (destination / "README.md").is_file() and (destination / "quadbake").is_dir()
    return destination


def as_run(command: str) -> str:
    """The README's command with its program resolved: `quadbake` to the console script of
    the interpreter running the tests, `python` to that interpreter."""
    program, _, rest = command.partition(" ")
    executable = SCRIPT if program == "quadbake" else Path(sys.executable)
    return f"{shlex.quote(str(executable))} {rest}".rstrip()


def test_the_readme_finds_shell_commands_in_fenced_and_indented_blocks():
    markdown = "\n".join([
        "Text", "", "    quadbake --list-presets   # listed", "    make demo", "",
        "```yaml", "    quadbake --not-a-command", "```", "",
        "```console", "$ quadbake --gait walk \\", "    -o walk.glb", "```", "",
        "```bash", "python -m quadbake --help", "```", "",
        "A paragraph", "    quadbake --continuation-of-a-paragraph", "",
    ])
    run, skipped = readme_commands(markdown)
    assert run == [(3, "quadbake --list-presets   # listed"),
                   (11, "quadbake --gait walk -o walk.glb"), (16, "python -m quadbake --help")]
    assert skipped == [(4, "make demo")]


@pytest.mark.slow  # every command of the README: 35-95 s
def test_every_readme_command_runs_in_a_fresh_copy(tmp_path):
    assert SCRIPT.is_file(), "the console script is installed by `make test` (pip install -e .)"
    bash = shutil.which("bash")
    assert bash, "bash is needed to run the README's commands as a shell would"
    copy = fresh_copy(tmp_path / "checkout")
    commands, skipped, seen = [], [], set()
    for page in documentation_pages(copy):
        name = str(page.relative_to(copy))
        run_here, skipped_here = readme_commands(page.read_text())
        if name == "README.md":
            assert len(run_here) >= FEWEST_README_COMMANDS, \
                f"found only {len(run_here)} quadbake commands in README.md: {run_here}"
        for number, command in run_here:
            bare = command.split(" #")[0].strip()  # the command without its comment
            if bare not in seen:
                seen.add(bare)
                commands.append((f"{name}:{number}", command))
        skipped += [(f"{name}:{number}", line) for number, line in skipped_here]
    assert len(commands) >= FEWEST_COMMANDS, \
        f"found only {len(commands)} quadbake commands in the documentation: {commands}"

    env = dict(os.environ)
    # The copy's package, not the checkout's editable install, is the one that runs.
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(copy), env.get("PYTHONPATH")]))
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])

    def run(command: str) -> subprocess.CompletedProcess:
        return subprocess.run([bash, "-c", as_run(command)], cwd=copy, env=env, text=True,
                              capture_output=True, stdin=subprocess.DEVNULL, timeout=300)

    failures = []
    for where, line in skipped:
        target = line.split()[1] if len(line.split()) > 1 else ""
        if target in STAND_INS:
            done = run(STAND_INS[target])
            assert done.returncode == 0 and "Traceback" not in done.stderr, \
                f"the stand-in for {where} `{line}` failed:\n{done.stderr}"
    for where, command in commands:
        done = run(command)
        if done.returncode != 0 or "Traceback" in done.stderr:
            failures.append(f"{where}: `{command}` exited with status "
                            f"{done.returncode}; stderr:\n{done.stderr.rstrip()}")
    # Later commands use earlier outputs, so the first failure listed is the one to read first.
    assert not failures, f"{len(failures)} of {len(commands)} documented commands failed:\n\n" \
        + "\n\n".join(failures)
