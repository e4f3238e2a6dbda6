"""freeglut 3.4's built-in shapes as plain arrays: same vertices, normals, order, winding.

Each generator reproduces the construction of freeglut's ``fg_geometry.c`` /
``fg_teapot.c`` (GL 1.1 path: client vertex arrays + glDrawArrays/glDrawElements)
step by step **in float32 arithmetic**, so the arrays are bit-identical to the
ones freeglut hands to GL (checked against libglut 3.4.0 by capturing its
glDrawElements calls). A :class:`Shape` holds the vertex and normal arrays and
the list of draw calls freeglut issues, in order; :mod:`phong.gl.GLUT` replays
them through GL.

Conventions (freeglut's, docs/GL-SEMANTICS.md §7):

- Sphere: slices around +z, stacks from the +z pole to -z; normal = position / radius.
- Cone: base disc in z = 0 (normal -z), apex at +z; Cylinder from z = 0 to +height.
- Torus: ring in the xy plane around +z, tube radius ``inner``.
- Cube: edge ``size``, six faces, each quad split (0,1,2), (0,2,3).
- Teapot: Newell's patches (10 input patches, 32 after symmetry), lid toward +y,
  spout toward +x, centred on z = 1.575 before the rotation, scaled by size/2.
  Its triangles wind **clockwise** seen from outside.
- Teacup and teaspoon (freeglut extensions): the same evaluation of their own patch
  tables (:mod:`phong.gl._teaset_data`), at size / 2.5.
- Polyhedra (dodeca-, icosa-, octa-, tetrahedron, rhombic dodecahedron,
  Sierpinski sponge) use freeglut's tables; everything but the teapot winds
  counter-clockwise seen from outside.

Pure NumPy; GL enumerants are written as plain ints (values from the GL spec).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phong.gl import _teaset_data

__all__ = [
    "Draw",
    "Shape",
    "sphere",
    "cone",
    "cylinder",
    "torus",
    "cube",
    "dodecahedron",
    "icosahedron",
    "octahedron",
    "tetrahedron",
    "rhombic_dodecahedron",
    "sierpinski_sponge",
    "teapot",
    "teacup",
    "teaspoon",
    "triangles",
    "lines",
]

# GL primitive modes (GL 1.1 values)
GL_LINES = 0x0001
GL_LINE_LOOP = 0x0002
GL_LINE_STRIP = 0x0003
GL_TRIANGLES = 0x0004
GL_TRIANGLE_STRIP = 0x0005

_f32 = np.float32


@dataclass(frozen=True)
class Draw:
    """One GL draw call: ``glDrawElements(mode, len(indices), GL_UNSIGNED_SHORT, indices)``
    when ``indices`` is given, else ``glDrawArrays(mode, first, count)``."""

    mode: int
    indices: np.ndarray | None = None  # (K,) uint16
    first: int = 0
    count: int = 0

    def vertex_ids(self) -> np.ndarray:
        """(K,) int64: the vertices this call submits, in order."""
        if self.indices is not None:
            return self.indices.astype(np.int64)
        return np.arange(self.first, self.first + self.count, dtype=np.int64)


@dataclass(frozen=True)
class Shape:
    """Arrays freeglut passes to glVertexPointer / glNormalPointer, and its draw calls.

    vertices: (N,3) float32; normals: (N,3) float32; texcoords: (N,2) float32 or None
    (only the solid teapot has them); draws: the calls in submission order.
    """

    vertices: np.ndarray
    normals: np.ndarray
    draws: tuple[Draw, ...] = field(default_factory=tuple)
    texcoords: np.ndarray | None = None

    @property
    def empty(self) -> bool:
        return len(self.draws) == 0


def _empty() -> Shape:
    z = np.zeros((0, 3), np.float32)
    return Shape(z, z.copy(), ())


# --------------------------------------------------------------------------------------
# fghCircleTable: sin/cos lookup, computed as freeglut does (float angle, double sin)
# --------------------------------------------------------------------------------------


def _circle_table(n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """(|n|+1,) float32 sin and cos; a negative n walks the circle clockwise."""
    size = abs(n)
    angle = _f32((1 if half else 2) * _f32(math.pi)) / _f32(1 if n == 0 else n)
    sint = np.empty(size + 1, np.float32)
    cost = np.empty(size + 1, np.float32)
    sint[0], cost[0] = 0.0, 1.0
    for i in range(1, size):
        a = float(_f32(angle * _f32(i)))
        sint[i] = math.sin(a)
        cost[i] = math.cos(a)
    if half:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _u16(a) -> np.ndarray:
    # freeglut stores indices as GLushort (wrapping past 65535, as it warns)
    return (np.asarray(a, dtype=np.int64) & 0xFFFF).astype(np.uint16)


def _parts(mode: int, idx: np.ndarray, nparts: int, per_part: int) -> list[Draw]:
    idx = _u16(idx)
    return [Draw(mode, idx[i * per_part : (i + 1) * per_part]) for i in range(nparts)]


# --------------------------------------------------------------------------------------
# Sphere
# --------------------------------------------------------------------------------------


def sphere(radius: float, slices: int, stacks: int, wire: bool = False) -> Shape:
    """glutSolidSphere / glutWireSphere."""
    slices, stacks = int(slices), int(stacks)
    if slices <= 0 or stacks < 2:
        return _empty()
    r = _f32(radius)
    nvert = slices * (stacks - 1) + 2
    sint1, cost1 = _circle_table(-slices, False)
    sint2, cost2 = _circle_table(stacks, True)

    # rings i = 1..stacks-1, slice j = 0..slices-1
    x = cost1[None, :slices] * sint2[1:stacks, None]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = np.concatenate([[[0, 0, 1]], ring_n, [[0, 0, -1]]]).astype(np.float32)
    vertices = np.concatenate(
        [np.array([[0, 0, r]], np.float32), ring_n * r, np.array([[0, 0, -r]], np.float32)]
    ).astype(np.float32)

    if wire:
        j = np.arange(slices)
        stack_idx = (1 + np.arange(stacks - 1)[:, None] * slices + j[None, :]).ravel()
        col = 1 + j[:, None] + np.arange(stacks - 1)[None, :] * slices
        slice_idx = np.concatenate(
            [np.zeros((slices, 1), int), col, np.full((slices, 1), nvert - 1)], axis=1
        ).ravel()
        draws = _parts(GL_LINE_STRIP, slice_idx, slices, stacks + 1)
        draws += _parts(GL_LINE_LOOP, stack_idx, stacks - 1, slices)
        return Shape(vertices, normals, tuple(draws))

    strips = []
    j = np.arange(slices)
    top = np.empty((slices + 1, 2), int)
    top[:slices, 0], top[:slices, 1] = j + 1, 0
    top[slices] = (1, 0)
    strips.append(top.ravel())
    for i in range(stacks - 2):
        off = 1 + i * slices
        s = np.empty((slices + 1, 2), int)
        s[:slices, 0], s[:slices, 1] = off + j + slices, off + j
        s[slices] = (off + slices, off)
        strips.append(s.ravel())
    off = 1 + (stacks - 2) * slices
    bot = np.empty((slices + 1, 2), int)
    bot[:slices, 0], bot[:slices, 1] = nvert - 1, off + j
    bot[slices] = (nvert - 1, off)
    strips.append(bot.ravel())
    draws = _parts(GL_TRIANGLE_STRIP, np.concatenate(strips), stacks, (slices + 1) * 2)
    return Shape(vertices, normals, tuple(draws))


# --------------------------------------------------------------------------------------
# Cone and cylinder
# --------------------------------------------------------------------------------------


def _side_strips(slices: int, first_ring: int, nrings: int) -> list[np.ndarray]:
    """Strips joining ring k to ring k+1 (rings of `slices` vertices from index first_ring)."""
    j = np.arange(slices)
    out = []
    for i in range(nrings):
        off = first_ring + i * slices
        s = np.empty((slices + 1, 2), int)
        s[:slices, 0], s[:slices, 1] = off + j, off + j + slices
        s[slices] = (off, off + slices)
        out.append(s.ravel())
    return out


def cone(base: float, height: float, slices: int, stacks: int, wire: bool = False) -> Shape:
    """glutSolidCone / glutWireCone."""
    slices, stacks = int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return _empty()
    base32, height32 = _f32(base), _f32(height)
    zstep = height32 / _f32(stacks)
    rstep = base32 / _f32(stacks)
    hyp = math.sqrt(float(height32 * height32 + base32 * base32))
    cosn = _f32(float(height32) / hyp)
    sinn = _f32(float(base32) / hyp)
    sint, cost = _circle_table(-slices, False)
    c, s = cost[:slices], sint[:slices]

    z, r = _f32(0.0), base32
    verts = [np.array([[0, 0, z]], np.float32)]
    norms = [np.array([[0, 0, -1]], np.float32)]
    verts.append(np.stack([c * r, s * r, np.full(slices, z, np.float32)], axis=1))
    norms.append(np.tile(np.array([0, 0, -1], np.float32), (slices, 1)))
    side_n = np.stack([c * cosn, s * cosn, np.full(slices, sinn, np.float32)], axis=1)
    for _ in range(stacks + 1):
        verts.append(np.stack([c * r, s * r, np.full(slices, z, np.float32)], axis=1))
        norms.append(side_n)
        z = _f32(z + zstep)
        r = _f32(r - rstep)
    vertices = np.concatenate(verts).astype(np.float32)
    normals = np.concatenate(norms).astype(np.float32)

    if wire:
        j = np.arange(slices)
        stack_idx = (1 + (np.arange(stacks)[:, None] + 1) * slices + j[None, :]).ravel()
        slice_idx = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], axis=1).ravel()
        draws = _parts(GL_LINES, slice_idx, 1, slices * 2)
        draws += _parts(GL_LINE_LOOP, stack_idx, stacks, slices)
        return Shape(vertices, normals, tuple(draws))

    j = np.arange(slices)
    cap = np.empty((slices + 1, 2), int)
    cap[:slices, 0], cap[:slices, 1] = 0, j + 1
    cap[slices] = (0, 1)
    strips = [cap.ravel()] + _side_strips(slices, 1 + slices, stacks)
    draws = _parts(GL_TRIANGLE_STRIP, np.concatenate(strips), stacks + 1, (slices + 1) * 2)
    return Shape(vertices, normals, tuple(draws))


def cylinder(radius: float, height: float, slices: int, stacks: int, wire: bool = False) -> Shape:
    """glutSolidCylinder / glutWireCylinder (freeglut extension): z = 0 .. height."""
    slices, stacks = int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return _empty()
    rad, height32 = _f32(radius), _f32(height)
    zstep = height32 / _f32(stacks)
    sint, cost = _circle_table(-slices, False)
    c, s = cost[:slices], sint[:slices]

    def ring(zv):
        return np.stack([c * rad, s * rad, np.full(slices, zv, np.float32)], axis=1)

    def flat(nz):
        return np.tile(np.array([0, 0, nz], np.float32), (slices, 1))

    z = _f32(0.0)
    verts = [np.zeros((1, 3), np.float32), ring(z)]
    norms = [np.array([[0, 0, -1]], np.float32), flat(-1)]
    side_n = np.stack([c, s, np.zeros(slices, np.float32)], axis=1)
    for _ in range(stacks + 1):
        verts.append(ring(z))
        norms.append(side_n)
        z = _f32(z + zstep)
    z = _f32(z - zstep)
    verts += [ring(z), np.array([[0, 0, height32]], np.float32)]
    norms += [flat(1), np.array([[0, 0, 1]], np.float32)]
    vertices = np.concatenate(verts).astype(np.float32)
    normals = np.concatenate(norms).astype(np.float32)
    nvert = len(vertices)

    j = np.arange(slices)
    if wire:
        stack_idx = (1 + (np.arange(stacks + 1)[:, None] + 1) * slices + j[None, :]).ravel()
        slice_idx = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], axis=1).ravel()
        draws = _parts(GL_LINES, slice_idx, 1, slices * 2)
        draws += _parts(GL_LINE_LOOP, stack_idx, stacks + 1, slices)
        return Shape(vertices, normals, tuple(draws))

    cap = np.empty((slices + 1, 2), int)
    cap[:slices, 0], cap[:slices, 1] = 0, j + 1
    cap[slices] = (0, 1)
    off = 1 + (stacks + 2) * slices
    top = np.empty((slices + 1, 2), int)
    top[:slices, 0], top[:slices, 1] = off + j, nvert - 1
    top[slices] = (off, nvert - 1)
    strips = [cap.ravel()] + _side_strips(slices, 1 + slices, stacks) + [top.ravel()]
    draws = _parts(GL_TRIANGLE_STRIP, np.concatenate(strips), stacks + 2, (slices + 1) * 2)
    return Shape(vertices, normals, tuple(draws))


# --------------------------------------------------------------------------------------
# Torus
# --------------------------------------------------------------------------------------


def torus(inner: float, outer: float, nsides: int, rings: int, wire: bool = False) -> Shape:
    """glutSolidTorus / glutWireTorus: tube radius `inner`, ring radius `outer`."""
    nsides, rings = int(nsides), int(rings)
    if nsides < 2 or rings < 2:
        return _empty()
    ir, orad = _f32(inner), _f32(outer)
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-nsides, False)
    cps, sps = cpsi[:rings, None], spsi[:rings, None]  # ring j
    cph, sph = cphi[None, :nsides], sphi[None, :nsides]  # side i
    rr = orad + cph * ir
    vx, vy = cps * rr, sps * rr
    vz = np.broadcast_to(sph * ir, vx.shape)
    nx, ny = cps * cph, sps * cph
    nz = np.broadcast_to(sph, nx.shape)
    vertices = np.stack([vx, vy, vz], axis=-1).reshape(-1, 3).astype(np.float32)
    normals = np.stack([nx, ny, nz], axis=-1).reshape(-1, 3).astype(np.float32)

    jj, ii = np.meshgrid(np.arange(rings), np.arange(nsides), indexing="ij")
    if wire:
        ring_idx = (jj * nsides + ii).ravel()  # per ring: its sides
        side_idx = (jj * nsides + ii).T.ravel()  # per side: along the rings
        draws = _parts(GL_LINE_LOOP, ring_idx, rings, nsides)
        draws += _parts(GL_LINE_LOOP, side_idx, nsides, rings)
        return Shape(vertices, normals, tuple(draws))

    strips = []
    j = np.arange(rings)
    for i in range(nsides):
        ioff = 1 if i < nsides - 1 else -i
        s = np.empty((rings + 1, 2), int)
        s[:rings, 0] = j * nsides + i
        s[:rings, 1] = j * nsides + i + ioff
        s[rings] = (i, i + ioff)
        strips.append(s.ravel())
    draws = _parts(GL_TRIANGLE_STRIP, np.concatenate(strips), nsides, (rings + 1) * 2)
    return Shape(vertices, normals, tuple(draws))


# --------------------------------------------------------------------------------------
# Polyhedra (freeglut's tables; faces wind counter-clockwise from outside)
# --------------------------------------------------------------------------------------

_CUBE_V = [
    (0.5, 0.5, 0.5), (-0.5, 0.5, 0.5), (-0.5, -0.5, 0.5), (0.5, -0.5, 0.5),
    (0.5, -0.5, -0.5), (0.5, 0.5, -0.5), (-0.5, 0.5, -0.5), (-0.5, -0.5, -0.5),
]  # fmt: skip
_CUBE_N = [(0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
_CUBE_VI = [0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5]

_PHI, _IPHI = 1.61803398875, 0.61803398875
_DODECA_V = [
    (0.0, _PHI, _IPHI), (-1.0, 1.0, 1.0), (-_IPHI, 0.0, _PHI), (_IPHI, 0.0, _PHI),
    (1.0, 1.0, 1.0), (0.0, _PHI, -_IPHI), (1.0, 1.0, -1.0), (_IPHI, 0.0, -_PHI),
    (-_IPHI, 0.0, -_PHI), (-1.0, 1.0, -1.0), (0.0, -_PHI, _IPHI), (1.0, -1.0, 1.0),
    (-1.0, -1.0, 1.0), (0.0, -_PHI, -_IPHI), (-1.0, -1.0, -1.0), (1.0, -1.0, -1.0),
    (_PHI, -_IPHI, 0.0), (_PHI, _IPHI, 0.0), (-_PHI, _IPHI, 0.0), (-_PHI, -_IPHI, 0.0),
]  # fmt: skip
_A, _B = 0.525731112119, 0.850650808354
_DODECA_N = [
    (0.0, _A, _B), (0.0, _A, -_B), (0.0, -_A, _B), (0.0, -_A, -_B),
    (_B, 0.0, _A), (-_B, 0.0, _A), (_B, 0.0, -_A), (-_B, 0.0, -_A),
    (_A, _B, 0.0), (_A, -_B, 0.0), (-_A, _B, 0.0), (-_A, -_B, 0.0),
]  # fmt: skip
_DODECA_VI = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15,
    3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9,
    17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12,
]  # fmt: skip

_ICOSA_V = [
    (1.0, 0.0, 0.0),
    (0.447213595500, 0.894427191000, 0.0),
    (0.447213595500, 0.276393202252, 0.850650808354),
    (0.447213595500, -0.723606797748, 0.525731112119),
    (0.447213595500, -0.723606797748, -0.525731112119),
    (0.447213595500, 0.276393202252, -0.850650808354),
    (-0.447213595500, -0.894427191000, 0.0),
    (-0.447213595500, -0.276393202252, 0.850650808354),
    (-0.447213595500, 0.723606797748, 0.525731112119),
    (-0.447213595500, 0.723606797748, -0.525731112119),
    (-0.447213595500, -0.276393202252, -0.850650808354),
    (-1.0, 0.0, 0.0),
]
_ICOSA_N = [
    (0.760845213037948, 0.470228201835026, 0.341640786498800),
    (0.760845213036861, -0.179611190632978, 0.552786404500000),
    (0.760845213033849, -0.581234022404097, 0.0),
    (0.760845213036861, -0.179611190632978, -0.552786404500000),
    (0.760845213037948, 0.470228201835026, -0.341640786498800),
    (0.179611190628666, 0.760845213037948, 0.552786404498399),
    (0.179611190634277, -0.290617011204044, 0.894427191000000),
    (0.179611190633958, -0.940456403667806, 0.0),
    (0.179611190634278, -0.290617011204044, -0.894427191000000),
    (0.179611190628666, 0.760845213037948, -0.552786404498399),
    (-0.179611190633958, 0.940456403667806, 0.0),
    (-0.179611190634277, 0.290617011204044, 0.894427191000000),
    (-0.179611190628666, -0.760845213037948, 0.552786404498399),
    (-0.179611190628666, -0.760845213037948, -0.552786404498399),
    (-0.179611190634277, 0.290617011204044, -0.894427191000000),
    (-0.760845213036861, 0.179611190632978, -0.552786404500000),
    (-0.760845213033849, 0.581234022404097, 0.0),
    (-0.760845213036861, 0.179611190632978, 0.552786404500000),
    (-0.760845213037948, -0.470228201835026, 0.341640786498800),
    (-0.760845213037948, -0.470228201835026, -0.341640786498800),
]
_ICOSA_VI = [
    0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5,
    5, 9, 1, 1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8,
    11, 6, 7, 11, 10, 6,
]  # fmt: skip

_OCTA_V = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
_S3 = 0.577350269189
_OCTA_N = [
    (_S3, _S3, _S3), (_S3, _S3, -_S3), (_S3, -_S3, _S3), (_S3, -_S3, -_S3),
    (-_S3, _S3, _S3), (-_S3, _S3, -_S3), (-_S3, -_S3, _S3), (-_S3, -_S3, -_S3),
]  # fmt: skip
_OCTA_VI = [0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4]

_R2 = 0.707106781187
_RD = 0.353553390594
_RHOMBIC_V = [
    (0.0, 0.0, 1.0), (_R2, 0.0, 0.5), (0.0, _R2, 0.5), (-_R2, 0.0, 0.5), (0.0, -_R2, 0.5),
    (_R2, _R2, 0.0), (-_R2, _R2, 0.0), (-_R2, -_R2, 0.0), (_R2, -_R2, 0.0),
    (_R2, 0.0, -0.5), (0.0, _R2, -0.5), (-_R2, 0.0, -0.5), (0.0, -_R2, -0.5), (0.0, 0.0, -1.0),
]  # fmt: skip
_RHOMBIC_N = [
    (_RD, _RD, 0.5), (-_RD, _RD, 0.5), (-_RD, -_RD, 0.5), (_RD, -_RD, 0.5),
    (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (1.0, 0.0, 0.0),
    (_RD, _RD, -0.5), (-_RD, _RD, -0.5), (-_RD, -_RD, -0.5), (_RD, -_RD, -0.5),
]  # fmt: skip
_RHOMBIC_VI = [
    0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3,
    7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9,
]  # fmt: skip

_T1, _T2, _T3, _T4 = 0.333333333333, 0.942809041582, 0.471404520791, 0.816496580928
_TETRA_V = [(1.0, 0.0, 0.0), (-_T1, _T2, 0.0), (-_T1, -_T3, _T4), (-_T1, -_T3, -_T4)]
_TETRA_N = [(-1.0, 0.0, 0.0), (_T1, -_T2, 0.0), (_T1, _T3, -_T4), (_T1, _T3, _T4)]
_TETRA_VI = [1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2]

# fghGenerateGeometryWithIndexArray: quads -> (0,1,2),(0,2,3); pentagons -> 3 triangles
_DECOMP = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def _polyhedron(v, n, vi, per_face: int, wire: bool, scale: float = 1.0) -> Shape:
    v = np.asarray(v, np.float32)
    n = np.asarray(n, np.float32)
    vi = np.asarray(vi, np.int64)
    nfaces = len(vi) // per_face
    vertices = v[vi]
    if scale != 1.0:
        vertices = (_f32(scale) * vertices).astype(np.float32)
    normals = np.repeat(n, per_face, axis=0)
    if wire:
        draws = [Draw(GL_LINE_LOOP, None, f * per_face, per_face) for f in range(nfaces)]
    elif per_face == 3:
        draws = [Draw(GL_TRIANGLES, None, 0, len(vertices))]
    else:
        dec = np.asarray(_DECOMP[per_face])
        idx = (np.arange(nfaces)[:, None] * per_face + dec[None, :]).ravel()
        draws = [Draw(GL_TRIANGLES, _u16(idx))]
    return Shape(vertices.astype(np.float32), normals.astype(np.float32), tuple(draws))


def cube(size: float = 1.0, wire: bool = False) -> Shape:
    """glutSolidCube / glutWireCube: edge `size`, centred at the origin."""
    return _polyhedron(_CUBE_V, _CUBE_N, _CUBE_VI, 4, wire, float(_f32(size)))


def dodecahedron(wire: bool = False) -> Shape:
    """glutSolidDodecahedron (radius sqrt(3))."""
    return _polyhedron(_DODECA_V, _DODECA_N, _DODECA_VI, 5, wire)


def icosahedron(wire: bool = False) -> Shape:
    """glutSolidIcosahedron (radius 1)."""
    return _polyhedron(_ICOSA_V, _ICOSA_N, _ICOSA_VI, 3, wire)


def octahedron(wire: bool = False) -> Shape:
    """glutSolidOctahedron (radius 1)."""
    return _polyhedron(_OCTA_V, _OCTA_N, _OCTA_VI, 3, wire)


def tetrahedron(wire: bool = False) -> Shape:
    """glutSolidTetrahedron (radius 1)."""
    return _polyhedron(_TETRA_V, _TETRA_N, _TETRA_VI, 3, wire)


def rhombic_dodecahedron(wire: bool = False) -> Shape:
    """glutSolidRhombicDodecahedron."""
    return _polyhedron(_RHOMBIC_V, _RHOMBIC_N, _RHOMBIC_VI, 4, wire)


def sierpinski_sponge(levels: int, offset=(0.0, 0.0, 0.0), scale: float = 1.0,
                      wire: bool = False) -> Shape:
    """glutSolidSierpinskiSponge: 4**levels tetrahedra (freeglut's recursion and rounding)."""
    levels = int(levels)
    if levels < 0:
        return _empty()
    tv = np.asarray(_TETRA_V, np.float32)
    tn = np.asarray(_TETRA_N, np.float32)
    corners = tv[np.asarray(_TETRA_VI)]  # (12, 3): face i's three vertices
    offsets, s = [tuple(float(o) for o in offset)], _f32(scale)
    for _ in range(levels):  # offsets stay double, the scale float, as in freeglut
        s = _f32(float(s) / 2.0)
        offsets = [tuple(o[k] + float(s * tv[i, k]) for k in range(3))
                   for o in offsets for i in range(4)]
    off32 = np.asarray(offsets, np.float64).astype(np.float32)  # (T, 3)
    vertices = (off32[:, None, :] + s * corners[None, :, :]).reshape(-1, 3).astype(np.float32)
    normals = np.tile(np.repeat(tn, 3, axis=0), (len(offsets), 1))
    if wire:
        draws = tuple(Draw(GL_LINE_LOOP, None, 3 * f, 3) for f in range(4 * len(offsets)))
    else:
        draws = (Draw(GL_TRIANGLES, None, 0, len(vertices)),)
    return Shape(vertices, normals.astype(np.float32), draws)


# --------------------------------------------------------------------------------------
# Teapot: Newell's bicubic Bezier patches, evaluated as fg_teapot.c does
# --------------------------------------------------------------------------------------

# Rim, body (2), lid (2), bottom: rotated into all four quadrants; handle (2), spout (2):
# reflected across the x-y plane. Indices into _TEAPOT_CP (freeglut's fg_teapot_data.h).
_TEAPOT_PATCHES = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],  # rim
    [12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27],  # body
    [24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39],
    [40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51],  # lid
    [48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63],
    [64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36],  # bottom
    [73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88],  # handle
    [85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100],
    [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116],  # spout
    [113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128],
]

_TEAPOT_CP = [
    (1.40000, 0.00000, 2.40000), (1.40000, -0.78400, 2.40000),
    (0.78400, -1.40000, 2.40000), (0.00000, -1.40000, 2.40000),
    (1.33750, 0.00000, 2.53125), (1.33750, -0.74900, 2.53125),
    (0.74900, -1.33750, 2.53125), (0.00000, -1.33750, 2.53125),
    (1.43750, 0.00000, 2.53125), (1.43750, -0.80500, 2.53125),
    (0.80500, -1.43750, 2.53125), (0.00000, -1.43750, 2.53125),
    (1.50000, 0.00000, 2.40000), (1.50000, -0.84000, 2.40000),
    (0.84000, -1.50000, 2.40000), (0.00000, -1.50000, 2.40000),
    (1.75000, 0.00000, 1.87500), (1.75000, -0.98000, 1.87500),
    (0.98000, -1.75000, 1.87500), (0.00000, -1.75000, 1.87500),
    (2.00000, 0.00000, 1.35000), (2.00000, -1.12000, 1.35000),
    (1.12000, -2.00000, 1.35000), (0.00000, -2.00000, 1.35000),
    (2.00000, 0.00000, 0.90000), (2.00000, -1.12000, 0.90000),
    (1.12000, -2.00000, 0.90000), (0.00000, -2.00000, 0.90000),
    (2.00000, 0.00000, 0.45000), (2.00000, -1.12000, 0.45000),
    (1.12000, -2.00000, 0.45000), (0.00000, -2.00000, 0.45000),
    (1.50000, 0.00000, 0.22500), (1.50000, -0.84000, 0.22500),
    (0.84000, -1.50000, 0.22500), (0.00000, -1.50000, 0.22500),
    (1.50000, 0.00000, 0.15000), (1.50000, -0.84000, 0.15000),
    (0.84000, -1.50000, 0.15000), (0.00000, -1.50000, 0.15000),
    (0.00000, 0.00000, 3.15000), (0.00000, -0.00200, 3.15000),
    (0.00200, 0.00000, 3.15000), (0.80000, 0.00000, 3.15000),
    (0.80000, -0.45000, 3.15000), (0.45000, -0.80000, 3.15000),
    (0.00000, -0.80000, 3.15000), (0.00000, 0.00000, 2.85000),
    (0.20000, 0.00000, 2.70000), (0.20000, -0.11200, 2.70000),
    (0.11200, -0.20000, 2.70000), (0.00000, -0.20000, 2.70000),
    (0.40000, 0.00000, 2.55000), (0.40000, -0.22400, 2.55000),
    (0.22400, -0.40000, 2.55000), (0.00000, -0.40000, 2.55000),
    (1.30000, 0.00000, 2.55000), (1.30000, -0.72800, 2.55000),
    (0.72800, -1.30000, 2.55000), (0.00000, -1.30000, 2.55000),
    (1.30000, 0.00000, 2.40000), (1.30000, -0.72800, 2.40000),
    (0.72800, -1.30000, 2.40000), (0.00000, -1.30000, 2.40000),
    (0.00000, 0.00000, 0.00000), (0.00000, -1.42500, 0.00000),
    (0.79800, -1.42500, 0.00000), (1.42500, -0.79800, 0.00000),
    (1.42500, 0.00000, 0.00000), (0.00000, -1.50000, 0.07500),
    (0.84000, -1.50000, 0.07500), (1.50000, -0.84000, 0.07500),
    (1.50000, 0.00000, 0.07500), (-1.60000, 0.00000, 2.02500),
    (-1.60000, -0.30000, 2.02500), (-1.50000, -0.30000, 2.25000),
    (-1.50000, 0.00000, 2.25000), (-2.30000, 0.00000, 2.02500),
    (-2.30000, -0.30000, 2.02500), (-2.50000, -0.30000, 2.25000),
    (-2.50000, 0.00000, 2.25000), (-2.70000, 0.00000, 2.02500),
    (-2.70000, -0.30000, 2.02500), (-3.00000, -0.30000, 2.25000),
    (-3.00000, 0.00000, 2.25000), (-2.70000, 0.00000, 1.80000),
    (-2.70000, -0.30000, 1.80000), (-3.00000, -0.30000, 1.80000),
    (-3.00000, 0.00000, 1.80000), (-2.70000, 0.00000, 1.57500),
    (-2.70000, -0.30000, 1.57500), (-3.00000, -0.30000, 1.35000),
    (-3.00000, 0.00000, 1.35000), (-2.50000, 0.00000, 1.12500),
    (-2.50000, -0.30000, 1.12500), (-2.65000, -0.30000, 0.93750),
    (-2.65000, 0.00000, 0.93750), (-2.00000, 0.00000, 0.90000),
    (-2.00000, -0.30000, 0.90000), (-1.90000, -0.30000, 0.60000),
    (-1.90000, 0.00000, 0.60000), (1.70000, 0.00000, 1.42500),
    (1.70000, -0.66000, 1.42500), (1.70000, -0.66000, 0.60000),
    (1.70000, 0.00000, 0.60000), (2.60000, 0.00000, 1.42500),
    (2.60000, -0.66000, 1.42500), (3.10000, -0.66000, 0.82500),
    (3.10000, 0.00000, 0.82500), (2.30000, 0.00000, 2.10000),
    (2.30000, -0.25000, 2.10000), (2.40000, -0.25000, 2.02500),
    (2.40000, 0.00000, 2.02500), (2.70000, 0.00000, 2.40000),
    (2.70000, -0.25000, 2.40000), (3.30000, -0.25000, 2.40000),
    (3.30000, 0.00000, 2.40000), (2.80000, 0.00000, 2.47500),
    (2.80000, -0.25000, 2.47500), (3.52500, -0.25000, 2.49375),
    (3.52500, 0.00000, 2.49375), (2.90000, 0.00000, 2.47500),
    (2.90000, -0.15000, 2.47500), (3.45000, -0.15000, 2.51250),
    (3.45000, 0.00000, 2.51250), (2.80000, 0.00000, 2.40000),
    (2.80000, -0.15000, 2.40000), (3.20000, -0.15000, 2.40000),
    (3.20000, 0.00000, 2.40000),
]  # fmt: skip

_TEAPOT_Z_OFFSET = 1.575  # centres the teapot on the (rotated) z axis
_SOLID_SUBDIV = 8
_WIRE_SUBDIV = 10


def _bernstein(nsub: int) -> tuple[np.ndarray, np.ndarray]:
    """(nsub,4) float32 cubic Bernstein weights B_i(x) and derivatives at x = s/(nsub-1)."""
    b0 = np.empty((nsub, 4), np.float32)
    b1 = np.empty((nsub, 4), np.float32)
    three, six = _f32(3), _f32(6)
    for s in range(nsub):
        x = _f32(_f32(s) / _f32(nsub - 1.0))
        inv = _f32(_f32(1) - x)
        t = inv * inv
        b0[s, 0], b1[s, 0] = inv * t, -three * t
        b0[s, 1], b1[s, 1] = three * x * t, three * t - six * x * inv
        t = x * x
        b0[s, 2], b1[s, 2] = three * t * inv, six * x * inv - three * t
        b0[s, 3], b1[s, 3] = x * t, three * t
    return b0, b1


def _eval_patch(cp: np.ndarray, b0: np.ndarray, b1: np.ndarray):
    """cp (4,4,3) float32 -> verts, tan1, tan2 (nsub,nsub,3), summed in freeglut's order."""
    n = len(b0)
    verts = np.zeros((n, n, 3), np.float32)
    tan1 = np.zeros((n, n, 3), np.float32)
    tan2 = np.zeros((n, n, 3), np.float32)
    for i in range(4):
        v0 = np.zeros((n, 3), np.float32)  # indexed by v
        v1 = np.zeros((n, 3), np.float32)
        for j in range(4):
            v0 = v0 + b0[:, j, None] * cp[i, j][None, :]
            v1 = v1 + b1[:, j, None] * cp[i, j][None, :]
        # [u, v]
        verts = verts + b0[:, i, None, None] * v0[None, :, :]
        tan1 = tan1 + b0[:, i, None, None] * v1[None, :, :]
        tan2 = tan2 + b1[:, i, None, None] * v0[None, :, :]
    return verts, tan1, tan2


def _rot_or_reflect(a: np.ndarray, flag: int) -> np.ndarray:
    """a (n,n,3) patch values -> (flag*n*n, 3): rotations about y (4), the z-mirror (2),
    or the patch alone (1, the teaspoon)."""
    flat = a.reshape(-1, 3)
    x, y, z = flat[:, 0], flat[:, 1], flat[:, 2]
    if flag == 1:
        return flat.astype(np.float32)
    if flag == 4:
        out = [flat, np.stack([z, y, -x], 1), np.stack([-x, y, -z], 1), np.stack([-z, y, x], 1)]
    else:  # 2: rows reversed to keep the winding, z negated
        mirror = a[::-1].reshape(-1, 3) * np.array([1, 1, -1], np.float32)
        out = [flat, mirror]
    return np.concatenate(out).astype(np.float32)


def _teaset_arrays(cpdata: np.ndarray, patches, scale, nsub: int, normal_fix: bool,
                   rot_flip: bool, z_offset: float):
    """Vertices and normals (P*nsub^2, 3) float32 as fg_teapot.c's fghTeaset evaluates
    them: control points rotated 270° about x, moved down by z_offset and scaled by
    scale/2 (float arithmetic); with rot_flip the first six input patches are copied into
    the four quadrants and the others mirrored in z; with normal_fix (the teapot) the
    degenerate first rows of patches 3 and 5 get the normals +y and -y."""
    b0, b1 = _bernstein(nsub)
    s = _f32(scale)
    two, zoff = _f32(2), _f32(z_offset)
    verts_out, norms_out = [], []
    for p, patch in enumerate(patches):
        pts = cpdata[np.asarray(patch)]
        cp = np.empty((16, 3), np.float32)
        cp[:, 0] = pts[:, 0] * s / two
        cp[:, 1] = (pts[:, 2] - zoff) * s / two
        cp[:, 2] = -pts[:, 1] * s / two
        verts, t1, t2 = _eval_patch(cp.reshape(4, 4, 3), b0, b1)
        nrm = np.empty_like(verts)
        nrm[..., 0] = t1[..., 1] * t2[..., 2] - t1[..., 2] * t2[..., 1]
        nrm[..., 1] = t1[..., 2] * t2[..., 0] - t1[..., 0] * t2[..., 2]
        nrm[..., 2] = t1[..., 0] * t2[..., 1] - t1[..., 1] * t2[..., 0]
        sq = nrm[..., 0] * nrm[..., 0] + nrm[..., 1] * nrm[..., 1] + nrm[..., 2] * nrm[..., 2]
        with np.errstate(invalid="ignore", divide="ignore"):
            nrm = nrm / np.sqrt(sq)[..., None]
        if normal_fix and p in (3, 5):  # lid top / bottom centre: first row is degenerate
            nrm[0] = (0.0, 1.0 if p == 3 else -1.0, 0.0)
        flag = (4 if p < 6 else 2) if rot_flip else 1
        verts_out.append(_rot_or_reflect(verts, flag))
        norms_out.append(_rot_or_reflect(nrm, flag))
    return np.concatenate(verts_out), np.concatenate(norms_out)


# name -> (control points, patches, normal fix, rotate/flip, z offset, size divisor)
_TEASET = {
    "teapot": (np.asarray(_TEAPOT_CP, np.float32), _TEAPOT_PATCHES, True, True,
               _TEAPOT_Z_OFFSET, None),
    "teacup": (_teaset_data.TEACUP_CP, _teaset_data.TEACUP_PATCHES, False, True, 1.5121, 2.5),
    "teaspoon": (_teaset_data.TEASPOON_CP, _teaset_data.TEASPOON_PATCHES, False, False,
                 -0.0315, 2.5),
}


def _teaset_scale(name: str, size: float) -> np.float32:
    """The scale fghTeaset receives: (GLfloat)size, divided by 2.5f for cup and spoon."""
    div = _TEASET[name][5]
    return _f32(size) if div is None else _f32(_f32(size) / _f32(div))


def _teaset(name: str, size: float, wire: bool, normal_size: float | None) -> Shape:
    cpdata, patches, fix, rot_flip, zoff, _ = _TEASET[name]
    nsub = _WIRE_SUBDIV if wire else _SOLID_SUBDIV

    def arrays(sz):
        return _teaset_arrays(cpdata, patches, _teaset_scale(name, sz), nsub, fix, rot_flip,
                              zoff)

    vertices, normals = arrays(size)
    if normal_size is not None and _teaset_scale(name, normal_size) != _teaset_scale(name, size):
        normals = arrays(normal_size)[1]
    npatch = len(vertices) // (nsub * nsub)
    base = (np.arange(npatch) * nsub * nsub)[:, None, None]
    r = np.arange(nsub)[None, :, None]
    c = np.arange(nsub)[None, None, :]
    if wire:
        along_u = (base + r * nsub + c).transpose(0, 2, 1).ravel()  # per patch: c, then r
        along_v = (base + r * nsub + c).ravel()
        idx = np.concatenate([along_u, along_v])
        draws = _parts(GL_LINE_STRIP, idx, npatch * nsub * 2, nsub)
        return Shape(vertices, normals, tuple(draws))
    row1 = (base + r[:, :-1] * nsub + c[:, :, :-1]).reshape(npatch, -1)  # (P, (n-1)^2)
    row2 = row1 + nsub
    tri = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=-1).ravel()
    g = np.arange(nsub, dtype=np.float32) / _f32(nsub - 1.0)
    uv = np.stack(np.meshgrid(g, g, indexing="ij"), axis=-1).reshape(-1, 2)
    tex = np.tile(uv, (npatch, 1)).astype(np.float32)
    return Shape(vertices, normals, (Draw(GL_TRIANGLES, _u16(tri)),), tex)


def teapot(size: float = 1.0, wire: bool = False, normal_size: float | None = None) -> Shape:
    """glutSolidTeapot / glutWireTeapot.

    freeglut computes the normals once, at the size of the first call in the process,
    and reuses them; pass that size as `normal_size` to reproduce them bit for bit
    (default: `size`; the difference is at most a float rounding).
    """
    return _teaset("teapot", size, wire, normal_size)


def teacup(size: float = 1.0, wire: bool = False, normal_size: float | None = None) -> Shape:
    """glutSolidTeacup / glutWireTeacup (freeglut): 7 input patches, 26 after the
    symmetries, at size/2.5, centred on z = 1.5121 before the rotation; normals from the
    first size drawn, as for the teapot."""
    return _teaset("teacup", size, wire, normal_size)


def teaspoon(size: float = 1.0, wire: bool = False, normal_size: float | None = None) -> Shape:
    """glutSolidTeaspoon / glutWireTeaspoon (freeglut): 16 patches, no symmetries, at
    size/2.5, z offset -0.0315; normals from the first size drawn."""
    return _teaset("teaspoon", size, wire, normal_size)


# --------------------------------------------------------------------------------------
# Helpers: what the draw calls amount to
# --------------------------------------------------------------------------------------


def triangles(shape: Shape, drop_degenerate: bool = False) -> np.ndarray:
    """(T,3) int64 triangles in GL's submission order and winding (strips alternate)."""
    out = []
    for d in shape.draws:
        ids = d.vertex_ids()
        if d.mode == GL_TRIANGLES:
            out.append(ids[: len(ids) // 3 * 3].reshape(-1, 3))
        elif d.mode == GL_TRIANGLE_STRIP and len(ids) >= 3:
            k = np.arange(len(ids) - 2)
            even = k % 2 == 0
            a = np.where(even, ids[k], ids[k + 1])
            b = np.where(even, ids[k + 1], ids[k])
            out.append(np.stack([a, b, ids[k + 2]], axis=1))
    if not out:
        return np.zeros((0, 3), np.int64)
    tris = np.concatenate(out)
    if drop_degenerate:
        keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])
        tris = tris[keep]
    return tris


def lines(shape: Shape) -> np.ndarray:
    """(L,2) int64 line segments of the wire draw calls (GL_LINES / _STRIP / _LOOP)."""
    out = []
    for d in shape.draws:
        ids = d.vertex_ids()
        if d.mode == GL_LINES:
            out.append(ids[: len(ids) // 2 * 2].reshape(-1, 2))
        elif d.mode in (GL_LINE_STRIP, GL_LINE_LOOP) and len(ids) >= 2:
            seg = np.stack([ids[:-1], ids[1:]], axis=1)
            if d.mode == GL_LINE_LOOP:
                seg = np.concatenate([seg, [[ids[-1], ids[0]]]])
            out.append(seg)
    return np.concatenate(out) if out else np.zeros((0, 2), np.int64)
