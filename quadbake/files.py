"""Writing output files so that a failed run never leaves or clobbers one."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable

from .errors import QuadbakeError


def check_folder(path: Path) -> None:
    """Fail early, before any work, if `path` could not be written for want of its folder."""
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise QuadbakeError(f"folder {str(folder)!r} does not exist", file=str(path))
    if path.is_dir():
        raise QuadbakeError("is a folder; expected a file name", file=str(path))


def write_atomically(path: Path, write: Callable[[Path], None]) -> None:
    """Call write(temporary_path) beside `path`, then rename it over `path`.

    write may replace the (empty) temporary file rather than write into it.

    The temporary file sits in the same folder (a rename is atomic only within one file system);
    on any failure it is removed and whatever was at `path` stays as it was.
    """
    check_folder(path)
    folder = path.parent if str(path.parent) else Path(".")
    try:
        # The real suffix goes last: some libraries (usd-core) pick the format from it.
        handle, temporary = tempfile.mkstemp(prefix=f".{path.stem}.",
                                             suffix=f".partial{path.suffix}", dir=folder)
    except OSError as error:
        raise QuadbakeError(f"cannot write here ({error.strerror})", file=str(path)) from None
    os.close(handle)
    temporary_path = Path(temporary)
    try:
        write(temporary_path)
        os.chmod(temporary_path, 0o644)
        os.replace(temporary_path, path)
    except OSError as error:
        temporary_path.unlink(missing_ok=True)
        raise QuadbakeError(f"cannot write ({error.strerror})", file=str(path)) from None
    except BaseException:
        temporary_path.unlink(missing_ok=True)
        raise


def write_bytes(path: Path, data: bytes) -> None:
    write_atomically(path, lambda temporary: temporary.write_bytes(data))
