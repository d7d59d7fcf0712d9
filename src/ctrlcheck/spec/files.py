"""Read an input file (a spec, a URDF, anything a spec names) in bounded time and memory.

Only regular files are read. The path is resolved (symlinks followed) and ``stat``-ed
first, so a device, FIFO, socket or directory is refused without being opened (opening
some devices has side effects; reading ``/dev/zero`` never ends). The resolved path is
then opened with ``O_NONBLOCK | O_NOFOLLOW`` (a FIFO swapped in between cannot block the
open, a symlink swapped in is not followed), the open descriptor is ``fstat``-ed again
(still a regular file, the same inode, within the size limit), and at most
``limit + 1`` bytes are read, so a file that grows while it is read is refused too.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from ctrlcheck.spec import limits


class InputFileError(Exception):
    """An input file that cannot be read: ``str()`` is ``file[:line]: reason``."""

    def __init__(self, path: str | Path, reason: str, line: int | None = None):
        self.path = str(path)
        self.reason = reason
        self.line = line
        super().__init__(f"{self.path}{'' if line is None else f':{line}'}: {reason}")


def _kind(mode: int) -> str:
    for test, name in ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return name
    return "not a regular file"


def read_regular_file(path: str | Path, *, limit_name: str, what: str = "file") -> bytes:
    """Return the bytes of the regular file ``path``, at most ``limits.<limit_name>`` of them.

    Parameters
    ----------
    path
        The file (symlinks are followed to a regular file).
    limit_name
        Name of the size limit in `ctrlcheck.spec.limits` (``MAX_FILE_BYTES``), quoted in
        the error.
    what
        What the file is, for messages (``"spec file"``, ``"URDF file"``).

    Raises
    ------
    FileNotFoundError
        The file does not exist.
    InputFileError
        Not a regular file, larger than the limit, or unreadable (message names the file).
    """
    limit = int(getattr(limits, limit_name))
    p = Path(path)
    try:
        real = Path(os.path.realpath(p))
        st = os.stat(real)
    except FileNotFoundError:
        raise
    except (OSError, RuntimeError, ValueError) as exc:  # loops of symlinks, NUL in the path
        raise InputFileError(p, f"cannot read the {what}: {exc}") from None
    if not stat.S_ISREG(st.st_mode):
        via = "" if real == Path(os.path.abspath(p)) else f", via {real}"
        raise InputFileError(p, f"not a regular file ({_kind(st.st_mode)}{via}); "
                             f"give a {what}")
    if st.st_size > limit:
        raise InputFileError(p, f"the {what} has {st.st_size} bytes "
                             f"({limits.named(limit_name)})")
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOFOLLOW", 0)
    try:
        fd = os.open(real, flags)
    except OSError as exc:
        raise InputFileError(p, f"cannot read the {what}: {exc.strerror or exc}") from None
    with os.fdopen(fd, "rb") as fh:
        fst = os.fstat(fh.fileno())
        if not stat.S_ISREG(fst.st_mode) or (fst.st_ino, fst.st_dev) != (st.st_ino, st.st_dev):
            raise InputFileError(p, f"the {what} changed while it was opened "
                                 f"(now {_kind(fst.st_mode)}); give a regular file")
        if fst.st_size > limit:
            raise InputFileError(p, f"the {what} has {fst.st_size} bytes "
                                 f"({limits.named(limit_name)})")
        try:
            raw = fh.read(limit + 1)
        except OSError as exc:
            raise InputFileError(p, f"cannot read the {what}: {exc.strerror or exc}") from None
    if len(raw) > limit:
        raise InputFileError(p, f"the {what} has more than {limit} bytes "
                             f"({limits.named(limit_name)})")
    return raw


def decode_utf8(raw: bytes, path: str | Path, *, what: str = "file") -> str:
    """Decode ``raw`` as UTF-8; an `InputFileError` names the line of the first bad byte."""
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise InputFileError(path, f"the {what} is not UTF-8 text (byte "
                             f"{raw[exc.start]:#04x} at offset {exc.start})", line) from None
