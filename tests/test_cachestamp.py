"""phong.runtime.cachestamp: a changed source clears the package's Numba cache files."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

from phong.runtime import cachestamp


def _package(tmp_path: Path) -> Path:
    """kernels.py imports sub/helpers.py (relative), which imports sub/consts.py;
    other.py imports nothing."""
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "kernels.py").write_text("from .sub.helpers import h\n\nK = 1\n")
    (pkg / "other.py").write_text("O = 1\n")
    (pkg / "sub" / "helpers.py").write_text("def h(x):\n    from pkg.sub import consts\n"
                                            "    return x + consts.C\n")
    (pkg / "sub" / "consts.py").write_text("C = 1\n")
    return pkg


def _cache_files(pkg: Path) -> dict[str, list[Path]]:
    """Numba-named cache files (<module>.<qualname>-<line>.py<ver>.nbi / .nbc) per module."""
    files: dict[str, list[Path]] = {}
    for d, mod in ((pkg, "kernels"), (pkg, "other"), (pkg / "sub", "helpers"),
                   (pkg / "sub", "consts")):
        (d / "__pycache__").mkdir(exist_ok=True)
        for name in (f"{mod}.k-10.py311.nbi", f"{mod}.k-10.py311.1.nbc"):
            (d / "__pycache__" / name).write_bytes(b"x")
            files.setdefault(mod, []).append(d / "__pycache__" / name)
    return files


def _left(files: dict[str, list[Path]]) -> set[str]:
    return {mod for mod, fs in files.items() if all(f.exists() for f in fs)}


def test_no_stamp_yet_clears_every_cache_file(tmp_path):
    pkg = _package(tmp_path)
    files = _cache_files(pkg)
    other = pkg / "__pycache__" / "notes.txt"
    other.write_text("kept")
    assert cachestamp.check(pkg, "") == 8  # nothing is known to be fresh
    assert _left(files) == set()
    assert other.read_text() == "kept"  # only .nbi / .nbc files go
    files = _cache_files(pkg)
    assert cachestamp.check(pkg, "") == 0  # unchanged: kept
    assert _left(files) == {"kernels", "other", "helpers", "consts"}


def test_a_changed_source_clears_the_modules_that_import_it(tmp_path):
    pkg = _package(tmp_path)
    cachestamp.check(pkg, "")
    files = _cache_files(pkg)
    # a constant two imports away changes (what Numba's own check does not see)
    (pkg / "sub" / "consts.py").write_text("C = 2\n")
    assert cachestamp.check(pkg, "") == 6
    assert _left(files) == {"other"}
    files = _cache_files(pkg)
    (pkg / "other.py").write_text("O = 2\n")  # nothing imports it: only its own go
    assert cachestamp.check(pkg, "") == 2
    assert _left(files) == {"kernels", "helpers", "consts"}
    files = _cache_files(pkg)
    (pkg / "kernels.py").write_text("from .sub.helpers import h\n\nK = 2\n")
    assert cachestamp.check(pkg, "") == 2
    assert _left(files) == {"other", "helpers", "consts"}


def test_a_new_file_clears_what_imports_it_and_a_removed_file_clears_all(tmp_path):
    pkg = _package(tmp_path)
    cachestamp.check(pkg, "")
    files = _cache_files(pkg)
    (pkg / "new_module.py").write_text("")
    assert cachestamp.check(pkg, "") == 0  # nothing imports it yet
    (pkg / "other.py").write_text("from pkg import new_module\n")
    assert cachestamp.check(pkg, "") == 2
    assert _left(files) == {"kernels", "helpers", "consts"}
    files = _cache_files(pkg)
    (pkg / "new_module.py").unlink()
    assert cachestamp.check(pkg, "") == 8
    assert _left(files) == set()


def test_a_file_that_does_not_parse_counts_as_importing_everything(tmp_path):
    pkg = _package(tmp_path)
    cachestamp.check(pkg, "")
    files = _cache_files(pkg)
    (pkg / "other.py").write_text("def broken(:\n")
    (pkg / "sub" / "consts.py").write_text("C = 3\n")
    assert cachestamp.check(pkg, "") == 8
    assert _left(files) == set()


def test_touching_a_file_without_changing_it_keeps_the_cache(tmp_path):
    pkg = _package(tmp_path)
    cachestamp.check(pkg, "")
    files = _cache_files(pkg)
    st = (pkg / "sub" / "consts.py").stat()
    os.utime(pkg / "sub" / "consts.py", ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    assert cachestamp.check(pkg, "") == 0
    assert len(_left(files)) == 4
    assert cachestamp.check(pkg, "") == 0  # and the new times are in the stamp


def test_numba_cache_dir_is_where_numba_puts_the_files(tmp_path):
    """With NUMBA_CACHE_DIR the files live in <dir>/<name>_<sha1 of the source directory>
    (numba.core.caching), one directory per package directory."""
    pkg = _package(tmp_path)
    root = tmp_path / "nbcache"
    dirs = cachestamp.cache_dirs(pkg, str(root))
    want = root / f"pkg_{hashlib.sha1(os.path.abspath(pkg).encode()).hexdigest()}"
    assert dirs[0] == want and len(dirs) == 2
    dirs[1].mkdir(parents=True)  # no stamp yet: cleared
    (dirs[1] / "helpers.h-1.py311.nbi").write_bytes(b"x")
    assert cachestamp.check(pkg, str(root)) == 1
    assert (want / cachestamp.STAMP_NAME).exists()


def test_numba_itself_caches_where_cache_dirs_says(tmp_path):
    """A real cache=True kernel of a package run with NUMBA_CACHE_DIR writes its index
    into the directory cache_dirs names; editing a helper module it inlines (which
    Numba's own check misses: the stale result comes back) and checking again clears it,
    so the new code runs."""
    pkg = tmp_path / "stamped"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "helper.py").write_text("from numba import njit\n\n@njit(cache=True)\ndef h(x):\n"
                                   "    return x + 1\n")
    (pkg / "kernel.py").write_text("from numba import njit\nfrom stamped.helper import h\n\n"
                                   "@njit(cache=True)\ndef k(x):\n    return h(x)\n")
    root = tmp_path / "nbcache"
    prog = ("import sys; from pathlib import Path; from phong.runtime import cachestamp as c;"
            "stamp = sys.argv[1] == '1';"
            "stamp and c.check(Path(sys.argv[2]), sys.argv[3]);"
            "from stamped.kernel import k; print(k(1))")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(root),
               PYTHONPATH=os.pathsep.join([str(tmp_path), *sys.path]))

    def run(stamp: bool) -> str:
        return subprocess.run([sys.executable, "-c", prog, "1" if stamp else "0", str(pkg),
                               str(root)], env=env, capture_output=True, text=True,
                              check=True).stdout.strip()

    assert run(True) == "2"
    assert any(p.suffix == ".nbi" for p in cachestamp.cache_dirs(pkg, str(root))[0].iterdir())
    (pkg / "helper.py").write_text("from numba import njit\n\n@njit(cache=True)\ndef h(x):\n"
                                   "    return x + 2\n")
    assert run(False) == "2"  # Numba alone: the stale kernel
    assert run(True) == "3"   # the stamp saw the change


def test_importing_phong_writes_the_stamp():
    from phong.runtime.cachestamp import PACKAGE

    base = os.environ.get("NUMBA_CACHE_DIR", "")
    stamp = cachestamp.cache_dirs(PACKAGE, base, [PACKAGE / "__init__.py"])[0] / cachestamp.STAMP_NAME
    assert stamp.exists()


def test_on_phong_a_kernel_helper_reaches_its_kernels_and_the_gl_layer_does_not():
    from phong.runtime.cachestamp import PACKAGE

    files = cachestamp._sources(PACKAGE)
    hit = cachestamp._dependants(files, PACKAGE, {PACKAGE / "runtime" / "jit.py"})
    assert PACKAGE / "pipeline" / "raster" / "_kernels.py" in hit
    assert PACKAGE / "pipeline" / "fragment.py" in hit
    hit = cachestamp._dependants(files, PACKAGE, {PACKAGE / "gl" / "_context.py"})
    assert PACKAGE / "pipeline" / "raster" / "_kernels.py" not in hit
    assert PACKAGE / "pipeline" / "fragment.py" not in hit
