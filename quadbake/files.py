"""Writing output files so that a failed run never leaves or clobbers one."""

from __future__ import annotations

import glob
import itertools
import os
import time
from pathlib import Path
from typing import Callable

from . import interrupts
from .errors import QuadbakeError


def check_folder(path: Path) -> None:
    """Fail early, before any work, if `path` could not be written.

    That is where it is a folder. Or the folders it needs cannot be made where they would go.
    They are made as it is written.
    """
    if path.is_dir():
        raise QuadbakeError("is a folder; expected a file name", file=str(path))
    check_can_make(path.parent if str(path.parent) else Path("."), str(path))


def check_can_make(folder: Path, named: str) -> None:
    """Fail if `folder` is not a folder that exists or could be made, and written in.

    Its nearest existing ancestor must be a folder this process may write in.
    """
    existing = folder
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise QuadbakeError(f"{str(existing)!r} is a file; expected a folder", file=named)
    if not os.access(existing, os.W_OK | os.X_OK):
        raise QuadbakeError(f"cannot write in folder {str(existing)!r} (permission denied)",
                            file=named)


# A temporary file a run leaves beside its target: `.<stem>.<pid>-<n>-<random>.partial<suffix>`.
# One older than this (s) is from an earlier run, killed before it could remove it.
STALE_S = 60.0
# The n of the temporaries of this process. The process id and the count keep the writers of
# one machine apart. Four random bytes keep those of machines that share a folder apart, and
# make the name hard to guess. Made with O_EXCL, a name that is taken is never reused.
# tempfile.mkstemp would do the same, but importing tempfile (random, shutil, lzma) costs 5 ms
# of a bake's 0.3 s.
_TEMPORARIES = itertools.count()


def _remove_stale(folder: Path, path: Path) -> None:
    """Remove what killed runs left while writing `path`: its temporaries older than STALE_S.

    A run still writing one keeps it fresh: it was made when that write began.
    """
    started = time.time()
    for stale in folder.glob(f".{glob.escape(path.stem)}.*.partial{glob.escape(path.suffix)}"):
        try:
            if started - stale.stat().st_mtime > STALE_S:
                stale.unlink()
        except OSError:
            pass


def write_atomically(path: Path, write: Callable[[Path], object]) -> None:
    """Call write(temporary_path) beside `path`, then rename it over `path`.

    The folders it needs are made. Stale temporaries of earlier runs for `path` are removed
    first.

    write may replace the (empty) temporary file rather than write into it.

    The temporary file sits in the same folder: a rename is atomic only within one file system.
    On any failure it is removed, and whatever was at `path` stays as it was.
    """
    check_folder(path)
    folder = path.parent if str(path.parent) else Path(".")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise QuadbakeError(f"cannot make its folder ({error.strerror})", file=str(path)) from None
    _remove_stale(folder, path)
    temporary_path: Path | None = None
    try:
        # Ctrl-C and SIGTERM wait until the name of the temporary file is kept. They arrive
        # inside this try. Between its making and that, the file would be left behind.
        with interrupts.held():
            try:
                temporary_path = _make_temporary(folder, path)
            except OSError as error:
                raise QuadbakeError(f"cannot write here ({error.strerror})",
                                    file=str(path)) from None
        write(temporary_path)
        os.chmod(temporary_path, 0o644)
        os.replace(temporary_path, path)
    except OSError as error:
        _discard(temporary_path)
        raise QuadbakeError(f"cannot write ({error.strerror})", file=str(path)) from None
    except BaseException:
        _discard(temporary_path)
        raise


def _make_temporary(folder: Path, path: Path) -> Path:
    """Make an empty file beside `path` that no other process or call has. Only its owner may
    read it (0o600) until it is renamed."""
    while True:
        # The real suffix goes last: some libraries (usd-core) pick the format from it.
        number = f"{os.getpid()}-{next(_TEMPORARIES)}-{os.urandom(4).hex()}"
        temporary = folder / f".{path.stem}.{number}.partial{path.suffix}"
        try:
            os.close(os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
            return temporary
        except FileExistsError:  # another writer's, or one a killed run left: the next name
            continue


def _discard(temporary_path: Path | None) -> None:
    """Remove a temporary file, with Ctrl-C and SIGTERM waiting meanwhile.

    A worker of a batch gets both: Ctrl-C from the terminal, SIGTERM from its parent. The second
    may arrive in the handler of the first, before the removal. It would leave the file behind.
    One that arrives before they are held is caught. The removal is tried again, and then it is
    raised.
    """
    late: BaseException | None = None
    while temporary_path is not None:
        try:
            with interrupts.held():
                temporary_path.unlink(missing_ok=True)
            break
        except BaseException as error:  # stopping, but the file goes first
            late = error
    if late is not None:
        raise late


def write_bytes(path: Path, data: bytes) -> None:
    write_atomically(path, lambda temporary: temporary.write_bytes(data))
