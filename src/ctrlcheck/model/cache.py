r"""On-disk cache of derived symbolic models: data only, authenticated, locked per key.

Symbolic derivation (Christoffel symbols of a spatial chain) is the slow step, so its result is
stored under ``$CTRLCHECK_CACHE_DIR`` (default ``~/.cache/ctrlcheck``) in ``models/``, as the
JSON form of `ctrlcheck.model.exprjson` (never a pickle). An entry is::

    ctrlcheck-model-cache 2 <HMAC-SHA256 of the key and the rest under the user's key, hex>\n
    <JSON document: {"key": ..., "document": {...}}>

The key covers the spec text, the hash of the source of the code that derives a model
(`ctrlcheck.model.cacheauth.DERIVATION_SOURCES`), ctrlcheck's version, the derivation version,
the format version and the sympy version. The HMAC is computed with the per-user secret key of
`ctrlcheck.model.cacheauth` (kept outside the cache folder), so an entry someone else wrote or
copied in, however well-formed, is not authenticated: it is ignored with one warning line and
re-derived. An entry that is truncated, corrupt, not UTF-8, unreadable, for another key or
outside the format is ignored the same way. The cache folder must pass
`ctrlcheck.model.cachedir.trusted_dir` (owned by the user, not writable by others); an
unwritable folder or an unusable key just means no caching. Set ``CTRLCHECK_NO_CACHE=1`` to
bypass it. See docs/cache.md.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

import sympy as sp

from ctrlcheck import __version__
from ctrlcheck.model import cacheauth, cachedir, exprjson
from ctrlcheck.model.derive import DERIVATION_VERSION, SymbolicLinear, SymbolicModel

MAGIC = b"ctrlcheck-model-cache 2 "
#: the HMAC domain of a model entry
DOMAIN = "model-entry"
#: an entry larger than this is ignored (bytes)
MAX_ENTRY_BYTES = 256 * 1024 * 1024
_CLEANED: set[Path] = set()


def cache_dir() -> Path:
    """Directory of the model cache."""
    env = os.environ.get("CTRLCHECK_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "ctrlcheck"


def cache_key(spec_text: str) -> str:
    """Hash of everything a derived model depends on."""
    h = hashlib.sha256()
    for part in (spec_text, cacheauth.derivation_digest(), DERIVATION_VERSION, __version__,
                 sp.__version__, f"{exprjson.FORMAT}/{exprjson.VERSION}"):
        h.update(part.encode("utf-8"))
        h.update(b"\0")
    return h.hexdigest()


def enabled() -> bool:
    """Return False when ``CTRLCHECK_NO_CACHE`` is set."""
    return not os.environ.get("CTRLCHECK_NO_CACHE")


class Unauthenticated(ValueError):
    """An entry whose HMAC is not ours (written under another key, planted, or damaged)."""


def auth_key() -> bytes | None:
    """Return the user's cache key (`cacheauth.user_key`; refused inside the cache folder)."""
    return cacheauth.user_key(cache_dir())


def models_dir() -> Path | None:
    """Return the trusted ``models/`` folder, or None (no caching, also without a key)."""
    root = cachedir.trusted_dir(cache_dir())
    if root is None or auth_key() is None:
        return None
    folder = cachedir.trusted_dir(root / "models", private=True)
    if folder is not None and folder not in _CLEANED:
        _CLEANED.add(folder)
        cachedir.clean_legacy(folder, ("*.pkl", "tmp*.tmp"))  # pickles are never read
    return folder


def _entry(folder: Path, key: str) -> Path:
    return folder / f"{key}.json"


def load(key: str, folder: Path | None = None) -> SymbolicModel | SymbolicLinear | None:
    """Return the cached model for ``key``, or None (absent, or ignored with one warning)."""
    folder = folder or models_dir()
    if folder is None:
        return None
    path = _entry(folder, key)
    raw = cachedir.read_entry(path, MAX_ENTRY_BYTES, "the model cache entry")
    if raw is None:
        return None
    try:
        return _parse(raw, key)
    except Unauthenticated:
        cacheauth.foreign_entry(folder, "model cache entries")
        return None
    except (ValueError, RecursionError, MemoryError) as exc:
        cachedir.warn_once(f"ignoring the model cache entry {path}: {exc}; re-deriving")
        return None


def _require_key() -> bytes:
    k = auth_key()
    if k is None:
        raise ValueError("no usable cache key (docs/cache.md)")
    return k


def _parse(raw: bytes, key: str) -> SymbolicModel | SymbolicLinear:
    if len(raw) > MAX_ENTRY_BYTES:
        raise ValueError(f"larger than {MAX_ENTRY_BYTES} bytes")
    head, nl, body = raw.partition(b"\n")
    if not nl or not head.startswith(MAGIC):
        raise ValueError("not a ctrlcheck model cache entry of this version")
    # authenticated before anything of the body is parsed (it covers damage too)
    if not cacheauth.verify(_require_key(), head[len(MAGIC):], DOMAIN, key.encode(), body):
        raise Unauthenticated("not authenticated by this user's cache key")
    try:
        doc: Any = json.loads(body.decode("utf-8"))
    except UnicodeDecodeError:
        raise ValueError("not valid UTF-8") from None
    if not isinstance(doc, dict) or doc.get("key") != key:
        raise ValueError("the entry belongs to another key")
    return exprjson.decode(doc.get("document"))


def serialize(key: str, sym: SymbolicModel | SymbolicLinear) -> bytes:
    """Return the bytes of the signed cache entry of ``sym``.

    Raises `exprjson.Unsupported` outside the format, ValueError without a cache key.
    """
    body = json.dumps({"key": key, "document": exprjson.encode(sym)},
                      separators=(",", ":"), ensure_ascii=True).encode("ascii")
    mac = cacheauth.sign(_require_key(), DOMAIN, key.encode(), body)
    return MAGIC + mac.encode("ascii") + b"\n" + body


def store(key: str, obj: SymbolicModel | SymbolicLinear, folder: Path | None = None) -> None:
    """Store ``obj`` atomically; failures to write are ignored (the cache is optional)."""
    folder = folder or models_dir()
    if folder is None:
        return
    try:
        data = serialize(key, obj)
    except (exprjson.Unsupported, ValueError):
        return  # outside the format: not cached (re-derived next time)
    try:
        cachedir.atomic_write(_entry(folder, key), data, mode=0o600)
    except OSError:
        pass


def load_or_derive(key: str, derive: Any) -> SymbolicModel | SymbolicLinear:
    """Return the cached model of ``key``, else ``derive()`` stored under a per-key lock.

    Several processes asking for the same key at once derive it once: the first takes the
    lock file ``models/<key>.lock`` (``flock``), the others wait for it (at most
    `cachedir.LOCK_TIMEOUT` seconds) and then read the entry it stored.
    """
    folder = models_dir()
    if folder is None:
        return derive()  # type: ignore[no-any-return]
    sym = load(key, folder)
    if sym is not None:
        return sym
    with cachedir.key_lock(folder / f"{key}.lock"):
        sym = load(key, folder)
        if sym is None:
            sym = derive()
            store(key, sym, folder)
    return sym
