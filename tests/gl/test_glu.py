"""phong.gl.GLU: Mesa libGLU 9.0's matrices and quadrics.

Reference values were captured from Debian 12's libGLU 9.0.2 on Mesa (an
LD_PRELOAD shim logged every glBegin / glNormal3f / glTexCoord2f / glVertex3f /
glEnd and glMultMatrix / glTranslate call it made). Quadric fingerprints: sha256
over the call stream (name, then the float32 arguments; the mode as int64 for
glBegin). libGLU reads uninitialised memory for GLU_FLAT normals with the
GLU_POINT and GLU_SILHOUETTE styles; those combinations have no reference.
"""

import hashlib
import math

import numpy as np
import pytest

from phong.gl import GLU
from phong.gl.GL import (
    GL_MODELVIEW,
    GL_MODELVIEW_MATRIX,
    GL_PROJECTION,
    GL_PROJECTION_MATRIX,
    glGetDoublev,
    glLoadIdentity,
    glMatrixMode,
    glViewport,
)

GL_TRIANGLE_FAN, GL_QUAD_STRIP, GL_LINE_STRIP, GL_POINTS = 6, 8, 3, 0
S, F, N = GLU.GLU_SMOOTH, GLU.GLU_FLAT, GLU.GLU_NONE
OUT, IN = GLU.GLU_OUTSIDE, GLU.GLU_INSIDE
FILL, LINE, POINT, SIL = GLU.GLU_FILL, GLU.GLU_LINE, GLU.GLU_POINT, GLU.GLU_SILHOUETTE

LIBGLU = [
    ("gluSphere", S, OUT, FILL, 0, (1.0, 8, 5), "3bf47359b9ce3899"),
    ("gluSphere", F, OUT, FILL, 0, (0.75, 5, 7), "9a9805216d0af3aa"),
    ("gluSphere", S, IN, FILL, 1, (1.0, 8, 5), "de458a11c562189c"),
    ("gluSphere", S, OUT, LINE, 0, (1.0, 8, 5), "a8af8630fffe39ef"),
    ("gluCylinder", S, OUT, FILL, 0, (1.0, 0.3, 2.0, 7, 3), "20904be50b2f944b"),
    ("gluCylinder", F, IN, FILL, 1, (1.0, 0.3, 2.0, 7, 3), "f24e8bc2c9a55858"),
    ("gluCylinder", N, OUT, SIL, 0, (1.0, 0.3, 2.0, 7, 3), "420402cd2bc5fe89"),
    ("gluDisk", S, OUT, FILL, 0, (0.0, 1.5, 9, 3), "50f40bdba6af64e1"),
    ("gluDisk", S, IN, FILL, 1, (0.5, 1.5, 6, 2), "495deb247fd3365d"),
    ("gluPartialDisk", F, OUT, LINE, 1, (0.25, 1.0, 7, 2, 30.0, -100.0), "df348c612102d665"),
]


def quadric(normals=S, orientation=OUT, style=FILL, texture=False):
    q = GLU.gluNewQuadric()
    GLU.gluQuadricNormals(q, normals)
    GLU.gluQuadricOrientation(q, orientation)
    GLU.gluQuadricDrawStyle(q, style)
    GLU.gluQuadricTexture(q, texture)
    return q


def record(fn, q, *args):
    rec = GLU.Recorder()
    getattr(GLU, fn)(q, *args, _out=rec)
    return rec.calls


def fingerprint(calls):
    m = hashlib.sha256()
    for c in calls:
        m.update(c[0].encode())
        m.update(np.asarray(c[1:], np.float64)
                 .astype(np.float32 if c[0] != "begin" else np.int64).tobytes())
    return m.hexdigest()[:16]


@pytest.mark.parametrize("fn,normals,orient,style,tex,args,expected", LIBGLU,
                         ids=[f"{c[0]}-{i}" for i, c in enumerate(LIBGLU)])
def test_quadrics_bit_identical_to_libglu(fn, normals, orient, style, tex, args, expected):
    assert fingerprint(record(fn, quadric(normals, orient, style, tex), *args)) == expected


def primitives(calls):
    """[(mode, [(normal, vertex), ...]), ...] with the normal current at each vertex."""
    out, normal = [], None
    for c in calls:
        if c[0] == "begin":
            out.append((c[1], []))
        elif c[0] == "normal":
            normal = np.array(c[1:], np.float64)
        elif c[0] == "vertex":
            out[-1][1].append((normal, np.array(c[1:], np.float64)))
    return out


def test_sphere_structure_and_normals():
    slices, stacks, r = 12, 8, 2.0
    prims = primitives(record("gluSphere", quadric(), r, slices, stacks))
    modes = [m for m, _ in prims]
    # two polar fans, then stacks-2 quad strips (no texture coordinates)
    assert modes == [GL_TRIANGLE_FAN] * 2 + [GL_QUAD_STRIP] * (stacks - 2)
    assert [len(v) for _, v in prims] == [slices + 2] * 2 + [2 * (slices + 1)] * (stacks - 2)
    for _, verts in prims[2:]:
        for n, v in verts:
            np.testing.assert_allclose(np.linalg.norm(n), 1.0, atol=1e-6)
            np.testing.assert_allclose(v / r, n, atol=1e-6)  # smooth normal = position / r
    # GLU's angle 0 is +y, increasing toward +x
    _, fan = prims[0]
    assert fan[0][1].tolist() == [0.0, 0.0, r]
    np.testing.assert_allclose(fan[-1][1][:2], [0.0, r * math.sin(math.pi / stacks)], atol=1e-6)
    # inside orientation: normals reversed
    inside = primitives(record("gluSphere", quadric(orientation=IN), r, slices, stacks))
    for (_, a), (_, b) in zip(prims[2:], inside[2:], strict=True):
        np.testing.assert_allclose(sorted(-n[2] for n, _ in a), sorted(n[2] for n, _ in b),
                                   atol=1e-6)


def test_cylinder_and_disk_structure():
    prims = primitives(record("gluCylinder", quadric(), 1.0, 0.5, 2.0, 10, 4))
    assert [m for m, _ in prims] == [GL_QUAD_STRIP] * 4
    for _, verts in prims:
        assert len(verts) == 2 * 11
        for n, _v in verts:  # cone side normal: (xy * height/len, delta/len)
            np.testing.assert_allclose(n[2], 0.5 / math.hypot(0.5, 2.0), rtol=1e-6)
            np.testing.assert_allclose(np.linalg.norm(n), 1.0, atol=1e-6)
    z = sorted({v[2] for _, verts in prims for _, v in verts})
    np.testing.assert_allclose(z, [0.0, 0.5, 1.0, 1.5, 2.0], atol=1e-7)

    calls = record("gluDisk", quadric(), 0.0, 1.0, 16, 3)
    assert calls[0] == ("normal", 0.0, 0.0, 1.0)  # one normal for the whole disk
    prims = primitives(calls)
    assert [m for m, _ in prims] == [GL_TRIANGLE_FAN, GL_QUAD_STRIP, GL_QUAD_STRIP]
    assert all(v[2] == 0 for _, verts in prims for _, v in verts)
    calls = record("gluDisk", quadric(normals=N), 0.5, 1.0, 16, 3)
    assert not any(c[0] == "normal" for c in calls)


def test_flat_normals_are_face_centred():
    prims = primitives(record("gluCylinder", quadric(normals=F), 1.0, 1.0, 1.0, 8, 1))
    (_, verts), = prims
    # the normal current for the pair at slice i is at angle 2 pi (i - 0.5) / slices
    n = verts[2][0]  # slice 1
    a = 2 * math.pi * 0.5 / 8
    np.testing.assert_allclose(n, [math.sin(a), math.cos(a), 0.0], atol=1e-6)


def test_quadric_errors_call_the_callback():
    errors = []
    q = GLU.gluNewQuadric()
    GLU.gluQuadricCallback(q, GLU.GLU_ERROR, errors.append)
    GLU.gluQuadricNormals(q, 12345)
    GLU.gluQuadricDrawStyle(q, 12345)
    assert q.normals == S and q.draw_style == FILL  # unchanged
    assert record("gluSphere", q, 1.0, 1, 5) == []
    assert record("gluCylinder", q, -1.0, 1.0, 1.0, 8, 1) == []
    assert record("gluDisk", q, 1.0, 0.5, 8, 1) == []  # inner > outer
    assert errors == [GLU.GLU_INVALID_ENUM] * 2 + [GLU.GLU_INVALID_VALUE] * 3


def test_error_and_version_strings():
    assert GLU.gluErrorString(0x0500) == b"invalid enumerant"
    assert GLU.gluErrorString(0x0503) == b"stack overflow"
    assert GLU.gluErrorString(GLU.GLU_INVALID_VALUE) == b"invalid value"
    assert GLU.gluGetString(GLU.GLU_VERSION) == b"1.3"


# --- matrices ---------------------------------------------------------------------------


class FakeGL:
    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        def call(*args):
            flat = np.asarray(args[0] if len(args) == 1 else args, np.float64).ravel()
            self.calls.append((name, flat.tolist()))
        return call


@pytest.fixture
def fake_gl(monkeypatch):
    gl = FakeGL()
    monkeypatch.setattr(GLU, "_GL", lambda: gl)
    return gl


def hexes(*xs):
    return [float.fromhex(x) for x in xs]


def test_lookat_calls_match_libglu(fake_gl):
    GLU.gluLookAt(3.1, 2.2, -4.7, 0.3, -0.2, 0.9, 0.1, 1.0, 0.2)
    mf = hexes("-0x1.d13866p-1", "0x1.75efp-9", "0x1.ab9b66p-2", "0", "0x1.56cb3ep-3",
               "0x1.d655e4p-1", "0x1.6e8534p-2", "0", "-0x1.87c3b2p-2", "0x1.949afcp-2",
               "-0x1.ab9b66p-1", "0", "0", "0", "0", "0x1p+0")
    assert fake_gl.calls == [("glMultMatrixf", mf), ("glTranslated", [-3.1, -2.2, 4.7])]


def test_perspective_call_matches_libglu(fake_gl):
    GLU.gluPerspective(45.0, 1.3333, 0.1, 100.0)
    md = [0.0] * 16
    md[0], md[5] = float.fromhex("0x1.cf8a6444faee5p+0"), float.fromhex("0x1.3504f333f9de6p+1")
    md[10], md[11] = float.fromhex("-0x1.0083340520083p+0"), -1.0
    md[14] = float.fromhex("-0x1.9a02900419a02p-3")
    assert fake_gl.calls == [("glMultMatrixd", md)]


def test_ortho2d_and_pick_matrix(fake_gl):
    GLU.gluOrtho2D(0, 256, 0, 128)
    GLU.gluPickMatrix(100, 120, 5, 5, [0, 0, 256, 256])
    assert fake_gl.calls[0] == ("glOrtho", [0.0, 256.0, 0.0, 128.0, -1.0, 1.0])
    f32 = [float(np.float32(v)) for v in ((256 - 200) / 5, (256 - 240) / 5, 256 / 5)]
    assert fake_gl.calls[1] == ("glTranslatef", [f32[0], f32[1], 0.0])  # glTranslatef: floats
    assert fake_gl.calls[2] == ("glScalef", [f32[2], f32[2], 1.0])


def gl_matrix(pname):
    return np.asarray(glGetDoublev(pname), np.float64).reshape(4, 4).T  # math convention


@pytest.mark.parametrize("fovy,aspect,near,far", [(45, 1.0, 0.1, 100), (60, 2.0, 1, 20),
                                                  (30, 0.5, 2, 3)])
def test_perspective_matrix(fovy, aspect, near, far):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    GLU.gluPerspective(fovy, aspect, near, far)
    f = 1 / math.tan(math.radians(fovy) / 2)
    expected = np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                         [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
                         [0, 0, -1, 0]])
    np.testing.assert_allclose(gl_matrix(GL_PROJECTION_MATRIX), expected, rtol=1e-6, atol=1e-6)


def test_lookat_matrix():
    eye, center, up = np.array([1.0, 2.0, 5.0]), np.array([0.5, -0.5, 0.0]), np.array([0, 1.0, 0])
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    GLU.gluLookAt(*eye, *center, *up)
    f = (center - eye) / np.linalg.norm(center - eye)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    rot = np.eye(4)
    rot[0, :3], rot[1, :3], rot[2, :3] = s, u, -f
    trans = np.eye(4)
    trans[:3, 3] = -eye
    m = gl_matrix(GL_MODELVIEW_MATRIX)
    np.testing.assert_allclose(m, rot @ trans, atol=1e-6)
    # the eye maps to the origin, the centre onto -z
    np.testing.assert_allclose((m @ np.append(eye, 1))[:3], 0, atol=1e-6)
    c = m @ np.append(center, 1)
    np.testing.assert_allclose(c[:2], 0, atol=1e-6)
    assert c[2] < 0


def test_project_unproject_round_trip():
    glViewport(0, 0, 32, 32)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    GLU.gluPerspective(40, 1.0, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    GLU.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    wx, wy, wz = GLU.gluProject(0.0, 0.0, 0.0)
    assert (wx, wy) == pytest.approx((16.0, 16.0))
    assert 0 < wz < 1
    x, y, z = GLU.gluUnProject(20.0, 10.0, 0.5)
    assert GLU.gluProject(x, y, z) == pytest.approx((20.0, 10.0, 0.5), abs=1e-6)
