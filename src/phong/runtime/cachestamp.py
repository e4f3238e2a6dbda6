"""A stamp of phong's sources that clears its stale Numba cache files.

Numba's ``cache=True`` checks a kernel's own file only: a helper inlined from another
module (``phong.pipeline.pixel``, ``raster._kernels``, ``runtime.jit``...) or a constant
of ``raster.tables`` can change and the cached machine code still be loaded. At import,
phong compares a stamp of every source file of the package with the one stored beside
its cache files. When a source changed, the cache files of every module that imports it,
directly or through other phong modules, are deleted (they compile again); a module
whose imports never reach the changed file keeps its cache. Cheap on the usual path:
one ``stat`` a file (sizes and modification times); contents are hashed and imports
parsed only when those changed, so touching a file clears nothing.
"""

from __future__ import annotations

import ast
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


def _content_hashes(files: list[Path], package: Path) -> dict[str, str]:
    return {str(f.relative_to(package)): hashlib.blake2b(f.read_bytes(), digest_size=16).hexdigest()
            for f in files}


def _module_name(f: Path, package: Path) -> tuple[str, ...]:
    parts = (package.name, *f.relative_to(package).with_suffix("").parts)
    return parts[:-1] if parts[-1] == "__init__" else parts


def _imported_files(f: Path, package: Path, modules: dict[tuple[str, ...], Path]) -> set[Path] | None:
    """The package's files that ``f`` imports (anywhere in it, relative imports too), or
    None when ``f`` does not parse (then it counts as importing everything)."""
    try:
        tree = ast.parse(f.read_bytes())
    except (SyntaxError, ValueError):
        return None
    here = _module_name(f, package)
    base = here if f.name == "__init__.py" else here[:-1]
    names: list[tuple[str, ...]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.extend(tuple(a.name.split(".")) for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            root = base[:len(base) - node.level + 1] if node.level else ()
            mod = (*root, *(node.module.split(".") if node.module else ()))
            names.append(mod)
            names.extend((*mod, a.name) for a in node.names)
    return {modules[n] for n in names if n in modules}


def _dependants(files: list[Path], package: Path, changed: set[Path]) -> set[Path]:
    """The files whose imports, followed through the package, reach a changed file (the
    changed files themselves included)."""
    modules = {_module_name(f, package): f for f in files}
    graph = {f: _imported_files(f, package, modules) for f in files}
    hit = set(changed)
    grew = True
    while grew:
        grew = False
        for f, deps in graph.items():
            if f not in hit and (deps is None or deps & hit):
                hit.add(f)
                grew = True
    return hit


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


def _remove(cache_dir: Path, stem: str | None) -> int:
    """Delete the Numba cache files in ``cache_dir`` of the module ``stem`` (Numba names
    them ``<module>.<qualname>-<line>.py<ver>.nbi`` / ``....nbc``), or all when None."""
    removed = 0
    if cache_dir.is_dir():
        for f in cache_dir.iterdir():
            if f.suffix in (".nbi", ".nbc") and (stem is None or f.name.startswith(stem + ".")):
                f.unlink(missing_ok=True)
                removed += 1
    return removed


def check(package: Path = PACKAGE, numba_cache_dir: str | None = None) -> int:
    """Delete the Numba cache files of every module that imports (through the package) a
    source changed since the stamp was written, all of them when there is no stamp or a
    file went away; returns how many files were deleted. Never raises on a read-only or
    missing cache location: then there is nothing phong could clear."""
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
        hashes = _content_hashes(files, package)
        old_hashes = old.get("files")
        removed = 0
        if not isinstance(old_hashes, dict) or set(old_hashes) - set(hashes):
            for d in cache_dirs(package, numba_cache_dir, files):
                removed += _remove(d, None)
        else:
            changed = {f for f in files if old_hashes.get(str(f.relative_to(package)))
                       != hashes[str(f.relative_to(package))]}
            if changed:
                for f in sorted(_dependants(files, package, changed)):
                    d = cache_dirs(package, numba_cache_dir, [f])[0]
                    removed += _remove(d, f.stem)
        stamp.parent.mkdir(parents=True, exist_ok=True)
        tmp = stamp.with_name(f"{STAMP_NAME}.{os.getpid()}")
        tmp.write_text(json.dumps({"stat": key, "files": hashes}))
        os.replace(tmp, stamp)
        return removed
    except OSError:
        return 0
