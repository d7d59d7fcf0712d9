"""Files that ctrlcheck keeps on disk: trusted cache folders, atomic writes, per-key locks.

The trust model (docs/cache.md):

- A cache folder is used only if it is a directory **owned by the current user** and **not
  writable by group or others** (as pip and ssh require of their folders). Folders ctrlcheck
  creates get mode 0700. A folder that fails the check is refused with one warning line and the
  run goes on without that cache (compiled code then goes to a private temporary folder).
- Every write is atomic (`atomic_write`): a temporary file in the same folder, fsync, rename,
  fsync of the folder; a kill at any moment leaves the old or the new file, never a truncated one.
  Temporary files of dead processes are removed by the next write into that folder.
- `key_lock` serializes the computation of one cache key across processes (``fcntl.flock`` on a
  lock file next to the entry, with a timeout after which the caller computes unlocked).

Warnings go through the ``ctrlcheck.cache`` logger, each distinct message once per process;
without logging configured, Python prints a WARNING record as its bare message on stderr (one
line), which is what the CLI shows.
"""

from __future__ import annotations

import contextlib
import errno
import logging
import os
import secrets
import stat
import time
from collections.abc import Iterator
from pathlib import Path

log = logging.getLogger("ctrlcheck.cache")
_WARNED: set[str] = set()
_CLEANED: set[Path] = set()
#: seconds a process waits for another one computing the same cache key
LOCK_TIMEOUT = 600.0
#: a temporary file whose writer is gone (or older than this, in seconds) is removed
STALE_TEMP_AGE = 24 * 3600.0


def warn_once(message: str) -> None:
    """Log ``message`` as a warning, once per process."""
    if message in _WARNED:
        return
    _WARNED.add(message)
    log.warning("warning: %s", message)


def unsafe_reason(path: Path, st: os.stat_result) -> str | None:
    """Why a folder must not hold code, cached models or the cache key, or None when it may.

    Parameters
    ----------
    path
        The folder.
    st
        Its ``stat``.

    Returns
    -------
    str or None
        The reason (one line), or None.
    """
    if not stat.S_ISDIR(st.st_mode):
        return f"{path} is not a directory"
    if st.st_uid != os.getuid():
        return f"{path} is owned by uid {st.st_uid}, not by the current user ({os.getuid()})"
    if st.st_mode & 0o022:
        return (f"{path} is writable by group or others (mode {stat.S_IMODE(st.st_mode):04o}); "
                "run `chmod go-w` on it or choose another CTRLCHECK_CACHE_DIR")
    for parent in path.resolve().parents:
        try:
            pst = parent.stat()
        except OSError:
            continue
        if pst.st_mode & stat.S_ISVTX:
            continue  # like /tmp: others may not rename what is ours
        if pst.st_mode & 0o022 or pst.st_uid not in (os.getuid(), 0):
            return (f"{parent} (a parent of {path}) is writable by another user, who could "
                    "replace the cache folder")
    return None


def trusted_dir(path: Path, *, private: bool = False) -> Path | None:
    """``path`` created if needed (mode 0700) and checked; None when it must not be used.

    Parameters
    ----------
    path
        The folder.
    private
        Also require (by tightening, since we own it) mode 0700: for folders that hold code.

    Returns
    -------
    Path or None
        ``path``, or None if it cannot be created (silently: no caching) or fails the trust
        check (one warning line).
    """
    try:
        path.mkdir(mode=0o700, parents=True, exist_ok=True)
        st = path.stat()
    except OSError:
        return None
    reason = unsafe_reason(path, st)
    if reason is not None:
        warn_once(f"not using the cache folder: {reason}")
        return None
    if private and stat.S_IMODE(st.st_mode) & 0o077:
        try:
            os.chmod(path, 0o700)
        except OSError:
            return None
    if not os.access(path, os.W_OK | os.X_OK):
        return None
    return path


def code_dir(folder: Path) -> Path | None:
    """``folder`` if it may hold generated code and numba's cache, else None (one warning).

    The folder must pass `trusted_dir` and is made private (0700). numba writes its index
    (``.nbi``, a pickle) and machine code (``.nbc``) into ``__pycache__`` next to the module,
    or into ``$NUMBA_CACHE_DIR`` when that is set, which must then pass the same check. Each
    module sits in a subfolder named by an HMAC under the user's cache key
    (`ctrlcheck.simulate.codegen`), so those pickles are only looked up where nobody without
    the key can have put one (docs/cache.md).
    """
    d = trusted_dir(folder, private=True)
    if d is None:
        return None
    if d not in _CLEANED:
        _CLEANED.add(d)
        clean_legacy(d, ("tmp*.tmp",))  # mkstemp leftovers of versions before 0700 folders
    numba_dir = os.environ.get("NUMBA_CACHE_DIR")
    if numba_dir and trusted_dir(Path(numba_dir), private=True) is None:
        return None
    return d


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_stale_temps(folder: Path, name: str) -> None:
    """Remove ``.<name>.<pid>.*.tmp`` left by dead processes (ours only) in ``folder``."""
    try:
        entries = list(folder.glob(f".{glob_escape(name)}.*.tmp"))
    except OSError:
        return
    now = time.time()
    for p in entries:
        parts = p.name[len(name) + 2:].split(".")
        try:
            st = p.lstat()
            if st.st_uid != os.getuid() or not stat.S_ISREG(st.st_mode):
                continue
            pid = int(parts[0])
        except (OSError, ValueError, IndexError):
            continue
        if not _pid_alive(pid) or now - st.st_mtime > STALE_TEMP_AGE:
            with contextlib.suppress(OSError):
                p.unlink()


def clean_legacy(folder: Path, patterns: tuple[str, ...]) -> None:
    """Remove files of older ctrlcheck versions that are never read any more.

    Only ours, regular and matching ``patterns``: e.g. pickled model entries and their
    ``tmp*.tmp`` leftovers.
    """
    now = time.time()
    for pattern in patterns:
        try:
            entries = list(folder.glob(pattern))
        except OSError:
            continue
        for p in entries:
            try:
                st = p.lstat()
            except OSError:
                continue
            if st.st_uid != os.getuid() or not stat.S_ISREG(st.st_mode):
                continue
            if p.suffix == ".tmp" and now - st.st_mtime < 3600:
                continue  # perhaps an older version writing right now
            with contextlib.suppress(OSError):
                p.unlink()


def glob_escape(text: str) -> str:
    """``text`` with glob metacharacters escaped."""
    return "".join(f"[{c}]" if c in "*?[]" else c for c in text)


def read_entry(path: Path, limit: int, what: str) -> bytes | None:
    """Read at most ``limit`` + 1 bytes of a cache file (None when it is absent or unreadable).

    Parameters
    ----------
    path
        The entry.
    limit
        Its size limit: a longer file is returned with ``limit`` + 1 bytes, so the caller
        sees it is too long without reading all of it.
    what
        How the warning names the entry when it cannot be read (e.g. "the model cache
        entry"); an empty string silences the warning.

    Returns
    -------
    bytes or None
        The bytes read.
    """
    try:
        with path.open("rb") as fh:
            return fh.read(limit + 1)
    except FileNotFoundError:
        return None
    except OSError as exc:
        if what:
            warn_once(f"ignoring {what} {path}: cannot read it ({exc})")
        return None


def atomic_write(path: Path | str, data: str | bytes, *, mode: int | None = None) -> Path:
    """Write a file atomically: temporary file in the same folder, fsync, rename, fsync folder.

    Parameters
    ----------
    path
        The file. A symlink is followed: its target is replaced, the link stays.
    data
        Text (written as UTF-8) or bytes.
    mode
        Permission bits of the new file. Default: those of the file it replaces, or
        ``0666 & ~umask`` for a new file.

    Returns
    -------
    Path
        The file actually written (the symlink's target for a link).
    """
    target = Path(os.path.realpath(path)) if os.path.islink(path) else Path(path)
    folder = target.parent
    folder.mkdir(parents=True, exist_ok=True)
    clean_stale_temps(folder, target.name)
    if mode is None:
        try:
            mode = stat.S_IMODE(target.stat().st_mode)
        except OSError:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
    payload = data.encode("utf-8") if isinstance(data, str) else data
    tmp = folder / f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(payload)
            fh.flush()
            os.fchmod(fh.fileno(), mode)
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    _fsync_dir(folder)
    return target


@contextlib.contextmanager
def key_lock(lock_path: Path, *, timeout: float = LOCK_TIMEOUT) -> Iterator[bool]:
    """Hold an exclusive ``flock`` on ``lock_path`` while the block runs.

    Yields True when the lock is held, False when it could not be taken (no lock support, an
    unwritable folder, or ``timeout`` seconds passed): the caller then proceeds unlocked.
    """
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield False
        return
    try:
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o600)
    except OSError:
        yield False
        return
    held = False
    try:
        deadline = time.monotonic() + timeout
        delay = 0.01
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                held = True
                break
            except OSError as exc:
                if exc.errno not in (errno.EAGAIN, errno.EACCES, errno.EWOULDBLOCK):
                    break
            if time.monotonic() >= deadline:
                warn_once(f"waited {timeout:g} s for {lock_path}; computing without the lock")
                break
            time.sleep(delay)
            delay = min(delay * 2, 0.5)
        yield held
    finally:
        if held:
            with contextlib.suppress(OSError):
                fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
