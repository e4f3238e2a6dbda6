"""Evaluators against Mesa llvmpipe at full precision (docs/GL-SEMANTICS.md §28): random
maps of orders 1..8, 1-D and 2-D, every kind of map Mesa evaluates, drawn by glEvalMesh*,
glEvalPoint* and glEvalCoord* under glRenderMode(GL_FEEDBACK); every window coordinate,
colour and texture coordinate of the records equal to Mesa's, the normals too (read back
through GL_NORMAL_MAP texture generation), and lit images at the conformance target."""

import warnings

import numpy as np
import pytest
from feedback_ref import records, run_on_both

from phong.gl import GL as PG
from phong.gl import Context
from phong.gl._missing import NoEffectWarning

W = 64
SIZES = {"VERTEX_3": 3, "VERTEX_4": 4, "COLOR_4": 4, "NORMAL": 3, "INDEX": 1,
         "TEXTURE_COORD_1": 1, "TEXTURE_COORD_2": 2, "TEXTURE_COORD_3": 3,
         "TEXTURE_COORD_4": 4}



def _maps(GL, rng, two: bool, kinds, auto: bool, dom):
    """Random maps of each kind: orders 1..8 (2..8 for a vertex map under
    GL_AUTO_NORMAL: Mesa's de Casteljau reads scratch memory for order 1, §28)."""
    pre = "GL_MAP2_" if two else "GL_MAP1_"
    for kind in kinds:
        k = SIZES[kind]
        lo = 2 if auto and kind.startswith("VERTEX") else 1
        shape = (int(rng.integers(lo, 9)),) + ((int(rng.integers(lo, 9)),) if two else ())
        pts = rng.uniform(-2, 2, shape + (k,)).astype(np.float32)
        if kind == "VERTEX_4":
            pts[..., 3] = rng.uniform(0.5, 2, shape)
        if kind == "COLOR_4":
            pts = rng.uniform(0, 1, pts.shape).astype(np.float32)
        a, c = (float(np.float32(x)) for x in rng.uniform(-0.05, 0.05, 2) + dom)
        if two:
            GL.glMap2f(getattr(GL, pre + kind), a, a + 1.3, c, c + 0.7, pts)
        else:
            GL.glMap1f(getattr(GL, pre + kind), a, a + 1.3, pts)
        with warnings.catch_warnings():   # GL_MAP*_INDEX: no colour-index mode (warns)
            warnings.simplefilter("ignore", NoEffectWarning)
            GL.glEnable(getattr(GL, pre + kind))


def _scene(seed: int, two: bool, kinds, auto=False, normals=False, listed=False,
           fbtype="GL_4D_COLOR_TEXTURE"):
    """draw(GL) -> the feedback records [(token, (n, 12) float32)] of one random program.
    ``normals``: unit 0 textured with GL_NORMAL_MAP generation under an identity modelview,
    so each record's texture coordinates are the vertex's normal."""
    # a rational map stays inside its domain (convex hull: nothing clipped); the others
    # are also evaluated a little outside it
    ext = 0.0 if "VERTEX_4" in kinds else 0.1

    def draw(GL):
        rng = np.random.default_rng(seed)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(-30, 30, -30, 30, -30, 30)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        if normals:
            GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA,
                            GL.GL_UNSIGNED_BYTE, bytes([255] * 4))
            GL.glEnable(GL.GL_TEXTURE_2D)
            for c in (GL.GL_S, GL.GL_T, GL.GL_R):
                GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, GL.GL_NORMAL_MAP)
            for c in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R):
                GL.glEnable(c)
        else:
            GL.glRotatef(35.0, 1.0, 1.0, 1.0)
        if auto:
            GL.glEnable(GL.GL_AUTO_NORMAL)
        dom = rng.uniform(-1, 1, 2)
        _maps(GL, rng, two, kinds, auto, dom)
        GL.glFeedbackBuffer(200000, getattr(GL, fbtype))
        GL.glRenderMode(GL.GL_FEEDBACK)
        if listed:
            GL.glNewList(5, GL.GL_COMPILE)
        if two:
            nu, nv = 7, 5
            GL.glMapGrid2f(nu, dom[0] - ext, dom[0] + 1.3 + ext, nv, dom[1] - ext / 2,
                           dom[1] + 0.7 + ext / 2)
            GL.glEvalMesh2(GL.GL_FILL, 0, nu, 0, nv)
            GL.glEvalMesh2(GL.GL_LINE, 1, nu - 1, 2, nv)
            GL.glEvalMesh2(GL.GL_POINT, 1, nu, 1, nv)
            GL.glBegin(GL.GL_TRIANGLE_STRIP)
            for u, v in (rng.uniform(-ext, 1 + ext, (40, 2)) * [1.3, 0.7] + dom):
                GL.glEvalCoord2f(float(np.float32(u)), float(np.float32(v)))
            for i in range(nu + 1):
                GL.glEvalPoint2(i, i % (nv + 1))
            GL.glEnd()
        else:
            GL.glMapGrid1f(11, dom[0] - ext, dom[0] + 1.3 + ext)
            GL.glEvalMesh1(GL.GL_LINE, 0, 11)
            GL.glEvalMesh1(GL.GL_POINT, 2, 9)
            GL.glBegin(GL.GL_POINTS)
            for u in rng.uniform(-ext, 1 + ext, 40) * 1.3 + dom[0]:
                GL.glEvalCoord1d(float(u))
            for i in range(12):
                GL.glEvalPoint1(i)
            GL.glEnd()
        if listed:
            GL.glEndList()
            GL.glCallList(5)
        return records(GL)

    return draw



def _assert_records_equal(ours, theirs):
    assert [(t, len(v)) for t, v in ours] == [(t, len(v)) for t, v in theirs]
    a = np.concatenate([v for _, v in ours])
    b = np.concatenate([v for _, v in theirs])
    assert len(b) > 60
    # nothing clipped: every record is an evaluated vertex
    assert (b[:, 0] > 0).all() and (b[:, 0] < W).all() and (b[:, 1] > 0).all()
    bad = (a != b).any(1)
    assert not bad.any(), f"{bad.sum()} of {len(b)} vertices differ, e.g. {a[bad][0]} vs {b[bad][0]}"


CASES = {
    "2d vertex3": (True, ("VERTEX_3",), {}),
    "2d vertex4 colour texture4": (True, ("VERTEX_4", "COLOR_4", "TEXTURE_COORD_4"), {}),
    "2d texture3 over texture1": (True, ("VERTEX_3", "TEXTURE_COORD_3", "TEXTURE_COORD_1"), {}),
    "2d auto normal + all maps": (True, ("VERTEX_3", "NORMAL", "TEXTURE_COORD_2", "COLOR_4",
                                         "INDEX"), {"auto": True}),
    "2d auto normal vertex4": (True, ("VERTEX_4", "COLOR_4"), {"auto": True}),
    "2d display list, 3D_COLOR_TEXTURE": (True, ("VERTEX_3", "COLOR_4", "TEXTURE_COORD_2"),
                                          {"listed": True, "fbtype": "GL_3D_COLOR_TEXTURE"}),
    "1d vertex3": (False, ("VERTEX_3",), {}),
    "1d vertex4 colour texture1": (False, ("VERTEX_4", "COLOR_4", "TEXTURE_COORD_1"), {}),
    "1d texture2 index, display list": (False, ("VERTEX_3", "TEXTURE_COORD_2", "INDEX"),
                                        {"listed": True}),
}


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("case", sorted(CASES))
def test_feedback_of_random_maps_is_mesas(case, seed):
    two, kinds, kw = CASES[case]
    _assert_records_equal(*run_on_both(_scene(100 * seed + len(case), two, kinds, **kw), W))


NORMALS = {
    "2d auto normal": (True, ("VERTEX_3",), {"auto": True}),
    "2d auto normal vertex4": (True, ("VERTEX_4",), {"auto": True}),
    "2d auto normal over a normal map": (True, ("VERTEX_3", "NORMAL"), {"auto": True}),
    "2d normal map": (True, ("VERTEX_3", "NORMAL"), {}),
    "1d normal map": (False, ("VERTEX_4", "NORMAL"), {}),
}


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("case", sorted(NORMALS))
def test_evaluated_normals_are_mesas(case, seed):
    # GL_NORMAL_MAP generation: s, t, r = the eye normal (identity modelview, unnormalized)
    two, kinds, kw = NORMALS[case]
    ours, theirs = run_on_both(_scene(7 + 100 * seed + len(case), two, kinds, normals=True, **kw), W)
    _assert_records_equal(ours, theirs)
    n = np.concatenate([v for _, v in theirs])[:, 8:11]
    if kw.get("auto"):   # unit normals (NORMALIZE_3FV), not the map's
        np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1, atol=1e-6)


def test_order_one_auto_normal_is_the_curve_with_a_zero_normal():
    """An order-1 direction has ∂ = 0: phong gives the Horner point and the normal 0 (Mesa
    reads m_eval.c's scratch beyond the control net there: garbage, not reproducible)."""
    ctx = Context(8, 8)
    pts = np.array([[[0, 0, 0], [1, 2, 0], [3, 1, 1]]], np.float32)   # uorder 1, vorder 3
    PG.glMap2f(PG.GL_MAP2_VERTEX_3, 0, 1, 0, 1, pts)
    PG.glEnable(PG.GL_MAP2_VERTEX_3)
    PG.glEnable(PG.GL_AUTO_NORMAL)
    from phong.gl import _eval

    obj, nrm, _, _ = _eval.evaluate(ctx, [0.3, 0.9], [0.5, 0.25])
    np.testing.assert_allclose(obj[:, :3], [[1.25, 1.25, 0.25], [0.5625, 0.8125, 0.0625]],
                               rtol=1e-6)
    assert (nrm == 0).all()


def _lit(seed: int, two_sided: bool):
    def draw(GL):
        rng = np.random.default_rng(seed)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glOrtho(-2.5, 2.5, -2.5, 2.5, -10, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glRotatef(float(rng.uniform(0, 360)), 1.0, 1.0, 1.0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(two_sided))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 30.0)
        GL.glEnable(GL.GL_AUTO_NORMAL)
        kinds = ("VERTEX_4",) if seed % 3 == 2 else ("VERTEX_3", "COLOR_4")
        _maps(GL, rng, True, kinds, True, np.zeros(2))
        GL.glMapGrid2f(16, 0.0, 1.3, 12, 0.0, 0.7)
        GL.glEvalMesh2(GL.GL_FILL, 0, 16, 0, 12)
    return draw


@pytest.mark.parametrize("seed", range(6))
def test_lit_auto_normal_images_are_mesas(seed, both):
    ours, theirs = both(_lit(seed, seed % 2 == 0), 96, 96)
    drawn_t = (theirs[..., :3] != 0).any(-1)
    drawn_o = (ours[..., :3] != 0).any(-1)
    assert drawn_t.sum() > 200
    diff = np.abs(ours.astype(int) - theirs.astype(int)).max(-1)
    assert (drawn_t != drawn_o).sum() <= 1
    assert diff.max() <= 1, f"|Δ| > 1 on {(diff > 1).sum()} px"


def test_long_grids_step_as_mesa():
    """glEvalMesh1/2 step u by float additions from u1 + i1·Δu (the error grows along a
    long grid), glEvalPoint takes i·Δu + u1: every record equal to Mesa's."""
    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glOrtho(-3, 3, -3, 3, -3, 3)
        line = np.array([[-2.5, -2, 0], [0.3, 2.5, 1], [2.5, -1.5, -1]], np.float32)
        GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.1, 0.7, line)
        GL.glEnable(GL.GL_MAP1_VERTEX_3)
        pts = np.random.default_rng(3).uniform(-2, 2, (3, 4, 3)).astype(np.float32)
        GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0.1, 0.7, -0.3, 0.9, pts)
        GL.glEnable(GL.GL_MAP2_VERTEX_3)
        GL.glFeedbackBuffer(400000, GL.GL_3D)
        GL.glRenderMode(GL.GL_FEEDBACK)
        GL.glMapGrid1f(997, 0.1, 0.7)
        GL.glEvalMesh1(GL.GL_POINT, 3, 997)
        GL.glBegin(GL.GL_POINTS)
        for i in range(0, 998, 7):
            GL.glEvalPoint1(i)
        GL.glEnd()
        GL.glMapGrid2f(301, 0.1, 0.7, 203, -0.3, 0.9)
        GL.glEvalMesh2(GL.GL_POINT, 5, 301, 190, 203)
        GL.glEvalMesh2(GL.GL_FILL, 280, 301, 2, 9)
        return [(int(r[0]), np.array([v.vertex for v in r[1:]], np.float32))
                for r in GL.glRenderMode(GL.GL_RENDER)]

    ours, theirs = run_on_both(draw, W)
    assert [(t, len(v)) for t, v in ours] == [(t, len(v)) for t, v in theirs]
    a = np.concatenate([v for _, v in ours])
    b = np.concatenate([v for _, v in theirs])
    assert len(b) > 5000
    assert (a == b).all(), f"{(a != b).any(1).sum()} of {len(b)} vertices differ"


def _texturesurf(GL, lit=False, filt="GL_NEAREST"):
    """Red Book texturesurf.c: a Bézier patch with GL_MAP2_TEXTURE_COORD_2 over a
    procedural texture (here 16×16 stripes), GL_AUTO_NORMAL, optionally lit."""
    ctrl = np.array([[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
                     [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
                     [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
                     [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]],
                    np.float32)
    tex = np.array([[[0.0, 0.0], [1.0, 0.0]], [[0.0, 1.0], [1.0, 1.0]]], np.float32)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(-4.0, 4.0, -4.0, 4.0, -4.0, 4.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glRotatef(85.0, 1.0, 1.0, 1.0)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, ctrl)
    GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, tex)
    GL.glEnable(GL.GL_MAP2_TEXTURE_COORD_2)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    img = np.zeros((16, 16, 3), np.uint8)
    i, j = np.mgrid[0:16, 0:16]
    img[..., 0] = np.where((i // 2) % 2 == 0, 255, 40)
    img[..., 1] = np.where((j // 4) % 2 == 0, 200, 20)
    img[..., 2] = (i * 16 + j) % 256
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, getattr(GL, filt))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, filt))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 16, 16, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    img.tobytes())
    GL.glTexEnvf(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE,
                 GL.GL_MODULATE if lit else GL.GL_DECAL)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glEnable(GL.GL_NORMALIZE)
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glEvalMesh2(GL.GL_FILL, 0, 20, 0, 20)


@pytest.mark.parametrize("lit, filt", [(False, "GL_NEAREST"), (True, "GL_NEAREST"),
                                       (False, "GL_LINEAR")])
def test_evaluated_texture_coordinates_texture_as_mesa(lit, filt, both):
    """GL_MAP2_TEXTURE_COORD_2 drives the texture (texturesurf.c): the image equals Mesa's
    at the conformance target (before this branch the current coordinates were used:
    one texel over the whole patch)."""
    ours, theirs = both(lambda GL: _texturesurf(GL, lit, filt), 96, 96)
    drawn_t = (theirs[..., :3] != 0).any(-1)
    assert drawn_t.sum() > 1000
    assert len(np.unique(theirs[drawn_t].reshape(-1, 4), axis=0)) > 20   # textured
    diff = np.abs(ours.astype(int) - theirs.astype(int)).max(-1)
    assert ((ours[..., :3] != 0).any(-1) != drawn_t).sum() <= 1
    assert (diff[drawn_t] <= 1).mean() >= 0.999, f"|Δ|>1 on {(diff > 1).sum()} px"
    assert diff.max() <= 3
