"""GLU 1.3 as Mesa's libGLU 9.0 computes it, with PyOpenGL's names (``OpenGL.GLU``).

- Matrices (``project.c``): gluPerspective builds its matrix in double from
  cot(fovy/2) and calls glMultMatrixd; gluLookAt builds forward / side / up in
  **float** (as libGLU does), calls glMultMatrixf, then glTranslated(-eye);
  gluOrtho2D is glOrtho(l, r, b, t, -1, 1); gluPickMatrix is glTranslatef + glScalef.
- Quadrics (``quad.c``): gluSphere, gluCylinder, gluDisk, gluPartialDisk emit the
  same immediate-mode calls in the same order with the same float values
  (glBegin(GL_QUAD_STRIP / GL_TRIANGLE_FAN / GL_LINE_STRIP / GL_POINTS),
  glNormal3f, glTexCoord2f, glVertex3f, glEnd), for every normals mode
  (GLU_NONE / GLU_FLAT / GLU_SMOOTH), orientation and draw style. Note GLU's
  axes: angle 0 of a quadric is +y and increases toward +x.
- gluProject / gluUnProject / gluErrorString / gluGetString as libGLU and
  PyOpenGL (gluProject returns (winx, winy, winz) and reads the current
  matrices and viewport when they are not given).
- The tessellator (``tess.c``, the algorithm in ``_tess.py``): the same begin /
  vertex / end / edge-flag / combine / error callbacks in the same order as libGLU,
  with PyOpenGL's conventions (the Python objects given to gluTessVertex come back;
  the combine callback returns the new vertex's data; _DATA variants get the polygon
  data; an exception in a callback is printed and ignored, as ctypes does).
- NURBS (``_nurbs.py``): libnurbs' properties, errors and Bézier conversion; untrimmed
  surfaces as libGLU draws them (GLU_DOMAIN_DISTANCE's shortcut; GLU_PATH_LENGTH and
  GLU_PARAMETRIC_ERROR through the subdivider) and curves, in GL and in
  GLU_NURBS_TESSELLATOR mode, GLU_OUTLINE_POLYGON / GLU_OUTLINE_PATCH in GL mode;
  trimming (and the outline modes in GLU_NURBS_TESSELLATOR mode) approximated with a
  NoEffectWarning.
- Images (mipmap.c, the filters in ``_mipmap.py``): gluScaleImage, gluBuild1DMipmaps,
  gluBuild2DMipmaps, gluBuild1DMipmapLevels, gluBuild2DMipmapLevels bit for bit
  (bitmap and packed-pixel types raise NotImplementedError; the 3-D ones stay null:
  glTexImage3D is); gluCheckExtension.

Every call goes through :mod:`phong.gl.GL`, so GLU inside glNewList is compiled
like any GL call, as with the real library.
"""

from __future__ import annotations

import builtins
import math
from collections.abc import Callable

import numpy as np

from phong.gl import _constants as C
from phong.gl import _mipmap

_f = np.float32
_PI = 3.14159265358979323846
_CACHE_SIZE = 240  # quad.c's sin/cos cache: slices (and sphere stacks) are capped at 239

# --- constants (PyOpenGL / glu.h values) ---------------------------------------------
GLU_FALSE = 0
GLU_TRUE = 1
GLU_VERSION = 100800
GLU_EXTENSIONS = 100801
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902
GLU_INCOMPATIBLE_GL_VERSION = 100903
GLU_INVALID_OPERATION = 100904
GLU_SMOOTH = 100000
GLU_FLAT = 100001
GLU_NONE = 100002
GLU_POINT = 100010
GLU_LINE = 100011
GLU_FILL = 100012
GLU_SILHOUETTE = 100013
GLU_OUTSIDE = 100020
GLU_INSIDE = 100021
GLU_ERROR = 100103

_ERROR_STRINGS = {
    0: b"no error",
    0x0500: b"invalid enumerant",
    0x0501: b"invalid value",
    0x0502: b"invalid operation",
    0x0503: b"stack overflow",
    0x0504: b"stack underflow",
    0x0505: b"out of memory",
    0x8031: b"table too large",
    0x0506: b"invalid framebuffer operation",
    GLU_INVALID_ENUM: b"invalid enumerant",
    GLU_INVALID_VALUE: b"invalid value",
    GLU_OUT_OF_MEMORY: b"out of memory",
    GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    GLU_INVALID_OPERATION: b"invalid operation",
}

__all__ = [
    "gluPerspective", "gluLookAt", "gluOrtho2D", "gluPickMatrix", "gluProject",
    "gluUnProject", "gluUnProject4", "gluErrorString", "gluGetString", "gluNewQuadric", "gluDeleteQuadric",
    "gluQuadricNormals", "gluQuadricOrientation", "gluQuadricDrawStyle", "gluQuadricTexture",
    "gluQuadricCallback", "gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk",
    "GLUquadric", "GLUQuadric", "GLUquadricObj",
    "gluNewTess", "gluDeleteTess", "gluTessCallback", "gluTessProperty", "gluGetTessProperty",
    "gluTessNormal", "gluTessBeginPolygon", "gluTessBeginContour", "gluTessVertex",
    "gluTessEndContour", "gluTessEndPolygon", "gluBeginPolygon", "gluNextContour",
    "gluEndPolygon", "GLUtesselator", "GLUnurbs", "gluNewNurbsRenderer",
    "gluDeleteNurbsRenderer", "gluNurbsCallback", "gluNurbsCallbackData",
    "gluNurbsCallbackDataEXT", "gluNurbsProperty", "gluGetNurbsProperty",
    "gluLoadSamplingMatrices", "gluBeginSurface", "gluEndSurface", "gluBeginCurve",
    "gluEndCurve", "gluBeginTrim", "gluEndTrim", "gluNurbsSurface", "gluNurbsCurve",
    "gluPwlCurve",
] + [n for n in dir() if n.startswith("GLU_")]  # fmt: skip


def _GL():
    from phong.gl import GL

    return GL


# --- matrices ------------------------------------------------------------------------


def gluPerspective(fovy, aspect, zNear, zFar) -> None:
    """Multiply by the perspective matrix (libGLU: cot(fovy/2), glMultMatrixd)."""
    fovy, aspect, zNear, zFar = float(fovy), float(aspect), float(zNear), float(zFar)
    radians = fovy / 2 * _PI / 180
    delta_z = zFar - zNear
    sine = math.sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return
    cot = math.cos(radians) / sine
    m = [0.0] * 16  # column-major, as glMultMatrixd reads it
    m[0] = cot / aspect
    m[5] = cot
    m[10] = -(zFar + zNear) / delta_z
    m[11] = -1.0
    m[14] = -2 * zNear * zFar / delta_z
    _GL().glMultMatrixd(m)


def _normalize(v: np.ndarray) -> np.ndarray:
    r = _f(math.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])))
    if r == 0.0:
        return v
    return (v / r).astype(np.float32)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
        np.float32,
    )


def gluLookAt(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz) -> None:
    """Multiply by the viewing matrix; float arithmetic, as libGLU's project.c."""
    eye = [float(eyex), float(eyey), float(eyez)]
    forward = np.array(
        [float(centerx) - eye[0], float(centery) - eye[1], float(centerz) - eye[2]], np.float32
    )
    up = np.array([upx, upy, upz], np.float64).astype(np.float32)
    forward = _normalize(forward)
    side = _normalize(_cross(forward, up))
    up = _cross(side, forward)
    m = np.eye(4, dtype=np.float32)  # m[col][row] as libGLU's GLfloat m[4][4]
    m[0, 0], m[1, 0], m[2, 0] = side
    m[0, 1], m[1, 1], m[2, 1] = up
    m[0, 2], m[1, 2], m[2, 2] = -forward
    gl = _GL()
    gl.glMultMatrixf(m.ravel())
    gl.glTranslated(-eye[0], -eye[1], -eye[2])


def gluOrtho2D(left, right, bottom, top) -> None:
    """glOrtho(left, right, bottom, top, -1, 1)."""
    _GL().glOrtho(float(left), float(right), float(bottom), float(top), -1.0, 1.0)


def gluPickMatrix(x, y, delX, delY, viewport=None) -> None:
    """Restrict drawing to a delX × delY region around window (x, y)."""
    x, y, delX, delY = float(x), float(y), float(delX), float(delY)
    if viewport is None:
        viewport = _GL().glGetIntegerv(C.GL_VIEWPORT)
    vp = [int(v) for v in np.asarray(viewport).ravel()[:4]]
    if delX <= 0 or delY <= 0:
        return
    gl = _GL()
    gl.glTranslatef(
        float(_f((vp[2] - 2 * (x - vp[0])) / delX)), float(_f((vp[3] - 2 * (y - vp[1])) / delY)), 0.0
    )
    gl.glScalef(float(_f(vp[2] / delX)), float(_f(vp[3] / delY)), 1.0)


def _mult_matrix_vecd(m, v):
    """__gluMultMatrixVecd: out[i] = Σ_k v[k]·m[4k + i], summed left to right (double)."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i]
            for i in range(4)]


def _mult_matricesd(a, b):
    """__gluMultMatricesd: r[4i + j] = Σ_k a[4i + k]·b[4k + j] (flat GL order)."""
    return [a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j]
            + a[4 * i + 3] * b[12 + j] for i in range(4) for j in range(4)]


def _invert_matrixd(m):
    """__gluInvertMatrixd (libGLU's cofactor inverse, Mesa bug #6748): None if det = 0."""
    inv = [0.0] * 16
    inv[0] = (m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15]
              + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10])
    inv[4] = (-m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15]
              - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10])
    inv[8] = (m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15]
              + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9])
    inv[12] = (-m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14]
               - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9])
    inv[1] = (-m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15]
              - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10])
    inv[5] = (m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15]
              + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10])
    inv[9] = (-m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15]
              - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9])
    inv[13] = (m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14]
               + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9])
    inv[2] = (m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15]
              + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6])
    inv[6] = (-m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15]
              - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6])
    inv[10] = (m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15]
               + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5])
    inv[14] = (-m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14]
               - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5])
    inv[3] = (-m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11]
              - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6])
    inv[7] = (m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11]
              + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6])
    inv[11] = (-m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11]
               - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5])
    inv[15] = (m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10]
               + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5])
    det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12]
    if det == 0:
        return None
    det = 1.0 / det
    return [x * det for x in inv]


def _flat_matrices(model, proj, view):
    """The three arguments as libGLU reads them: flat GL-order doubles, GLint viewport."""
    gl = _GL() if model is None or proj is None or view is None else None
    model = gl.glGetDoublev(C.GL_MODELVIEW_MATRIX) if model is None else model
    proj = gl.glGetDoublev(C.GL_PROJECTION_MATRIX) if proj is None else proj
    view = gl.glGetIntegerv(C.GL_VIEWPORT) if view is None else view
    mm = [float(x) for x in np.asarray(model, np.float64).ravel()[:16]]
    pm = [float(x) for x in np.asarray(proj, np.float64).ravel()[:16]]
    vp = [int(v) for v in np.asarray(view).ravel()[:4]]
    return mm, pm, vp


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Object -> window coordinates: (winX, winY, winZ), libGLU's arithmetic (project.c).
    ValueError if w == 0 (as PyOpenGL)."""
    mm, pm, vp = _flat_matrices(model, proj, view)
    v = _mult_matrix_vecd(pm, _mult_matrix_vecd(mm, [float(objX), float(objY),
                                                      float(objZ), 1.0]))
    if v[3] == 0.0:
        raise ValueError("Projection failed!")
    x, y, z = (c / v[3] * 0.5 + 0.5 for c in v[:3])
    return (x * vp[2] + vp[0], y * vp[3] + vp[1], z)


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Window -> object coordinates: (objX, objY, objZ), libGLU's arithmetic (project.c:
    the product inverted by cofactors). ValueError if not invertible or w == 0."""
    mm, pm, vp = _flat_matrices(model, proj, view)
    inv = _invert_matrixd(_mult_matricesd(mm, pm))
    if inv is None:
        raise ValueError("Projection failed!")
    v = [(float(winX) - vp[0]) / vp[2] * 2 - 1, (float(winY) - vp[1]) / vp[3] * 2 - 1,
         float(winZ) * 2 - 1, 1.0]
    out = _mult_matrix_vecd(inv, v)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return (out[0] / out[3], out[1] / out[3], out[2] / out[3])


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0,
                  far=1.0):
    """gluUnProject with a clip w and a depth range [near, far]: (objX, objY, objZ, objW),
    not divided by w, as libGLU's gluUnProject4. ValueError if not invertible or w = 0."""
    mm, pm, vp = _flat_matrices(model, proj, view)
    inv = _invert_matrixd(_mult_matricesd(mm, pm))
    if inv is None:
        raise ValueError("Projection failed!")
    near, far = float(near), float(far)
    v = [(float(winX) - vp[0]) / vp[2] * 2 - 1, (float(winY) - vp[1]) / vp[3] * 2 - 1,
         (float(winZ) - near) / (far - near) * 2 - 1, float(clipW)]
    out = _mult_matrix_vecd(inv, v)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(out)


def gluErrorString(errCode) -> bytes | None:
    """The text for a GL or GLU error code (bytes, as PyOpenGL returns it); None if unknown."""
    return _ERROR_STRINGS.get(int(errCode))


def gluGetString(name) -> bytes | None:
    name = int(name)
    if name == GLU_VERSION:
        return b"1.3"
    if name == GLU_EXTENSIONS:
        return b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "
    return None


# --- quadric objects -----------------------------------------------------------------


class GLUQuadric:
    """A quadric's state: normals, texture coordinates, orientation, draw style."""

    def __init__(self) -> None:
        self.normals = GLU_SMOOTH
        self.texture = False
        self.orientation = GLU_OUTSIDE
        self.draw_style = GLU_FILL
        self.error_callback: Callable[[int], object] | None = None

    def _error(self, which: int) -> None:
        if self.error_callback is not None:
            self.error_callback(which)

    def __repr__(self) -> str:
        return f"<GLUQuadric normals={self.normals} style={self.draw_style}>"


GLUquadric = GLUQuadric
GLUquadricObj = GLUQuadric


def gluNewQuadric() -> GLUQuadric:
    return GLUQuadric()


def gluDeleteQuadric(quad) -> None:
    """Nothing to free."""


def gluQuadricNormals(quad: GLUQuadric, normal) -> None:
    if int(normal) not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.normals = int(normal)


def gluQuadricTexture(quad: GLUQuadric, texture) -> None:
    quad.texture = bool(texture)


def gluQuadricOrientation(quad: GLUQuadric, orientation) -> None:
    if int(orientation) not in (GLU_OUTSIDE, GLU_INSIDE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricDrawStyle(quad: GLUQuadric, draw) -> None:
    if int(draw) not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.draw_style = int(draw)


def gluQuadricCallback(quad: GLUQuadric, which, callback) -> None:
    if int(which) != GLU_ERROR:
        quad._error(GLU_INVALID_ENUM)
        return
    quad.error_callback = callback


class _GLOut:
    """Sends quadric output to phong.gl.GL as immediate-mode calls."""

    def __init__(self) -> None:
        gl = _GL()
        self.begin, self.end = gl.glBegin, gl.glEnd
        self._n, self._v = gl.glNormal3f, gl.glVertex3f
        self._t = getattr(gl, "glTexCoord2f", None)

    def normal(self, x, y, z) -> None:
        self._n(float(x), float(y), float(z))

    def vertex(self, x, y, z) -> None:
        self._v(float(x), float(y), float(z))

    def tex(self, s, t) -> None:
        if self._t is not None:
            self._t(float(s), float(t))


class _ArrayOut(_GLOut):
    """Quadric output as :class:`_GLOut` sends it, each glBegin … glEnd block collected
    and drawn as arrays (``GL.primitive_arrays``): the same batch, no GL call per
    vertex. Where GL must see each call (glNewList, a pending error, inside glBegin)
    the calls go through one by one."""

    def __init__(self) -> None:
        gl = self._gl = _GL()
        self._n, self._v = gl.glNormal3f, gl.glVertex3f
        self._t = getattr(gl, "glTexCoord2f", None)
        self._verts: list | None = None

    def begin(self, mode) -> None:
        from phong.gl import _arrays, _context

        ctx = _context._current
        if (ctx is None or ctx.error or ctx.list_compiling is not None
                or ctx.begin_mode is not None):
            self._verts = None
            self._gl.glBegin(mode)
            return
        self._mode = mode
        self._verts, self._norms, self._texs = [], [], []
        self._normal = _f(ctx.current_normal)
        self._tex = tuple(_arrays.state(ctx).texcoord)
        self._textured = False

    def normal(self, x, y, z) -> None:
        if self._verts is None:
            self._n(float(x), float(y), float(z))
        else:
            self._normal = (x, y, z)

    def tex(self, s, t) -> None:
        if self._verts is None:
            if self._t is not None:
                self._t(float(s), float(t))
        else:
            self._tex = (s, t, 0.0, 1.0)
            self._textured = True

    def vertex(self, x, y, z) -> None:
        if self._verts is None:
            self._v(float(x), float(y), float(z))
        else:
            self._verts.append((x, y, z))
            self._norms.append(self._normal)
            self._texs.append(self._tex)

    def ready(self) -> bool:
        """Whether a whole block can go as arrays now (:meth:`block`)."""
        from phong.gl import _context

        ctx = _context._current
        return not (ctx is None or ctx.error or ctx.list_compiling is not None
                    or ctx.begin_mode is not None)

    def block(self, mode, v: np.ndarray, n: np.ndarray | None, n_set: np.ndarray | None,
              t: np.ndarray | None) -> None:
        """One glBegin … glEnd block computed with NumPy (only when :meth:`ready`): vertex k
        at v[k] (float32), after glNormal3f(*n[k]) where n_set[k] (all when n_set is None;
        no normal call when n is None), after glTexCoord2f(*t[k]) when t is given."""
        from phong.gl import _context

        k = v.shape[0]
        if n is None or (n_set is not None and not n_set.all()):
            current = np.broadcast_to(np.array(_context._current.current_normal, np.float32),
                                      (k, 3))
            if n is None:
                n = current
            else:
                last = np.maximum.accumulate(np.where(n_set, np.arange(k), -1))
                n = np.where((last >= 0)[:, None], n[np.maximum(last, 0)], current)
        if t is not None:
            t = np.concatenate([t, np.zeros((k, 1), np.float32), np.ones((k, 1), np.float32)],
                               axis=1)
        if not self._gl.primitive_arrays(mode, v, n, t):
            raise RuntimeError("quadric batch refused by GL.primitive_arrays")

    def end(self) -> None:
        if self._verts is None:
            self._gl.glEnd()
            return
        verts, self._verts = self._verts, None
        v = np.array(verts, np.float32).reshape(-1, 3)
        n = np.array(self._norms, np.float32).reshape(-1, 3)
        t = np.array(self._texs, np.float32).reshape(-1, 4) if self._textured else None
        if not self._gl.primitive_arrays(self._mode, v, n, t):   # cannot happen (begin)
            raise RuntimeError("quadric batch refused by GL.primitive_arrays")
        if not verts:   # no vertex: the normal / texture coordinates still became current
            self._n(*(float(c) for c in self._normal))
            if self._textured and self._t is not None:
                self._t(float(self._tex[0]), float(self._tex[1]))


class Recorder:
    """Collects quadric output as a list of calls: ("begin", mode), ("normal", x, y, z),
    ("tex", s, t), ("vertex", x, y, z), ("end",) — all float32 values."""

    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def begin(self, mode) -> None:
        self.calls.append(("begin", int(mode)))

    def end(self) -> None:
        self.calls.append(("end",))

    def normal(self, x, y, z) -> None:
        self.calls.append(("normal", _f(x), _f(y), _f(z)))

    def vertex(self, x, y, z) -> None:
        self.calls.append(("vertex", _f(x), _f(y), _f(z)))

    def tex(self, s, t) -> None:
        self.calls.append(("tex", _f(s), _f(t)))


def _sin(a) -> float:
    return math.sin(float(a))


def _cos(a) -> float:
    return math.cos(float(a))


def _frac(j: int, n: int) -> np.float32:
    """(float) j / n"""
    return _f(_f(j) / _f(n))


def _fracs(n: int) -> np.ndarray:
    """_frac(i, n) for i = 0 … n, (n + 1,) float32."""
    return np.arange(n + 1, dtype=np.float32) / np.float32(n)


def _pairs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rows a[0], b[0], a[1], b[1], … (a quad strip's vertex pairs)."""
    return np.stack([a, b], 1).reshape(-1, a.shape[1])


def _radius(r0: float, delta: np.float32, j: int, n: int) -> np.float32:
    """r0 - deltaRadius * ((float) j / n), r0 a double (as quad.c)."""
    return _f(r0 - float(_f(delta * _frac(j, n))))


def gluCylinder(quad, base, top, height, slices, stacks, _out=None) -> None:
    """A cylinder (cone) around +z from z = 0 (radius base) to z = height (radius top)."""
    q, out = quad, _out or _ArrayOut()
    base, top, height = float(base), float(top), float(height)
    slices, stacks = int(slices), int(stacks)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        q._error(GLU_INVALID_VALUE)
        return
    delta = _f(base - top)
    length = _f(math.sqrt(float(delta * delta) + height * height))
    if length == 0.0:
        q._error(GLU_INVALID_VALUE)
        return
    smooth, flat, style = q.normals == GLU_SMOOTH, q.normals == GLU_FLAT, q.draw_style
    z_normal = _f(delta / length)
    xy = float(_f(height / float(length)))
    sign = 1.0 if q.orientation == GLU_OUTSIDE else -1.0
    n = slices + 1
    s, c = np.zeros(n, np.float32), np.zeros(n, np.float32)
    s2, c2 = np.zeros(n, np.float32), np.zeros(n, np.float32)
    s3, c3 = np.zeros(n, np.float32), np.zeros(n, np.float32)
    for i in range(slices):
        a = _f(2 * _PI * i / slices)
        s2[i], c2[i] = sign * xy * _sin(a), sign * xy * _cos(a)
        s[i], c[i] = _sin(a), _cos(a)
        a3 = _f(2 * _PI * (i - 0.5) / slices)
        s3[i], c3[i] = sign * xy * _sin(a3), sign * xy * _cos(a3)
    for arr in (s, c, s2, c2, s3, c3):
        arr[slices] = arr[0]
    ns, nc = (s3, c3) if flat else (s2, c2)
    outside = q.orientation == GLU_OUTSIDE
    tex = q.texture

    def z_at(j: int) -> np.float32:
        return _f(j * height / stacks)

    def strip_normal(i: int) -> None:
        if smooth or flat:
            out.normal(ns[i], nc[i], z_normal)

    if style == GLU_FILL:
        fast = hasattr(out, "block") and out.ready()
        m = slices + 1
        u = np.float32(1) - _fracs(slices)
        normals = (np.stack([ns[:m], nc[:m], np.full(m, z_normal, np.float32)], 1)
                   if smooth or flat else None)
        for j in range(stacks):
            z_lo, z_hi = z_at(j), z_at(j + 1)
            r_lo, r_hi = _radius(base, delta, j, stacks), _radius(base, delta, j + 1, stacks)
            if fast:   # the loop below, with NumPy (the same float32 products)
                lo = np.stack([r_lo * s[:m], r_lo * c[:m], np.full(m, z_lo, np.float32)], 1)
                hi = np.stack([r_hi * s[:m], r_hi * c[:m], np.full(m, z_hi, np.float32)], 1)
                (a, ja), (b, jb) = ((lo, j), (hi, j + 1)) if outside else ((hi, j + 1), (lo, j))
                t = None
                if tex:
                    t = _pairs(np.stack([u, np.full(m, _frac(ja, stacks), np.float32)], 1),
                               np.stack([u, np.full(m, _frac(jb, stacks), np.float32)], 1))
                out.block(C.GL_QUAD_STRIP, _pairs(a, b),
                          None if normals is None else _pairs(normals, normals), None, t)
                continue
            out.begin(C.GL_QUAD_STRIP)
            for i in range(slices + 1):
                strip_normal(i)
                u = _f(1 - _frac(i, slices))
                first = (r_lo, z_lo, j) if outside else (r_hi, z_hi, j + 1)
                second = (r_hi, z_hi, j + 1) if outside else (r_lo, z_lo, j)
                for r, z, jj in (first, second):
                    if tex:
                        out.tex(u, _frac(jj, stacks))
                    out.vertex(r * s[i], r * c[i], z)
            out.end()
        return
    if style == GLU_POINT:
        out.begin(C.GL_POINTS)
        for i in range(slices):
            if smooth or flat:
                out.normal(s2[i], c2[i], z_normal)
            for j in range(stacks + 1):
                r = _radius(base, delta, j, stacks)
                if tex:
                    out.tex(_f(1 - _frac(i, slices)), _frac(j, stacks))
                out.vertex(r * s[i], r * c[i], z_at(j))
        out.end()
        return
    if style not in (GLU_LINE, GLU_SILHOUETTE):
        return

    def ring(j: int) -> None:
        r, z = _radius(base, delta, j, stacks), z_at(j)
        out.begin(C.GL_LINE_STRIP)
        for i in range(slices + 1):
            strip_normal(i)
            if tex:
                out.tex(_f(1 - _frac(i, slices)), _frac(j, stacks))
            out.vertex(r * s[i], r * c[i], z)
        out.end()

    if style == GLU_LINE:
        for j in range(1, stacks):
            ring(j)
    for j in (0, stacks):
        ring(j)
    for i in range(slices):
        if smooth or flat:
            out.normal(s2[i], c2[i], 0.0)
        out.begin(C.GL_LINE_STRIP)
        for j in range(stacks + 1):
            r = _radius(base, delta, j, stacks)
            if tex:
                out.tex(_f(1 - _frac(i, slices)), _frac(j, stacks))
            out.vertex(r * s[i], r * c[i], z_at(j))
        out.end()


def gluDisk(quad, inner, outer, slices, loops, _out=None) -> None:
    """A disk in z = 0 (normal +z outside), radius inner .. outer."""
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0, _out=_out)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep, _out=None) -> None:
    """A sector of a disk; angles in degrees clockwise from +y (GLU's convention)."""
    q, out = quad, _out or _ArrayOut()
    inner, outer = float(inner), float(outer)
    start, sweep = float(start), float(sweep)
    slices, loops = int(slices), int(loops)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        q._error(GLU_INVALID_VALUE)
        return
    if sweep < -360.0 or sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta = _f(outer - inner)
    offset = float(_f(start / 180.0 * _PI))
    s, c = np.zeros(slices + 1, np.float32), np.zeros(slices + 1, np.float32)
    for i in range(slices + 1):
        a = _f(offset + ((_PI * sweep) / 180.0) * i / slices)
        s[i], c[i] = _sin(a), _cos(a)
    if full:
        s[slices], c[slices] = s[0], c[0]
    if q.normals in (GLU_FLAT, GLU_SMOOTH):
        out.normal(0.0, 0.0, 1.0 if q.orientation == GLU_OUTSIDE else -1.0)
    outside, tex, style = q.orientation == GLU_OUTSIDE, q.texture, q.draw_style

    def radius(j: int) -> np.float32:
        return _radius(outer, delta, j, loops)

    def vert(r, i: int) -> None:
        if tex:
            t = float(_f(float(r) / outer / 2))
            out.tex(_f(float(_f(t * s[i])) + 0.5), _f(float(_f(t * c[i])) + 0.5))
        out.vertex(r * s[i], r * c[i], 0.0)

    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            out.begin(C.GL_TRIANGLE_FAN)
            if tex:
                out.tex(0.5, 0.5)
            out.vertex(0.0, 0.0, 0.0)
            r_lo = radius(loops - 1)
            order = range(slices, -1, -1) if outside else range(slices + 1)
            for i in order:
                vert(r_lo, i)
            out.end()
        else:
            finish = loops
        fast = hasattr(out, "block") and out.ready()
        m = slices + 1

        def ring(r) -> tuple[np.ndarray, np.ndarray | None]:
            """vert(r, i) for i = 0 … slices, with NumPy: vertices and texcoords."""
            v = np.stack([r * s[:m], r * c[:m], np.zeros(m, np.float32)], 1)
            if not tex:
                return v, None
            t = np.float32(float(_f(float(r) / outer / 2)))
            st = [((t * a).astype(np.float64) + 0.5).astype(np.float32) for a in (s[:m], c[:m])]
            return v, np.stack(st, 1)

        for j in range(finish):
            r_lo, r_hi = radius(j), radius(j + 1)
            if fast:   # the loop below, with NumPy (the same float32 products)
                (va, ta), (vb, tb) = ring(r_lo), ring(r_hi)
                if not outside:
                    (va, ta), (vb, tb) = (vb, tb), (va, ta)
                out.block(C.GL_QUAD_STRIP, _pairs(va, vb), None, None,
                          None if ta is None else _pairs(ta, tb))
                continue
            out.begin(C.GL_QUAD_STRIP)
            for i in range(slices + 1):
                pair = (r_lo, r_hi) if outside else (r_hi, r_lo)
                for r in pair:
                    vert(r, i)
            out.end()
    elif style == GLU_POINT:
        out.begin(C.GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                vert(radius(j), i)
        out.end()
    elif style == GLU_LINE:
        if inner == outer:
            out.begin(C.GL_LINE_STRIP)
            for i in range(slices + 1):
                if tex:
                    out.tex(_f(float(s[i] / _f(2)) + 0.5), _f(float(c[i] / _f(2)) + 0.5))
                out.vertex(inner * float(s[i]), inner * float(c[i]), 0.0)
            out.end()
            return
        for j in range(loops + 1):
            r = radius(j)
            out.begin(C.GL_LINE_STRIP)
            for i in range(slices + 1):
                vert(r, i)
            out.end()
        for i in range(slices2):
            out.begin(C.GL_LINE_STRIP)
            for j in range(loops + 1):
                vert(radius(j), i)
            out.end()
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for i in (0, slices):
                out.begin(C.GL_LINE_STRIP)
                for j in range(loops + 1):
                    vert(radius(j), i)
                out.end()
        for j in (0, loops):
            r = radius(j)
            out.begin(C.GL_LINE_STRIP)
            for i in range(slices + 1):
                vert(r, i)
            out.end()
            if inner == outer:
                break


def gluSphere(quad, radius, slices, stacks, _out=None) -> None:
    """A sphere around the origin: slices around +z, stacks from +z to -z."""
    q, out = quad, _out or _ArrayOut()
    radius = float(radius)
    slices, stacks = int(slices), int(stacks)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if stacks >= _CACHE_SIZE:
        stacks = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        q._error(GLU_INVALID_VALUE)
        return
    smooth, flat, style = q.normals == GLU_SMOOTH, q.normals == GLU_FLAT, q.draw_style
    outside, tex = q.orientation == GLU_OUTSIDE, q.texture
    sign = 1.0 if outside else -1.0
    # sphere caches: a = around (slices), b = down (stacks); 1 vertices, 2 vertex normals,
    # 3 face normals. Sized like quad.c's so its out-of-range read (the bottom apex's
    # normal reads the slice cache at index `stacks`) finds the value it had (else 0).
    s1a, c1a = np.zeros(_CACHE_SIZE, np.float32), np.zeros(_CACHE_SIZE, np.float32)
    s3a, c3a = np.zeros(_CACHE_SIZE, np.float32), np.zeros(_CACHE_SIZE, np.float32)
    s1b, c1b = np.zeros(stacks + 1, np.float32), np.zeros(stacks + 1, np.float32)
    s2b, c2b = np.zeros(stacks + 1, np.float32), np.zeros(stacks + 1, np.float32)
    s3b, c3b = np.zeros(stacks + 1, np.float32), np.zeros(stacks + 1, np.float32)
    for i in range(slices):
        a = _f(2 * _PI * i / slices)
        s1a[i], c1a[i] = _sin(a), _cos(a)
        a3 = _f(2 * _PI * (i - 0.5) / slices)
        s3a[i], c3a[i] = _sin(a3), _cos(a3)
    for j in range(stacks + 1):
        a = _f(_PI * j / stacks)
        s2b[j], c2b[j] = sign * _sin(a), sign * _cos(a)
        s1b[j], c1b[j] = radius * _sin(a), radius * _cos(a)
        a3 = _f(_PI * (j - 0.5) / stacks)
        s3b[j], c3b[j] = sign * _sin(a3), sign * _cos(a3)
    s1b[0] = s1b[stacks] = 0.0  # make sure it comes to a point
    s1a[slices], c1a[slices] = s1a[0], c1a[0]
    s3a[slices], c3a[slices] = s3a[0], c3a[0]
    s2a, c2a = s1a, c1a  # vertex normals around = vertex positions around

    def normal_at(i: int, st, ct) -> None:
        out.normal(s2a[i] * st, c2a[i] * st, ct)

    if style == GLU_FILL:
        t1 = t2 = t3 = t4 = ct3 = ct4 = _f(0.0)
        if not tex:
            start, finish = 1, stacks - 1
            # the +z end: a fan
            t2, z_hi = s1b[1], c1b[1]
            if flat:
                t3, ct3 = s3b[1], c3b[1]
            elif smooth:
                t3, ct3 = s2b[1], c2b[1]
                out.normal(s2a[0] * s2b[0], c2a[0] * s2b[0], c2b[0])
            out.begin(C.GL_TRIANGLE_FAN)
            out.vertex(0.0, 0.0, radius)
            for i in range(slices, -1, -1) if outside else range(slices + 1):
                if smooth:
                    normal_at(i, t3, ct3)
                elif flat:
                    if not outside:
                        out.normal(s3a[i] * t3, c3a[i] * t3, ct3)
                    elif i != slices:
                        out.normal(s3a[i + 1] * t3, c3a[i + 1] * t3, ct3)
                out.vertex(t2 * s1a[i], t2 * c1a[i], z_hi)
            out.end()
            # the -z end
            t2, z_hi = s1b[stacks - 1], c1b[stacks - 1]
            if flat:
                t3, ct3 = s3b[stacks], c3b[stacks]
            elif smooth:
                t3, ct3 = s2b[stacks - 1], c2b[stacks - 1]
                out.normal(s2a[stacks] * s2b[stacks], c2a[stacks] * s2b[stacks], c2b[stacks])
            out.begin(C.GL_TRIANGLE_FAN)
            out.vertex(0.0, 0.0, -radius)
            for i in range(slices + 1) if outside else range(slices, -1, -1):
                if smooth:
                    normal_at(i, t3, ct3)
                elif flat:
                    if outside:
                        out.normal(s3a[i] * t3, c3a[i] * t3, ct3)
                    elif i != slices:
                        out.normal(s3a[i + 1] * t3, c3a[i + 1] * t3, ct3)
                out.vertex(t2 * s1a[i], t2 * c1a[i], z_hi)
            out.end()
        else:
            start, finish = 0, stacks
        fast = hasattr(out, "block") and out.ready()
        m = slices + 1
        u = np.float32(1) - _fracs(slices)
        for j in range(start, finish):
            z_lo, z_hi = c1b[j], c1b[j + 1]
            t1, t2 = s1b[j], s1b[j + 1]
            if flat:
                t4, ct4 = s3b[j + 1], c3b[j + 1]
            elif smooth:
                if outside:
                    t3, ct3, t4, ct4 = s2b[j + 1], c2b[j + 1], s2b[j], c2b[j]
                else:
                    t3, ct3, t4, ct4 = s2b[j], c2b[j], s2b[j + 1], c2b[j + 1]
            if fast:   # the loop below, with NumPy (the same float32 products)
                hi = np.stack([t2 * s1a[:m], t2 * c1a[:m], np.full(m, z_hi, np.float32)], 1)
                lo = np.stack([t1 * s1a[:m], t1 * c1a[:m], np.full(m, z_lo, np.float32)], 1)
                v_hi, v_lo = _f(1 - _frac(j + 1, stacks)), _f(1 - _frac(j, stacks))
                first, second = (hi, lo) if outside else (lo, hi)
                tv = (v_hi, v_lo) if outside else (v_lo, v_hi)
                n = n_set = t = None
                if smooth:
                    n = _pairs(np.stack([s2a[:m] * t3, c2a[:m] * t3, np.full(m, ct3, np.float32)], 1),
                               np.stack([s2a[:m] * t4, c2a[:m] * t4, np.full(m, ct4, np.float32)], 1))
                elif flat:
                    n2 = np.stack([s3a[:m] * t4, c3a[:m] * t4, np.full(m, ct4, np.float32)], 1)
                    n, n_set = _pairs(n2, n2), np.tile([False, True], m)
                if tex:
                    t = _pairs(np.stack([u, np.full(m, tv[0], np.float32)], 1),
                               np.stack([u, np.full(m, tv[1], np.float32)], 1))
                out.block(C.GL_QUAD_STRIP, _pairs(first, second), n, n_set, t)
                continue
            out.begin(C.GL_QUAD_STRIP)
            for i in range(slices + 1):
                u = _f(1 - _frac(i, slices))
                if smooth:
                    normal_at(i, t3, ct3)
                if outside:
                    if tex:
                        out.tex(u, _f(1 - _frac(j + 1, stacks)))
                    out.vertex(t2 * s1a[i], t2 * c1a[i], z_hi)
                else:
                    if tex:
                        out.tex(u, _f(1 - _frac(j, stacks)))
                    out.vertex(t1 * s1a[i], t1 * c1a[i], z_lo)
                if smooth:
                    normal_at(i, t4, ct4)
                elif flat:
                    out.normal(s3a[i] * t4, c3a[i] * t4, ct4)
                if outside:
                    if tex:
                        out.tex(u, _f(1 - _frac(j, stacks)))
                    out.vertex(t1 * s1a[i], t1 * c1a[i], z_lo)
                else:
                    if tex:
                        out.tex(u, _f(1 - _frac(j + 1, stacks)))
                    out.vertex(t2 * s1a[i], t2 * c1a[i], z_hi)
            out.end()
    elif style == GLU_POINT:
        out.begin(C.GL_POINTS)
        for j in range(stacks + 1):
            t1, ct1 = s1b[j], c1b[j]
            t2, ct2 = s2b[j], c2b[j]
            for i in range(slices):
                if smooth or flat:
                    normal_at(i, t2, ct2)
                if tex:
                    out.tex(_f(1 - _frac(i, slices)), _f(1 - _frac(j, stacks)))
                out.vertex(t1 * s1a[i], t1 * c1a[i], ct1)
        out.end()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            t1, ct1 = s1b[j], c1b[j]
            t2, ct2 = s2b[j], c2b[j]
            out.begin(C.GL_LINE_STRIP)
            for i in range(slices + 1):
                if flat:
                    out.normal(s3a[i] * t2, c3a[i] * t2, ct2)
                elif smooth:
                    normal_at(i, t2, ct2)
                if tex:
                    out.tex(_f(1 - _frac(i, slices)), _f(1 - _frac(j, stacks)))
                out.vertex(t1 * s1a[i], t1 * c1a[i], ct1)
            out.end()
        for i in range(slices):
            t1, ct1 = s1a[i], c1a[i]
            t2, ct2 = s2a[i], c2a[i]
            out.begin(C.GL_LINE_STRIP)
            for j in range(stacks + 1):
                if flat:
                    out.normal(t2 * s3b[j], ct2 * s3b[j], c3b[j])
                elif smooth:
                    out.normal(t2 * s2b[j], ct2 * s2b[j], c2b[j])
                if tex:
                    out.tex(_f(1 - _frac(i, slices)), _f(1 - _frac(j, stacks)))
                out.vertex(t1 * s1b[j], ct1 * s1b[j], c1b[j])
            out.end()


# --- mipmaps (libGLU 9.0 mipmap.c) ------------------------------------------------------


def _nearest_power(value: int) -> int:
    """libGLU's nearestPower: the power of two nearest to value (3·2^k rounds up)."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def _halve(img: np.ndarray) -> np.ndarray:
    """One mipmap step as libGLU's halveImage / halve1Dimage compute it: each texel the
    mean of a 2×2 block (of a pair when one side is 1), integers as (a + b + c + d + 2) / 4
    and (a + b) / 2 (truncated, as halve1Dimage does)."""
    h, w = img.shape[:2]
    integer = img.dtype.kind in "ui"
    # (floats sum in float32, left to right, as halveImage_float's C expression does)
    a = img.astype(np.int64 if integer else np.float32)
    def div(x, n):   # C's integer division truncates toward zero
        return np.where(x < 0, -((-x) // n), x // n)

    if w > 1 and h > 1:
        q = a[0:h - 1:2, 0:w - 1:2] + a[0:h - 1:2, 1::2] + a[1::2, 0:w - 1:2] + a[1::2, 1::2]
        out = div(q + 2, 4) if integer else q / np.float32(4)
    elif w > 1:
        p = a[:, 0:w - 1:2] + a[:, 1::2]
        out = div(p, 2) if integer else p / np.float32(2)
    else:
        p = a[0:h - 1:2] + a[1::2]
        out = div(p, 2) if integer else p / np.float32(2)
    return out.astype(img.dtype)


def _scale(img: np.ndarray, w: int, h: int) -> np.ndarray:
    """gluBuild*DMipmapLevelsCore's resize of the user's image to w × h: libGLU's
    scale_internal_<type> box filter in float, bit for bit (_mipmap.scale_typed); an exact
    halving is halveImage_<type>."""
    ih, iw = img.shape[:2]
    if iw == 2 * w and ih == 2 * h:
        return _halve(img)
    return _mipmap.scale_typed(img, w, h)


def _mipmap_args(format, type):  # noqa: A002 - GLU's names
    """checkMipmapArgs (+ the formats and types phong's textures take): (fmt, type, ncomp,
    dtype), or a GLU error code."""
    from phong.gl import _texture

    try:
        fmt, type_ = int(format), int(type)
    except (TypeError, ValueError):
        return GLU_INVALID_ENUM
    if fmt not in _mipmap._GROUP or fmt == C.GL_STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if type_ not in _texture._TYPES:
        if type_ == C.GL_BITMAP or type_ in _texture._PACKED:
            raise NotImplementedError(f"GLU mipmaps of type {type_:#x} (bitmap / packed "
                                      "pixels) are not converted by phong")
        return GLU_INVALID_ENUM
    if fmt not in _texture._FORMATS:
        raise NotImplementedError(f"GLU mipmaps of format {fmt:#x} are not textures in phong")
    return fmt, type_, _mipmap._GROUP[fmt], np.dtype(_texture._TYPES[type_])


def _compute_log(value: int) -> int:
    """libGLU's computeLog: log2 of a power of two, else -1."""
    return value.bit_length() - 1 if value > 0 and value & (value - 1) == 0 else -1


def _legal_levels(user: int, base: int, mx: int, total: int) -> bool:
    """isLegalLevels."""
    return not (base < 0 or base < user or mx < base or total < mx)


class _TightUnpack:
    """libGLU sets the unpack modes for its own level images and restores them after."""

    KEYS = (C.GL_UNPACK_ALIGNMENT, C.GL_UNPACK_ROW_LENGTH, C.GL_UNPACK_SKIP_PIXELS,
            C.GL_UNPACK_SKIP_ROWS)

    def __init__(self, ctx, alignment: int) -> None:
        self.ctx, self.alignment = ctx, alignment

    def __enter__(self):
        self.store = {k: self.ctx.misc.get(("pixelstore", k)) for k in self.KEYS}
        for k in self.KEYS:
            self.ctx.misc[("pixelstore", k)] = self.alignment if k == C.GL_UNPACK_ALIGNMENT else 0
        return self

    def __exit__(self, *exc) -> None:
        for k, v in self.store.items():
            if v is None:
                self.ctx.misc.pop(("pixelstore", k), None)
            else:
                self.ctx.misc[("pixelstore", k)] = v


def _build2d_core(target, internalFormat, width, height, w2, h2, fmt, type_, ncomp, dtype,
                  user, base, mx, data) -> int:
    """gluBuild2DMipmapLevelsCore: the user's image resized to w2 × h2 by
    scale_internal_<type> if needed, then halved (halveImage_<type>) down to 1 × 1; level
    user + k given with glTexImage2D when base ≤ level ≤ max."""
    from phong.gl import _context, _texture

    GL = _GL()
    ctx = _context.current()
    raw = _texture.unpack_raw(ctx, data, width, height, ncomp, dtype)
    img = raw if (w2, h2) == (width, height) else _scale(raw, w2, h2)
    levels = max(_compute_log(w2), _compute_log(h2)) + user
    with _TightUnpack(ctx, 1):
        for level in range(user, levels + 1):
            if base <= level <= mx:
                GL.glTexImage2D(target, level, internalFormat, img.shape[1], img.shape[0], 0,
                                fmt, type_, np.ascontiguousarray(img))
            if img.shape[0] == 1 and img.shape[1] == 1:
                break
            img = _halve(img)
    return 0


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data) -> int:  # noqa: A002
    """Every mipmap level of an image, as libGLU builds them: the image resized to the
    nearest powers of two (if it is not already), then halved level by level down to
    1×1, each level given with glTexImage2D. Returns 0, or a GLU error code."""
    args = _mipmap_args(format, type)
    if isinstance(args, int):
        return args
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    w2, h2 = _nearest_power(width), _nearest_power(height)
    levels = max(_compute_log(w2), _compute_log(h2))
    return _build2d_core(target, internalFormat, width, height, w2, h2, *args, 0, 0, levels,
                         data)


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type,  # noqa: A002
                           level, base, max, data) -> int:  # noqa: A002 - GLU's names
    """Levels level.. of a power-of-two image (no resize), those in [base, max] given
    with glTexImage2D, as libGLU; GLU_INVALID_VALUE for a size that is not a power of
    two or levels out of order (isLegalLevels)."""
    args = _mipmap_args(format, type)
    if isinstance(args, int):
        return args
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    user, base, mx = int(level), int(base), int(max)
    levels = builtins.max(_compute_log(width), _compute_log(height)) + user
    if not _legal_levels(user, base, mx, levels):
        return GLU_INVALID_VALUE
    return _build2d_core(target, internalFormat, width, height, width, height, *args,
                         user, base, mx, data)


def _build1d_core(target, internalFormat, width, w2, fmt, type_, ncomp, dtype, user, base,
                  mx, data) -> int:
    """gluBuild1DMipmapLevelsCore: the image converted to GLushort (fill_image), each
    level scale_internal of the previous one, given as GL_UNSIGNED_SHORT texels with
    glTexImage1D (unpack alignment 2)."""
    from phong.gl import _context, _texture

    GL = _GL()
    ctx = _context.current()
    raw = _texture.unpack_raw(ctx, data, width, 1, ncomp, dtype)
    img = _mipmap.fill_image(raw, fmt in _mipmap.INDEX_FORMATS)
    levels = _compute_log(w2) + user
    neww = w2
    with _TightUnpack(ctx, 2):
        for level in range(user, levels + 1):
            if img.shape[1] != neww:
                img = _mipmap.scale_image16(img, neww, 1)
            if base <= level <= mx:
                GL.glTexImage1D(target, level, internalFormat, img.shape[1], 0, fmt,
                                C.GL_UNSIGNED_SHORT, np.ascontiguousarray(img))
            if neww > 1:
                neww //= 2
    return 0


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data) -> int:  # noqa: A002
    """gluBuild2DMipmaps' 1-D form: libGLU's GLushort path (fill_image, scale_internal per
    level), glTexImage1D per level."""
    args = _mipmap_args(format, type)
    if isinstance(args, int):
        return args
    width = int(width)
    if width < 1:
        return GLU_INVALID_VALUE
    w2 = _nearest_power(width)
    return _build1d_core(target, internalFormat, width, w2, *args, 0, 0, _compute_log(w2),
                         data)


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type,  # noqa: A002
                           level, base, max, data) -> int:  # noqa: A002 - GLU's names
    """gluBuild2DMipmapLevels' 1-D form."""
    args = _mipmap_args(format, type)
    if isinstance(args, int):
        return args
    width = int(width)
    if width < 1:
        return GLU_INVALID_VALUE
    user, base, mx = int(level), int(base), int(max)
    if not _legal_levels(user, base, mx, _compute_log(width) + user):
        return GLU_INVALID_VALUE
    return _build1d_core(target, internalFormat, width, width, *args, user, base, mx, data)


def _halve_3d(vol: np.ndarray) -> np.ndarray:
    """One 3-D mipmap step of a (depth, height, width, n) volume as libGLU's halveImage3D
    and halveImageSlice compute it: each component the mean of the 2×2×2 block (of the
    2×2 block of a one-row or one-column slice, of the pair of a 1×1 column), summed in
    double in libGLU's order, then stored as the type's shove does — a C cast, truncated
    toward zero for integers (no rounding, unlike halveImage_<type>'s (Σ + 2) / 4)."""
    d, h, w = vol.shape[:3]
    a = vol.astype(np.float64)
    if w > 1 and h > 1:
        parts = [a[k::2][:d // 2, j::2][:, :h // 2, i::2][:, :, :w // 2]
                 for k in (0, 1) for j in (0, 1) for i in (0, 1)]
        # (libGLU's order: src, +group, +row, +row+group, then the same one image on)
    elif w > 1:   # a horizontal slice (height 1): x pairs of two images
        parts = [a[k::2][:d // 2, :, i::2][:, :, :w // 2] for k in (0, 1) for i in (0, 1)]
    elif h > 1:   # a vertical slice (width 1): row pairs of two images
        parts = [a[k::2][:d // 2, j::2][:, :h // 2] for k in (0, 1) for j in (0, 1)]
    else:         # a 1×1 column
        parts = [a[k::2][:d // 2] for k in (0, 1)]
    total = np.zeros_like(parts[0])
    for p in parts:
        total = total + p
    out = total / float(len(parts))
    if vol.dtype.kind in "ui":
        out = np.trunc(out)
    return out.astype(vol.dtype)


def _build3d_core(target, internalFormat, width, height, depth, w2, h2, d2, fmt, type_,
                  ncomp, dtype, user, base, mx, data) -> int:
    """gluBuild3DMipmapLevelsCore: the image (resized to w2 × h2 × d2 by gluScaleImage3D —
    GLushort, scaleInternal3D's centred boxes — when that is not its size) as level
    ``user``, then halved — halveImage3D while the depth is above 1, the
    2-D halveImage_<type> after — down to 1 × 1 × 1; levels in [base, max] given with
    glTexImage3D."""
    from phong.gl import _context, _texture

    GL = _GL()
    ctx = _context.current()
    raw = _texture.unpack_raw(ctx, data, width, height * depth, ncomp, dtype)
    vol = raw.reshape(depth, height, width, ncomp)
    if (w2, h2, d2) != (width, height, depth):   # gluScaleImage3D, through GLushort
        index = fmt in _mipmap.INDEX_FORMATS
        vol16 = _mipmap.scale_3d(_mipmap.fill_image(vol, index), w2, h2, d2)
        vol = _mipmap.empty_image(vol16, dtype, index)
    levels = builtins.max(_compute_log(w2), _compute_log(h2), _compute_log(d2)) + user
    with _TightUnpack(ctx, 1):
        for level in range(user, levels + 1):
            if base <= level <= mx:
                GL.glTexImage3D(target, level, internalFormat, vol.shape[2], vol.shape[1],
                                vol.shape[0], 0, fmt, type_, np.ascontiguousarray(vol))
            if vol.shape[:3] == (1, 1, 1):
                break
            if vol.shape[0] > 1:
                vol = _halve_3d(vol)
            else:
                vol = _halve(vol[0])[None]
    return 0


def _fit_3d(width: int, height: int, depth: int) -> tuple[int, int, int]:
    """closestFit3D: the nearest powers of two, halved together until level 1 fits
    GL_MAX_3D_TEXTURE_SIZE (libGLU asks a proxy texture; llvmpipe's limit is 2048)."""
    from phong.gl import _texture

    w, h, d = _nearest_power(width), _nearest_power(height), _nearest_power(depth)
    while builtins.max(w, h, d) // 2 > _texture.MAX_3D_TEXTURE_SIZE and (w, h, d) != (1, 1, 1):
        w, h, d = builtins.max(w // 2, 1), builtins.max(h // 2, 1), builtins.max(d // 2, 1)
    return w, h, d


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type,  # noqa: A002
                      data) -> int:
    """Every mipmap level of a 3-D image, as libGLU 9.0 builds them (closestFit3D, then
    _build3d_core). Returns 0, or a GLU error code."""
    args = _mipmap_args(format, type)
    if isinstance(args, int):
        return args
    width, height, depth = int(width), int(height), int(depth)
    if width < 1 or height < 1 or depth < 1:
        return GLU_INVALID_VALUE
    w2, h2, d2 = _fit_3d(width, height, depth)
    levels = builtins.max(_compute_log(w2), _compute_log(h2), _compute_log(d2))
    return _build3d_core(target, internalFormat, width, height, depth, w2, h2, d2, *args,
                         0, 0, levels, data)


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format,  # noqa: A002
                           type, level, base, max, data) -> int:  # noqa: A002 - GLU's names
    """Levels level.. of a 3-D image (no resize: a side not a power of two is halved as
    it is, as libGLU does), those in [base, max] given with glTexImage3D;
    GLU_INVALID_VALUE for levels out of order (isLegalLevels)."""
    args = _mipmap_args(format, type)
    if isinstance(args, int):
        return args
    width, height, depth = int(width), int(height), int(depth)
    if width < 1 or height < 1 or depth < 1:
        return GLU_INVALID_VALUE
    user, base, mx = int(level), int(base), int(max)
    # (a side not a power of two counts -1 and is halved as it is: libGLU)
    logs = (_compute_log(width), _compute_log(height), _compute_log(depth))
    if not _legal_levels(user, base, mx, builtins.max(logs) + user):
        return GLU_INVALID_VALUE
    return _build3d_core(target, internalFormat, width, height, depth, width, height, depth,
                         *args, user, base, mx, data)


def gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut,  # noqa: A002
                  dataOut) -> int:
    """Resize an image as libGLU does: the elements converted to GLushort (fill_image,
    under the unpack modes), scale_internal's centred box filter ((Σ + 0.5) / area), and
    converted to typeOut (empty_image, under the pack modes) into dataOut. Returns 0 or a
    GLU error code."""
    from phong.gl import _context, _texture

    win, hin, wout, hout = int(wIn), int(hIn), int(wOut), int(hOut)
    if 0 in (win, hin, wout, hout):
        return 0
    if min(win, hin, wout, hout) < 0:
        return GLU_INVALID_VALUE
    fmt, tin, tout = int(format), int(typeIn), int(typeOut)
    legal = set(_texture._TYPES) | set(_texture._PACKED) | {C.GL_BITMAP}
    if fmt not in _mipmap._GROUP or tin not in legal or tout not in legal:
        return GLU_INVALID_ENUM
    if tin not in _texture._TYPES or tout not in _texture._TYPES:
        raise NotImplementedError("gluScaleImage of bitmap / packed pixel types is not "
                                  "converted by phong")
    ctx = _context.current()
    comps = _mipmap._GROUP[fmt]
    index = fmt in _mipmap.INDEX_FORMATS
    raw = _texture.unpack_raw(ctx, dataIn, win, hin, comps, _texture._TYPES[tin])
    out16 = _mipmap.scale_image16(_mipmap.fill_image(raw, index), wout, hout)
    values = _mipmap.empty_image(out16, _texture._TYPES[tout], index)
    ps = ctx.misc
    pack = {"alignment": int(ps.get(("pixelstore", C.GL_PACK_ALIGNMENT), 4)),
            "row_length": int(ps.get(("pixelstore", C.GL_PACK_ROW_LENGTH), 0)),
            "skip_rows": int(ps.get(("pixelstore", C.GL_PACK_SKIP_ROWS), 0)),
            "skip_pixels": int(ps.get(("pixelstore", C.GL_PACK_SKIP_PIXELS), 0))}
    _mipmap.pack_into(ctx, dataOut, values, pack)
    return 0


def gluCheckExtension(extName, extString) -> int:
    """GL_TRUE (1) if extName is one of the space-separated words of extString (libGLU's
    strtok on " "), else GL_FALSE (0); a None extString is GL_FALSE."""
    if extString is None:
        return 0

    def text(x) -> bytes:
        return bytes(x) if not isinstance(x, str) else x.encode()

    name = text(extName)
    return int(any(word == name for word in text(extString).split(b" ") if word))


__all__ += ["gluBuild3DMipmaps", "gluBuild3DMipmapLevels"]
__all__ += ["gluBuild2DMipmaps", "gluBuild2DMipmapLevels", "gluBuild1DMipmaps",
            "gluBuild1DMipmapLevels", "gluScaleImage", "gluCheckExtension"]


# --- the polygon tessellator (libtess; the algorithm in _tess.py) ---------------------

GLU_TESS_BEGIN = 100100
GLU_TESS_VERTEX = 100101
GLU_TESS_END = 100102
GLU_TESS_ERROR = 100103
GLU_TESS_EDGE_FLAG = 100104
GLU_TESS_COMBINE = 100105
GLU_TESS_BEGIN_DATA = 100106
GLU_TESS_VERTEX_DATA = 100107
GLU_TESS_END_DATA = 100108
GLU_TESS_ERROR_DATA = 100109
GLU_TESS_EDGE_FLAG_DATA = 100110
GLU_TESS_COMBINE_DATA = 100111
GLU_TESS_WINDING_RULE = 100140
GLU_TESS_BOUNDARY_ONLY = 100141
GLU_TESS_TOLERANCE = 100142
GLU_TESS_WINDING_ODD = 100130
GLU_TESS_WINDING_NONZERO = 100131
GLU_TESS_WINDING_POSITIVE = 100132
GLU_TESS_WINDING_NEGATIVE = 100133
GLU_TESS_WINDING_ABS_GEQ_TWO = 100134
GLU_TESS_MISSING_BEGIN_POLYGON = 100151
GLU_TESS_MISSING_BEGIN_CONTOUR = 100152
GLU_TESS_MISSING_END_POLYGON = 100153
GLU_TESS_MISSING_END_CONTOUR = 100154
GLU_TESS_COORD_TOO_LARGE = 100155
GLU_TESS_NEED_COMBINE_CALLBACK = 100156
GLU_TESS_MAX_COORD = 1.0e150
GLU_CW = 100120
GLU_CCW = 100121
GLU_INTERIOR = 100122
GLU_EXTERIOR = 100123
GLU_UNKNOWN = 100124

_ERROR_STRINGS.update({
    GLU_TESS_MISSING_BEGIN_POLYGON: b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    GLU_TESS_MISSING_BEGIN_CONTOUR: b"gluTessBeginContour() must precede a gluTessEndContour()",
    GLU_TESS_MISSING_END_POLYGON: b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    GLU_TESS_MISSING_END_CONTOUR: b"gluTessEndContour() must follow a gluTessBeginContour()",
    GLU_TESS_COORD_TOO_LARGE: b"a coordinate is too large",
    GLU_TESS_NEED_COMBINE_CALLBACK: b"need combine callback",
})

_NULL = object()   # a NULL polygon-data pointer (gluBeginPolygon, a missing BeginPolygon)
# which -> wrapped the PyOpenGL way (tess.py WRAPPER_METHODS): a None callback is then a
# wrapper that fails when called, not a NULL pointer
_TESS_WRAPPED = {GLU_TESS_BEGIN_DATA, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_VERTEX,
                 GLU_TESS_VERTEX_DATA, GLU_TESS_END_DATA, GLU_TESS_COMBINE,
                 GLU_TESS_COMBINE_DATA, GLU_TESS_ERROR_DATA}
_TESS_WHICH = _TESS_WRAPPED | {GLU_TESS_BEGIN, GLU_TESS_EDGE_FLAG, GLU_TESS_END,
                               GLU_TESS_ERROR}


def _ignored(fn, exc: BaseException) -> None:
    """An exception in a callback: reported and ignored, as ctypes does for PyOpenGL."""
    import sys
    import traceback

    print(f"Exception ignored on calling ctypes callback function: {fn!r}", file=sys.stderr)
    traceback.print_exception(type(exc), exc, exc.__traceback__, file=sys.stderr)


def _guard(fn):
    def call(*args):
        try:
            fn(*args)
        except Exception as exc:  # noqa: BLE001 - ctypes callbacks swallow everything
            _ignored(fn, exc)

    return call


class GLUtesselator:
    """gluNewTess's object: libGLU's tessellator with PyOpenGL's callback conventions.

    Vertex data are the Python objects given to gluTessVertex (None if none); the
    combine callback is ``combine(coords, vertex_data, weight[, polygon_data])`` with
    coords a float64 array (3,), vertex_data a list of 4 objects (None for unused
    slots), weight a float32 array (4,), and returns the new vertex's data. An
    exception in a callback is printed and ignored, as ctypes does under PyOpenGL.
    """

    def __init__(self) -> None:
        from phong.gl import _tess

        self._t = _tess.Tessellator()
        self._callbacks: dict[int, Callable | None] = {}
        self._polygon_data: object = _NULL
        self.vertexCache: list = []
        self._refresh()

    def _data(self):
        return None if self._polygon_data is _NULL else self._polygon_data

    def _pick(self, plain: int, with_data: int):
        """The _DATA variant wins when set (tess.h CALL_*_OR_*_DATA)."""
        if with_data in self._callbacks:
            return self._callbacks[with_data], True
        if plain in self._callbacks:
            return self._callbacks[plain], False
        return None, False

    def _refresh(self) -> None:
        t = self._t
        fn, data = self._pick(GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA)
        t.cb_begin = None if fn is None else (
            _guard(lambda ty, f=fn: f(ty, self._data())) if data else _guard(fn))
        fn, data = self._pick(GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA)
        t.cb_edge_flag = None if fn is None else (
            _guard(lambda fl, f=fn: f(fl, self._data())) if data else _guard(fn))
        fn, data = self._pick(GLU_TESS_END, GLU_TESS_END_DATA)
        t.cb_end = None if fn is None else (
            _guard(lambda f=fn: f(self._data())) if data else _guard(fn))
        fn, data = self._pick(GLU_TESS_ERROR, GLU_TESS_ERROR_DATA)
        t.cb_error = None if fn is None else (
            _guard(lambda c, f=fn: f(c, self._data())) if data else _guard(fn))
        fn, data = self._pick(GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA)
        if fn is None:
            t.cb_vertex = None
        elif data:
            def vertex(v, f=fn):
                # PyOpenGL's vertexWrapper: a NULL polygon pointer drops the argument
                if self._polygon_data is _NULL:
                    f(v)
                else:
                    f(v, self._polygon_data)
            t.cb_vertex = _guard(vertex)
        else:
            t.cb_vertex = _guard(fn)
        fn, data = self._pick(GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA)
        if fn is None:
            t.cb_combine = None
        else:
            def combine(coords, vertex_data, weights, f=fn, data=data):
                args = (np.array(coords, np.float64), list(vertex_data),
                        np.array(weights, np.float32))
                if data:
                    args += (self._data(),)
                try:
                    return True, f(*args)
                except Exception as exc:  # noqa: BLE001 - as ctypes: no outData
                    _ignored(f, exc)
                    return False, None
            t.cb_combine = combine

    def addCallback(self, which, function):
        which = int(which)
        if which not in _TESS_WHICH:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        if function is not None and not callable(function):
            raise TypeError(f"Require a callable callback, got:  {function}")
        if function is None and which not in _TESS_WRAPPED:
            self._callbacks.pop(which, None)    # a NULL function pointer: the default
        else:
            self._callbacks[which] = function   # None here fails when called (wrapped)
        self._refresh()
        return function

    def __repr__(self) -> str:
        return "<GLUtesselator (phong.gl.GLU)>"


GLUtesselatorObj = GLUtesselator
GLUtriangulatorObj = GLUtesselator


def _tess_of(tess) -> GLUtesselator:
    if not isinstance(tess, GLUtesselator):
        raise TypeError(f"tess must be a GLUtesselator from gluNewTess(), got {tess!r}")
    return tess


def gluNewTess() -> GLUtesselator:
    return GLUtesselator()


def gluDeleteTess(tess) -> None:
    """Ends an open polygon the way libGLU does (its errors included)."""
    _tess_of(tess)._t.delete()


def gluTessCallback(tess, which, function):
    """Set (or with None reset) one GLU_TESS_* callback, PyOpenGL's way."""
    return _tess_of(tess).addCallback(which, function)


def gluTessProperty(tess, which, value) -> None:
    _tess_of(tess)._t.set_property(int(which), float(value))


def gluGetTessProperty(tess, which, data=None) -> float:
    """The property's value as a float (PyOpenGL returns it when data is None)."""
    value = _tess_of(tess)._t.get_property(int(which))
    if data is not None:
        np.asarray(data).reshape(-1)[:1] = value
        return None
    return value


def gluTessNormal(tess, valueX, valueY, valueZ) -> None:
    _tess_of(tess)._t.normal = [float(valueX), float(valueY), float(valueZ)]


def gluTessBeginPolygon(tess, data) -> None:
    t = _tess_of(tess)
    t._t.begin_polygon()
    t._polygon_data = data


def gluTessBeginContour(tess) -> None:
    _tess_of(tess)._t.begin_contour()


def gluTessVertex(tess, location, data=None) -> None:
    """Add a vertex: location is 3 numbers (ValueError otherwise, as PyOpenGL)."""
    t = _tess_of(tess)
    loc = np.asarray(location, dtype=np.float64)
    if loc.size != 3:
        raise ValueError(f"Require 3 doubles for array location, got: {location}")
    t.vertexCache.append(loc)
    t._t.vertex(tuple(float(x) for x in loc.reshape(-1)), data)


def gluTessEndContour(tess) -> None:
    _tess_of(tess)._t.end_contour()


def gluTessEndPolygon(tess) -> None:
    """Tessellate: the callbacks receive the primitives, as libGLU emits them."""
    t = _tess_of(tess)
    if t._t.state == 0:
        t._polygon_data = _NULL   # GotoState's gluTessBeginPolygon(tess, NULL)
    try:
        t._t.end_polygon()
    finally:
        t._polygon_data = _NULL


def gluBeginPolygon(tess) -> None:
    """The GLU 1.1 interface: gluTessBeginPolygon(tess, NULL) + gluTessBeginContour."""
    t = _tess_of(tess)
    t._t.begin_polygon()
    t._polygon_data = _NULL
    t._t.begin_contour()


def gluNextContour(tess, type) -> None:  # noqa: A002 - GLU's parameter name
    t = _tess_of(tess)
    t._t.end_contour()
    t._t.begin_contour()


def gluEndPolygon(tess) -> None:
    t = _tess_of(tess)
    t._t.end_contour()
    gluTessEndPolygon(t)


# --- NURBS (libnurbs; what is exact and what is approximated: _nurbs.py) ----------------

GLU_AUTO_LOAD_MATRIX = 100200
GLU_CULLING = 100201
GLU_PARAMETRIC_TOLERANCE = 100202
GLU_SAMPLING_TOLERANCE = 100203
GLU_DISPLAY_MODE = 100204
GLU_SAMPLING_METHOD = 100205
GLU_U_STEP = 100206
GLU_V_STEP = 100207
GLU_NURBS_MODE = 100160
GLU_NURBS_TESSELLATOR = 100161
GLU_NURBS_RENDERER = 100162
GLU_PATH_LENGTH = 100215
GLU_PARAMETRIC_ERROR = 100216
GLU_DOMAIN_DISTANCE = 100217
GLU_OBJECT_PARAMETRIC_ERROR = 100208
GLU_OBJECT_PATH_LENGTH = 100209
GLU_OUTLINE_POLYGON = 100240
GLU_OUTLINE_PATCH = 100241
GLU_MAP1_TRIM_2 = 100210
GLU_MAP1_TRIM_3 = 100211
GLU_NURBS_ERROR = 100103
GLU_NURBS_BEGIN = 100164
GLU_NURBS_VERTEX = 100165
GLU_NURBS_NORMAL = 100166
GLU_NURBS_COLOR = 100167
GLU_NURBS_TEXTURE_COORD = 100168
GLU_NURBS_END = 100169
GLU_NURBS_BEGIN_DATA = 100170
GLU_NURBS_VERTEX_DATA = 100171
GLU_NURBS_NORMAL_DATA = 100172
GLU_NURBS_COLOR_DATA = 100173
GLU_NURBS_TEXTURE_COORD_DATA = 100174
GLU_NURBS_END_DATA = 100175

_NURBS_ERRORS = (
    "spline order un-supported", "too few knots", "valid knot range is empty",
    "decreasing knot sequence knot", "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()", "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data", "can't draw piecewise linear trimming curves",
    "missing or extra domain data", "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()", "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve", "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()", "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve", "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice",
    "piecewise linear trimming curve and nurbs curve mixed",
    "improper usage of trim data type", "nurbs curve referenced twice",
    "nurbs curve and piecewise linear trimming curve mixed",
    "nurbs surface referenced twice", "invalid property",
    "gluEndSurface() must follow gluBeginSurface()", "intersecting or misoriented trim curves",
    "intersecting trim curves", "UNUSED", "unconnected trim curves", "unknown knot error",
    "negative vertex count encountered", "negative byte-stride encounteed",
    "unknown type descriptor", "null control point reference",
    "duplicate point on piecewise linear trimming curve",
)
_ERROR_STRINGS.update({100251 + i: t.encode() for i, t in enumerate(_NURBS_ERRORS)})
_NURBS_CALLBACKS = {GLU_NURBS_BEGIN, GLU_NURBS_VERTEX, GLU_NURBS_NORMAL, GLU_NURBS_COLOR,
                    GLU_NURBS_TEXTURE_COORD, GLU_NURBS_END, GLU_NURBS_BEGIN_DATA,
                    GLU_NURBS_VERTEX_DATA, GLU_NURBS_NORMAL_DATA, GLU_NURBS_COLOR_DATA,
                    GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_END_DATA, GLU_NURBS_ERROR}


class GLUnurbs:
    """gluNewNurbsRenderer's object (PyOpenGL's GLUnurbs): one libnurbs renderer."""

    def __init__(self) -> None:
        from phong.gl import _nurbs, _nurbs_trim  # noqa: F401 - installs itself as _nurbs.TRIM

        self._r = _nurbs.Renderer()
        self.callbacks: dict[int, Callable] = {}
        self.user_data = None

    def addCallback(self, which, function):
        which = int(which)
        if which not in _NURBS_CALLBACKS:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        if function is not None and not callable(function):
            raise TypeError("argument must be callable or integer function address")
        if function is None and which in (GLU_NURBS_BEGIN, GLU_NURBS_END, GLU_NURBS_ERROR):
            self.callbacks.pop(which, None)   # a NULL function pointer (not wrapped)
        else:
            self.callbacks[which] = function
        if which == GLU_NURBS_ERROR:
            self._r.error_callback = None if function is None else _guard(function)
        self._refresh()
        return function

    def _refresh(self) -> None:
        """GLU_NURBS_TESSELLATOR's callbacks with PyOpenGL's wrappers (glunurbs.py): the
        _DATA variant wins (glsurfeval.cc); vertex / normal / colour arrive as float32
        arrays of 3, 3, 4; the texture coordinate as a raw ctypes pointer."""
        import ctypes

        cb, out = self.callbacks, {}

        def vec(n):
            return lambda p: np.array(p[:n], np.float32)

        def ptr(p):
            arr = (ctypes.c_float * len(p))(*[float(x) for x in p])
            return ctypes.cast(arr, ctypes.POINTER(ctypes.c_float))

        for name, plain, data, conv in (
                ("begin", GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA, int),
                ("vertex", GLU_NURBS_VERTEX, GLU_NURBS_VERTEX_DATA, vec(3)),
                ("normal", GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA, vec(3)),
                ("color", GLU_NURBS_COLOR, GLU_NURBS_COLOR_DATA, vec(4)),
                ("texcoord", GLU_NURBS_TEXTURE_COORD, GLU_NURBS_TEXTURE_COORD_DATA, ptr),
                ("end", GLU_NURBS_END, GLU_NURBS_END_DATA, None)):
            if data in cb:
                fn = cb[data]
                out[name] = _guard(
                    (lambda f=fn: f(self.user_data)) if conv is None
                    else (lambda x, f=fn, c=conv: f(c(x), self.user_data)))
            elif plain in cb:
                fn = cb[plain]
                out[name] = _guard(fn if conv is None else (lambda x, f=fn, c=conv: f(c(x))))
        self._r.tess_callbacks = out

    def __repr__(self) -> str:
        return "<GLUnurbs (phong.gl.GLU)>"


GLUnurbsObj = GLUnurbs


def _nurb(nurb) -> GLUnurbs:
    if not isinstance(nurb, GLUnurbs):
        raise TypeError(f"nurb must be a GLUnurbs from gluNewNurbsRenderer(), got {nurb!r}")
    return nurb


def _glu_error(message: str):
    from phong.gl._errors import GLUError

    return GLUError(message)


def gluNewNurbsRenderer() -> GLUnurbs:
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb) -> None:
    """Ends an open trim with libGLU's error; an open surface is discarded, not drawn."""
    r = _nurb(nurb)._r
    if r.in_trim:
        r.nurbs_error(12)
        r.end_trim()
    r.in_surface = 0
    r.surfaces = []


def gluNurbsCallback(nurb, which, CallBackFunc):
    """Set a GLU_NURBS_* callback (GLU_NURBS_BEGIN ... are called in GLU_NURBS_TESSELLATOR
    mode, for surfaces)."""
    return _nurb(nurb).addCallback(which, CallBackFunc)


def gluNurbsCallbackData(nurb, userData) -> None:
    _nurb(nurb).user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


def gluNurbsProperty(nurb, property, value) -> None:  # noqa: A002 - GLU's name
    _nurb(nurb)._r.set_property(int(property), float(value))


def gluGetNurbsProperty(nurb, property, value=None):  # noqa: A002 - GLU's name
    """The property's value as a float (PyOpenGL returns it when value is None)."""
    got = _nurb(nurb)._r.get_property(int(property))
    if got is None:
        return 0.0 if value is None else None
    if value is not None:
        np.asarray(value).reshape(-1)[:1] = got
        return None
    return got


def gluLoadSamplingMatrices(nurb, model, perspective, view) -> None:
    _nurb(nurb)._r.load_sampling_matrices(model, perspective, view)


def gluBeginSurface(nurb) -> None:
    _nurb(nurb)._r.begin_surface(_GL())


def gluEndSurface(nurb) -> None:
    """Draw the surface (glMap2f / glMapGrid2d / glEvalMesh2 per Bézier patch)."""
    _nurb(nurb)._r.end_surface(_GL())


def gluBeginCurve(nurb) -> None:
    _nurb(nurb)._r.begin_curve(_GL())


def gluEndCurve(nurb) -> None:
    _nurb(nurb)._r.end_curve(_GL())


def gluBeginTrim(nurb) -> None:
    _nurb(nurb)._r.begin_trim(_GL())


def gluEndTrim(nurb) -> None:
    _nurb(nurb)._r.end_trim()


def _checks(order: int, count: int, knots, name: str) -> None:
    """PyOpenGL's checkOrder / checkKnots (under ERROR_CHECKING)."""
    import phong.gl

    if not phong.gl.ERROR_CHECKING:
        return
    if order < 1:
        raise _glu_error(f"{name} should be 1 or more, is {order}")
    if order > 8:
        raise _glu_error(f"{name} should be 8 or less, is {order}")
    if count < 2 * order:
        raise _glu_error(f"Knotcount must be at least 2x {name} is {count} should be at "
                         f"least {2 * order}")
    for a, b in zip(knots[:-1], knots[1:], strict=True):
        if b < a:
            raise _glu_error(f"knots of {name} has decreasing knot {b} after {a}")


def gluNurbsSurface(nurb, sKnots, tKnots, control, type) -> None:  # noqa: A002
    """PyOpenGL's form: control is (s count, t count, coords); orders from the knots."""
    r = _nurb(nurb)._r
    sk = np.asarray(sKnots, np.float64).reshape(-1).astype(np.float32)
    tk = np.asarray(tKnots, np.float64).reshape(-1).astype(np.float32)
    ctl = np.asarray(control, np.float64).astype(np.float32)
    if ctl.ndim != 3:
        raise _glu_error("Need a 3-dimensional control array")
    length, width, step = ctl.shape
    sorder, torder = sk.size - length, tk.size - width
    _checks(sorder, sk.size, list(sk), "sOrder of NURBS surface")
    _checks(torder, tk.size, list(tk), "tOrder of NURBS surface")
    r.surface(_GL(), list(sk), list(tk), width * step, step, ctl.reshape(-1), sorder, torder,
              int(type))


def gluNurbsCurve(nurb, knots, control, type) -> None:  # noqa: A002
    """PyOpenGL's form: control is (count, coords); the order from the knots."""
    r = _nurb(nurb)._r
    k = np.asarray(knots, np.float64).reshape(-1).astype(np.float32)
    ctl = np.asarray(control, np.float64).astype(np.float32)
    if ctl.ndim != 2:
        raise _glu_error("Need a 2-dimensional control array")
    length, step = ctl.shape
    order = k.size - length
    _checks(order, k.size, list(k), "order of NURBS curve")
    r.curve(_GL(), list(k), step, ctl.reshape(-1), order, int(type))


def gluPwlCurve(nurb, data, type) -> None:  # noqa: A002
    """A piecewise-linear trim curve (PyOpenGL accepts GLU_MAP1_TRIM_2 only)."""
    r = _nurb(nurb)._r
    a = np.asarray(data, np.float64).reshape(-1)
    if int(type) != GLU_MAP1_TRIM_2:
        # PyOpenGL 4.0 tests GLU_MAP_TRIM_3, a name it does not have
        raise AttributeError("module 'OpenGL.raw.GLU' has no attribute 'GLU_MAP_TRIM_3'")
    r.pwl_curve(_GL(), a.size // 2, 2, int(type), a)


# Every other GLU name PyOpenGL exports: NullFunctions that raise NullFunctionError
# when called (tessellator, NURBS, mipmaps, ...), and GLU's constants.
from phong.gl import _missing  # noqa: E402

__all__ = sorted(set(__all__) | {n for n in globals() if n.startswith("GLU_")}
                 | set(_missing.install(globals(), "GLU")))
