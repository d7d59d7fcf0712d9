"""What a cache entry is keyed by and signed with: the code that made it and the user's key.

Two things decide whether ctrlcheck may use what it finds in its caches (docs/cache.md):

- **The code that made the entry.** Each cache names the source files that produce its
  content (`DERIVATION_SOURCES` for derived models, `GENERATOR_SOURCES` for generated
  simulator modules); `source_digest` hashes their bytes, read from the installed package
  once per process on first use (about 0.1 ms per file). The digest is part of every key, so
  an edit of ``derive.py`` or of the kernel's template never serves an entry made by the old
  code, whether or not a version constant was bumped.
- **Who wrote it.** Every entry that decides a verdict or runs code carries an HMAC-SHA256
  (`sign`, `verify`) under a per-user secret key kept *outside* the cache folders: the file
  ``$CTRLCHECK_CACHE_KEY_FILE``, else ``$XDG_CONFIG_HOME/ctrlcheck/cache.key``, else
  ``~/.config/ctrlcheck/cache.key`` (`key_file`). It is created on first use (32 bytes of
  `secrets.token_bytes`, mode 0600, atomically: a temporary file hard-linked into place, so
  two processes never end up with different keys). A key file that is not a regular file
  owned by the user, is readable or writable by group or others, sits in a folder others may
  write, or lies inside a cache folder is refused with one warning line and the run goes on
  without caches. A cache copied in from another machine or user (a CI cache restore) then
  fails authentication and is rebuilt (one warning line), never trusted.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import hmac
import os
import secrets
import stat
from collections.abc import Iterable
from pathlib import Path

from ctrlcheck.model import cachedir

#: the package's root folder (``src/ctrlcheck``)
PACKAGE = Path(__file__).resolve().parents[1]
#: source files (globs relative to the package) whose code produces a derived model: the
#: derivation, its data format, and the spec parsing that turns the text into its input
DERIVATION_SOURCES = ("model/derive.py", "model/exprjson.py", "model/cache.py", "spec/*.py")
#: source files whose code produces a generated simulator module: the generator, the templates
#: it copies (kernel, controller, indices, rigid-body algorithms), the integer codes, the
#: printer of the symbolic model and the packing of chains into the parameter array
GENERATOR_SOURCES = ("simulate/codegen.py", "simulate/model_source.py", "simulate/codes.py",
                     "simulate/rigidbody.py", "simulate/_*.py", "model/chain.py",
                     "spec/expr.py")
KEY_BYTES = 32
#: a key file longer than this is refused (bytes)
MAX_KEY_BYTES = 4096
_KEYS: dict[tuple[str, tuple[str, ...]], bytes | None] = {}


@functools.cache
def source_digest(patterns: tuple[str, ...]) -> str:
    """Hex sha256 of the package files matching ``patterns`` (names and bytes, sorted).

    Parameters
    ----------
    patterns
        Globs relative to the package folder, e.g. ``("model/derive.py", "spec/*.py")``.

    Returns
    -------
    str
        The digest; a pattern matching no file enters as its text with ``missing``.
    """
    h = hashlib.sha256()
    for pattern in patterns:
        files = sorted(PACKAGE.glob(pattern))
        if not files:
            h.update(f"{pattern}:missing\0".encode())
        for f in files:
            h.update(f.relative_to(PACKAGE).as_posix().encode() + b"\0")
            try:
                h.update(hashlib.sha256(f.read_bytes()).digest())
            except OSError:
                h.update(b"unreadable")
            h.update(b"\0")
    return h.hexdigest()


def derivation_digest() -> str:
    """`source_digest` of `DERIVATION_SOURCES`."""
    return source_digest(DERIVATION_SOURCES)


def generator_digest() -> str:
    """`source_digest` of `GENERATOR_SOURCES`."""
    return source_digest(GENERATOR_SOURCES)


def key_file() -> Path:
    """Path of the user's cache key (it need not exist yet)."""
    env = os.environ.get("CTRLCHECK_CACHE_KEY_FILE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "ctrlcheck" / "cache.key"


def user_key(*cache_folders: Path) -> bytes | None:
    """Return the user's secret cache key, created on first use; None (one warning) if unusable.

    Parameters
    ----------
    cache_folders
        The cache folders in use: a key file inside one of them is refused (whoever restores
        the folder would hold the key).

    Returns
    -------
    bytes or None
        The key; None means: no caching in this process.
    """
    path = key_file()
    memo = (str(path), tuple(str(f) for f in cache_folders))
    if memo not in _KEYS:
        _KEYS[memo] = _load_key(path, cache_folders)
    return _KEYS[memo]


def _load_key(path: Path, cache_folders: Iterable[Path]) -> bytes | None:
    real = Path(os.path.realpath(path))
    for folder in cache_folders:
        root = Path(os.path.realpath(folder))
        if real == root or root in real.parents:
            return _refuse(path, f"it lies inside the cache folder {folder}; keep it outside "
                           "(CTRLCHECK_CACHE_KEY_FILE)")
    parent = path.parent
    try:
        parent.mkdir(mode=0o700, parents=True, exist_ok=True)
        pst = parent.stat()
    except OSError as exc:
        return _refuse(path, f"cannot create its folder ({exc})")
    reason = cachedir.unsafe_reason(parent, pst)
    if reason is not None:
        return _refuse(path, reason)
    try:
        return _read_key(path)
    except FileNotFoundError:
        pass
    except OSError as exc:
        return _refuse(path, f"cannot read it ({exc})")
    except ValueError as exc:
        return _refuse(path, str(exc))
    try:
        return _create_key(path)
    except OSError as exc:
        return _refuse(path, f"cannot create it ({exc})")
    except ValueError as exc:
        return _refuse(path, str(exc))


def _refuse(path: Path, reason: str) -> bytes | None:
    cachedir.warn_once(f"not using the cache key {path}: {reason}; running without caches "
                       "(docs/cache.md)")
    return None


def _read_key(path: Path) -> bytes:
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0))
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise ValueError("it is not a regular file")
        if st.st_uid != os.getuid():
            raise ValueError(f"it is owned by uid {st.st_uid}, not by the current user "
                             f"({os.getuid()})")
        if st.st_mode & 0o077:
            raise ValueError(f"it is readable or writable by group or others (mode "
                             f"{stat.S_IMODE(st.st_mode):04o}); run `chmod 600` on it, or "
                             "delete it to have a new key made (the caches are then rebuilt)")
        data = os.read(fd, MAX_KEY_BYTES + 1)
    finally:
        os.close(fd)
    if not KEY_BYTES <= len(data) <= MAX_KEY_BYTES:
        raise ValueError(f"it holds {len(data)} bytes, not {KEY_BYTES} to {MAX_KEY_BYTES}")
    return data


def _create_key(path: Path) -> bytes:
    """Write a new key: a private temporary file, then a hard link (fails if one appeared)."""
    tmp = path.parent / f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
    try:
        with os.fdopen(fd, "wb") as fh:
            os.fchmod(fh.fileno(), 0o600)
            fh.write(secrets.token_bytes(KEY_BYTES))
            fh.flush()
            os.fsync(fh.fileno())
        with contextlib.suppress(FileExistsError):  # another process was first: use its key
            os.link(tmp, path)
    finally:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
    return _read_key(path)


def _mac(key: bytes, domain: str, parts: tuple[bytes, ...]) -> hmac.HMAC:
    mac = hmac.new(key, digestmod=hashlib.sha256)
    mac.update(domain.encode() + b"\0")
    for p in parts:  # length-prefixed: no two part lists give the same message
        mac.update(len(p).to_bytes(8, "big"))
        mac.update(p)
    return mac


def sign(key: bytes, domain: str, *parts: bytes) -> str:
    """Hex HMAC-SHA256 of ``parts`` under ``key``, separated by ``domain`` (the entry's kind).

    Parameters
    ----------
    key
        `user_key`.
    domain
        What is signed (``"model-entry"``, ``"sdp-entry"``, ``"sim-module"``, ...), so a
        signature of one kind never authenticates another.
    parts
        The signed bytes (e.g. the entry's key and body).

    Returns
    -------
    str
        64 hex digits.
    """
    return _mac(key, domain, parts).hexdigest()


def verify(key: bytes, mac_hex: bytes | str, domain: str, *parts: bytes) -> bool:
    """Return True when ``mac_hex`` is `sign` of the same arguments (constant-time compare)."""
    expected = _mac(key, domain, parts).hexdigest().encode()
    given = mac_hex.encode("ascii", "replace") if isinstance(mac_hex, str) else mac_hex
    return hmac.compare_digest(expected, given)


def foreign_entry(folder: Path, what: str) -> None:
    """Warn (once per folder and kind) that entries not authenticated by our key are rebuilt."""
    cachedir.warn_once(f"ignoring {what} in {folder} that are not authenticated by your cache "
                       f"key {key_file()} (copied from elsewhere, written under another key "
                       "or damaged); rebuilding them")
