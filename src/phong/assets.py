"""Reading mesh files: OBJ/MTL, PLY and STL through trimesh, glTF through :mod:`phong.gltf`.

Each file is checked before its parser sees it, so a malformed one is one
:class:`~phong.mesh.MeshFileError` line naming the file and the 1-based line or element
(or a FileNotFoundError). Materials map as :mod:`phong.mesh` documents.
"""

from __future__ import annotations

import dataclasses
import errno
import math
from pathlib import Path

from phong.mesh import Mesh, MeshFileError, _triangle_parts, concatenate, parts_from_trimesh
from phong.mesh import weld as _weld

__all__ = ["load", "load_parts", "check_obj", "check_ply", "check_stl", "check_mtl_textures"]


def _open_checked(path: str | Path) -> Path:
    p = Path(path)
    if not p.exists():
        raise FileNotFoundError(errno.ENOENT, "mesh file not found", str(p))
    if not p.is_file():
        raise ValueError(f"path must be a mesh file; got {str(p)!r}, which is not a file")
    return p


def check_obj(path: Path) -> None:
    """Check an OBJ's ``v``/``vn``/``vt`` and ``f`` statements before trimesh parses it.

    MeshFileError at the first bad line (1-based): a vertex with fewer than 3 numbers or a
    non-number, a face with fewer than 3 corners, or an index that is 0, not an integer,
    or outside the vertices defined so far (OBJ indices are 1-based; negative ones count
    back from the last vertex).
    """
    counts = {"v": 0, "vt": 0, "vn": 0}
    with open(path, "rb") as fh:
        for lineno, raw in enumerate(fh, 1):
            line = raw.split(b"#", 1)[0].decode("utf-8", "replace").split()
            if not line:
                continue
            key, vals = line[0], line[1:]
            if key in counts:
                need = 3 if key != "vt" else 1
                if len(vals) < need:
                    raise MeshFileError(f"{path}:{lineno}: '{key}' needs at least {need} numbers; "
                                        f"got {len(vals)} ({' '.join(line)!r})")
                for x in vals:
                    try:
                        if not math.isfinite(float(x)):
                            raise ValueError
                    except ValueError:
                        raise MeshFileError(f"{path}:{lineno}: '{key}' values must be finite "
                                            f"numbers; got {x!r}") from None
                counts[key] += 1
            elif key == "f":
                if len(vals) < 3:
                    raise MeshFileError(f"{path}:{lineno}: a face needs at least 3 vertices; "
                                        f"got {len(vals)}")
                for corner in vals:
                    for kind, text in zip(("v", "vt", "vn"), corner.split("/"), strict=False):
                        if text == "" and kind != "v":
                            continue
                        try:
                            i = int(text)
                        except ValueError:
                            raise MeshFileError(f"{path}:{lineno}: face index must be an integer; "
                                                f"got {corner!r}") from None
                        n = counts[kind]
                        if i == 0 or i > n or i < -n:
                            what, whats = {"v": ("vertex", "vertices"),
                                           "vt": ("texture coordinate", "texture coordinates"),
                                           "vn": ("normal", "normals")}[kind]
                            raise MeshFileError(
                                f"{path}:{lineno}: face refers to {what} {i}, but only {n} "
                                f"{what if n == 1 else whats} are defined before this line "
                                f"(indices 1..{n} or -{n}..-1)")


def check_ply(path: Path) -> None:
    """Check an ASCII PLY's data against its header: MeshFileError at the first bad line
    (1-based), naming the element and its 0-based index (a short or non-numeric row, a
    face index outside the vertices). Binary PLY is left to trimesh."""
    with open(path, "rb") as fh:
        lines = fh.read().split(b"\n")
    if not lines or lines[0].strip() != b"ply":
        return
    elements: list[list] = []  # [name, count, [(kind, list?)]]
    lineno, fmt = 0, None
    for lineno, raw in enumerate(lines[1:], 2):
        w = raw.decode("latin-1").split()
        if not w or w[0] in ("comment", "obj_info"):
            continue
        if w[0] == "format":
            fmt = w[1] if len(w) > 1 else None
        elif w[0] == "element" and len(w) == 3:
            try:
                elements.append([w[1], int(w[2]), []])
            except ValueError:
                raise MeshFileError(f"{path}:{lineno}: element count must be an integer; "
                                    f"got {w[2]!r}") from None
        elif w[0] == "property" and elements:
            elements[-1][2].append((w[-1], w[1] == "list"))
        elif w[0] == "end_header":
            break
    else:
        raise MeshFileError(f"{path}: the PLY header has no end_header line")
    if fmt != "ascii":
        return
    n_vertices = next((e[1] for e in elements if e[0] == "vertex"), 0)
    body = [(i, ln) for i, ln in enumerate(lines[lineno:], lineno + 1) if ln.strip()]
    pos = 0
    for name, count, props in elements:
        for k in range(count):
            if pos >= len(body):
                raise MeshFileError(f"{path}: the file ends before {name} {k} "
                                    f"(the header declares {count} {name} elements)")
            ln, raw = body[pos]
            pos += 1
            try:
                vals = [float(x) for x in raw.split()]
            except ValueError:
                raise MeshFileError(f"{path}:{ln}: {name} {k}: values must be numbers; "
                                    f"got {raw.decode('latin-1').strip()!r}") from None
            need, j = 0, 0
            for pname, is_list in props:
                if j >= len(vals):
                    need = -1
                    break
                if is_list:
                    n = int(vals[j])
                    items = vals[j + 1:j + 1 + n]
                    if len(items) < n:
                        need = -1
                        break
                    if name == "face" and pname in ("vertex_indices", "vertex_index"):
                        bad = [int(x) for x in items if not 0 <= x < n_vertices]
                        if bad:
                            raise MeshFileError(
                                f"{path}:{ln}: face {k} refers to vertex {bad[0]}, but the file "
                                f"has {n_vertices} vertices (0..{n_vertices - 1})")
                    j += 1 + n
                else:
                    j += 1
            if need < 0:
                raise MeshFileError(f"{path}:{ln}: {name} {k} has {len(vals)} values; its "
                                    f"properties ({', '.join(p for p, _ in props)}) need more")


def check_stl(path: Path) -> None:
    """A binary STL's size must match its triangle count (84 + 50·n bytes)."""
    size = path.stat().st_size
    with open(path, "rb") as fh:
        head = fh.read(84)
    if head[:5].lower() == b"solid" and b"facet" in open(path, "rb").read(4096).lower():
        return  # ASCII STL: trimesh's parser
    if size < 84:
        raise MeshFileError(f"{path}: a binary STL needs an 84-byte header; the file has {size} bytes")
    n = int.from_bytes(head[80:84], "little")
    if size < 84 + 50 * n:
        raise MeshFileError(f"{path}: the header declares {n} triangles ({84 + 50 * n} bytes); the "
                            f"file has {size} bytes, which hold {(size - 84) // 50} "
                            f"(truncated at triangle {(size - 84) // 50})")


def check_mtl_textures(path: Path) -> None:
    """Check that every ``map_Kd`` image the OBJ's MTL files (``mtllib``) name exists.

    trimesh drops a diffuse texture it cannot find without a word; this is a
    MeshFileError naming the MTL file, its line and the image instead. (A missing MTL
    file leaves the parts with GL's default material, as trimesh does.)
    """
    with open(path, "rb") as fh:
        libs = [tok for raw in fh for tok in _statement(raw, b"mtllib")]
    for lib in libs:
        mtl = path.parent / lib
        if not mtl.is_file():
            continue
        with open(mtl, "rb") as fh:
            for lineno, raw in enumerate(fh, 1):
                args = _statement(raw, b"map_kd")
                if not args:
                    continue
                image = mtl.parent / args[-1]  # options (-s, -o, ...) come first
                if not image.is_file():
                    raise MeshFileError(f"{mtl}:{lineno}: map_Kd texture {args[-1]!r} not found "
                                        f"(no file {str(image)!r}); fix the path or load "
                                        f"with textures=False (phong render --no-texture)")


def _statement(raw: bytes, key: bytes) -> list[str]:
    """The arguments of an OBJ/MTL line whose keyword is ``key`` (case-insensitive), else []."""
    words = raw.split(b"#", 1)[0].split()
    if len(words) < 2 or words[0].lower() != key:
        return []
    return [w.decode("utf-8", "replace") for w in words[1:]]


def load_parts(path: str | Path, *, weld: bool = False,
               crease: float | None = None, textures: bool = True) -> list[Mesh]:
    """Load a mesh file as its parts, each with its own material and vertex colours.

    OBJ ``usemtl`` groups, glTF primitives (node transforms applied) and the geometries of
    any scene trimesh reads are separate parts. ``weld`` / ``crease``: see :func:`weld`.
    A part's diffuse texture (MTL ``map_Kd``, glTF ``baseColorTexture``) comes with its
    texture coordinates (``Mesh.texture``, ``Mesh.uv``) unless ``textures`` is False.
    A malformed file is a :class:`MeshFileError` of one line naming the file and the line
    (OBJ) or element (glTF), a texture image that is not found too; a missing file is
    FileNotFoundError.
    """
    p = _open_checked(path)
    suffix = p.suffix.lower()
    if suffix in (".gltf", ".glb"):
        from phong import gltf

        parts = list(gltf.load_cached(p, textures=textures).parts)
    else:
        if suffix == ".obj":
            check_obj(p)
            if textures:
                check_mtl_textures(p)
        elif suffix == ".ply":
            check_ply(p)
        elif suffix == ".stl":
            check_stl(p)
        import trimesh

        try:
            scene = trimesh.load_scene(str(p), process=False)
        except Exception as e:  # trimesh raises many types; the caller gets one, with the path
            raise MeshFileError(f"{p}: cannot read a mesh: {type(e).__name__}: {e}") from None
        if not _triangle_parts(scene):
            raise MeshFileError(f"{p}: cannot read a mesh: it contains no triangles "
                                "(only points, lines or nothing)")
        try:
            parts = parts_from_trimesh(scene)
        except ValueError as e:
            raise MeshFileError(f"{p}: cannot read a mesh: {e}") from None
    if not textures:
        parts = [dataclasses.replace(m, texture=None) for m in parts]
    if weld or crease is not None:
        parts = [_weld(m, crease) for m in parts]
    return parts


def load(path: str | Path, name: str | None = None, *, weld: bool = False,
         crease: float | None = None, textures: bool = True) -> Mesh:
    """Load any mesh file trimesh reads (OBJ+MTL, PLY, STL, OFF, glTF, ...) as one Mesh.

    Vertices are kept as in the file (trimesh ``process=False``: no merging, so
    OBJ ``vn`` normals survive) unless ``weld``; the parts are concatenated
    (:func:`load_parts` keeps them apart, each with its material). A missing
    file is FileNotFoundError; anything unreadable is a MeshFileError naming the path.
    """
    p = Path(path)
    parts = load_parts(p, weld=weld, crease=crease, textures=textures)
    return concatenate(parts, p.stem if name is None else name)
