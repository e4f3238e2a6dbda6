"""A stamp of phong's sources that clears its stale Numba cache files.

Numba's ``cache=True`` checks a kernel's own file only: a helper inlined from another
module (``phong.pipeline.pixel``, ``raster._kernels``, ``runtime.jit``...) or a constant
of ``raster.tables`` can change and the cached machine code still be loaded. At import,
phong compares a stamp of every source file of the package with the one stored beside
its cache files and, when a source changed, deletes the package's ``*.nbi`` / ``*.nbc``
files (they compile again). Cheap on the usual path: one ``stat`` a file (sizes and
modification times); the contents are hashed only when those changed, so touching a
file clears nothing.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

__all__ = ["check", "cache_dirs", "STAMP_NAME"]

STAMP_NAME = "phong-numba-stamp.json"
PACKAGE = Path(__file__).resolve().parent.parent  # src/phong


def _sources(package: Path) -> list[Path]:
    out = []
    for dirpath, dirnames, filenames in os.walk(package):
        dirnames[:] = sorted(d for d in dirnames if d != "__pycache__" and not d.startswith("."))
        out.extend(Path(dirpath) / f for f in sorted(filenames) if f.endswith(".py"))
    return out


def _stat_key(files: list[Path], package: Path) -> str:
    h = hashlib.blake2b(digest_size=16)
    for f in files:
        st = f.stat()
        h.update(f"{f.relative_to(package)}:{st.st_size}:{st.st_mtime_ns};".encode())
    return h.hexdigest()


def _content_key(files: list[Path], package: Path) -> str:
    h = hashlib.blake2b(digest_size=16)
    for f in files:
        h.update(str(f.relative_to(package)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def _subpath(d: Path) -> str:
    """Numba's name for a source directory's cache directory under a cache root
    (_CacheLocator.get_suitable_cache_subpath: the directory's name and the SHA-1 of its
    absolute path)."""
    path = os.path.abspath(d)
    return f"{os.path.split(path)[-1]}_{hashlib.sha1(path.encode()).hexdigest()}"


def cache_dirs(package: Path = PACKAGE, numba_cache_dir: str | None = None,
               files: list[Path] | None = None) -> list[Path]:
    """Where Numba keeps the package's cache files, the package directory's first: under
    NUMBA_CACHE_DIR when that is set (Numba's UserProvidedCacheLocator), else each module
    directory's ``__pycache__`` (InTreeCacheLocator)."""
    base = os.environ.get("NUMBA_CACHE_DIR", "") if numba_cache_dir is None else numba_cache_dir
    files = _sources(package) if files is None else files
    dirs = sorted({f.parent for f in files}, key=lambda d: (d != package, str(d)))
    if base:
        return [Path(base) / _subpath(d) for d in dirs]
    return [d / "__pycache__" for d in dirs]


def check(package: Path = PACKAGE, numba_cache_dir: str | None = None) -> int:
    """Delete the package's Numba cache files if its sources changed since the stamp was
    written (or no stamp exists); returns how many files were deleted. Never raises on a
    read-only or missing cache location: then there is nothing phong could clear."""
    try:
        files = _sources(package)
        key = _stat_key(files, package)
        stamp = cache_dirs(package, numba_cache_dir, [package / "__init__.py"])[0] / STAMP_NAME
        try:
            old = json.loads(stamp.read_text())
        except (OSError, ValueError):
            old = {}
        if old.get("stat") == key:
            return 0
        content = _content_key(files, package)
        removed = 0
        if old.get("content") != content:
            for d in cache_dirs(package, numba_cache_dir, files):
                if d.is_dir():
                    for f in d.iterdir():
                        if f.suffix in (".nbi", ".nbc"):
                            f.unlink(missing_ok=True)
                            removed += 1
        stamp.parent.mkdir(parents=True, exist_ok=True)
        tmp = stamp.with_name(f"{STAMP_NAME}.{os.getpid()}")
        tmp.write_text(json.dumps({"stat": key, "content": content}))
        os.replace(tmp, stamp)
        return removed
    except OSError:
        return 0
