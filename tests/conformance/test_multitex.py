"""Multitexture against Mesa (GL 2.1 §2.7, §3.8.13, §3.8.16; phong.gl._multitex): the
unit state call by call (errors, queries, attribute stacks), then lit scenes with two to
eight units, each unit's environment taking the previous unit's result, under every env
mode, GL_COMBINE with GL_PREVIOUS / GL_PRIMARY_COLOR / GL_TEXTUREn, per-unit texgen,
texture matrices, mipmaps, client and VBO texture-coordinate arrays and display lists;
and 1D textures (docs/GL-SEMANTICS.md §14)."""

import numpy as np
import pytest

from phong.conformance.metrics import TARGETS, compare, unstable_mask
from phong.conformance.runner import JITTERS, phong_modules, phong_render
from phong.reference import mesa

W = H = 96
_RNG = np.random.default_rng(18)
BASE = _RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)
LIGHT = _RNG.integers(40, 256, (4, 4, 4), dtype=np.uint8)
THIRD = _RNG.integers(0, 256, (2, 4, 4), dtype=np.uint8)
LINE = _RNG.integers(0, 256, (1, 16, 4), dtype=np.uint8)
MIPS = [_RNG.integers(0, 256, (16 >> k, 16 >> k, 4), dtype=np.uint8) for k in range(5)]

# ---------------------------------------------------------------------------
# State, call by call.


def _resolve(GL, arg):
    if isinstance(arg, str):
        return int(getattr(GL, arg))
    return arg


def _run(GL, calls):
    out = []
    for name, *args in calls:
        try:
            r = getattr(GL, name)(*[_resolve(GL, a) for a in args])
            if r is None:
                out.append((name, "ok"))
            else:
                a = np.asarray(r)
                out.append((name, str(a.dtype), a.tolist()))
        except Exception as e:
            err = getattr(e, "err", None)
            out.append((name, "GLError", int(err)) if isinstance(err, int) else
                       (name, type(e).__name__))
    return out


def _unit_queries(unit: int):
    return [("glActiveTexture", f"GL_TEXTURE{unit}"),
            ("glGetIntegerv", "GL_ACTIVE_TEXTURE"),
            ("glGetFloatv", "GL_CURRENT_TEXTURE_COORDS"),
            ("glGetFloatv", "GL_TEXTURE_MATRIX"),
            ("glGetIntegerv", "GL_TEXTURE_STACK_DEPTH"),
            ("glIsEnabled", "GL_TEXTURE_2D"), ("glIsEnabled", "GL_TEXTURE_1D"),
            ("glIsEnabled", "GL_TEXTURE_GEN_S"),
            ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"),
            ("glGetTexEnviv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"),
            ("glGetTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR"),
            ("glGetTexEnviv", "GL_TEXTURE_ENV", "GL_SOURCE1_RGB"),
            ("glGetTexGeniv", "GL_S", "GL_TEXTURE_GEN_MODE")]


_SET_UNIT = [("glActiveTexture", "GL_TEXTURE1"), ("glBindTexture", "GL_TEXTURE_2D", 7),
             ("glEnable", "GL_TEXTURE_2D"), ("glEnable", "GL_TEXTURE_GEN_S"),
             ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_ADD"),
             ("glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", (0.1, 0.2, 0.3, 0.4)),
             ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE1_RGB", "GL_TEXTURE0"),
             ("glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"),
             ("glMatrixMode", "GL_TEXTURE"), ("glPushMatrix",), ("glTranslatef", 1, 2, 3),
             ("glMatrixMode", "GL_MODELVIEW"),
             ("glMultiTexCoord3f", "GL_TEXTURE1", 0.5, 0.25, 2.0)]

CASES = {
    "limits": [("glGetIntegerv", q) for q in (
        "GL_MAX_TEXTURE_UNITS", "GL_MAX_TEXTURE_COORDS", "GL_MAX_TEXTURE_IMAGE_UNITS",
        "GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", "GL_ACTIVE_TEXTURE",
        "GL_CLIENT_ACTIVE_TEXTURE")],
    "active_errors": [("glActiveTexture", "GL_TEXTURE7"), ("glActiveTexture", "GL_TEXTURE31"),
                      ("glActiveTexture", 0x84C0 + 191), ("glActiveTexture", 0x84C0 + 192),
                      ("glActiveTexture", 0x84C0 - 1), ("glActiveTexture", 0),
                      ("glGetIntegerv", "GL_ACTIVE_TEXTURE"),
                      ("glClientActiveTexture", "GL_TEXTURE7"),
                      ("glClientActiveTexture", "GL_TEXTURE8"),
                      ("glGetIntegerv", "GL_CLIENT_ACTIVE_TEXTURE")],
    "per_unit": _SET_UNIT + _unit_queries(1) + _unit_queries(0) + _unit_queries(2),
    "beyond_coord_units": [("glActiveTexture", "GL_TEXTURE8"),
                           ("glEnable", "GL_TEXTURE_2D"), ("glIsEnabled", "GL_TEXTURE_2D"),
                           ("glEnable", "GL_TEXTURE_GEN_S"),
                           ("glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"),
                           ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_ADD"),
                           ("glGetTexEnviv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"),
                           ("glBindTexture", "GL_TEXTURE_2D", 4),
                           ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"),
                           ("glGetFloatv", "GL_CURRENT_TEXTURE_COORDS"),
                           ("glGetFloatv", "GL_TEXTURE_MATRIX"),
                           ("glActiveTexture", "GL_TEXTURE0"),
                           ("glGetIntegerv", "GL_TEXTURE_BINDING_2D"),
                           ("glIsEnabled", "GL_TEXTURE_2D")],
    "multitexcoord": [(f"glMultiTexCoord{n}{t}{v}", f"GL_TEXTURE{u}",
                       *([(1, 2, 3, 4)[:n]] if v else (1, 2, 3, 4)[:n]))
                      for u, (n, t, v) in enumerate(
                          [(1, "f", ""), (2, "d", "v"), (3, "i", ""), (4, "s", "v"),
                           (2, "f", ""), (3, "d", "v"), (4, "f", ""), (1, "s", "v")])]
                     + [q for u in range(8) for q in (("glActiveTexture", f"GL_TEXTURE{u}"),
                                                      ("glGetFloatv",
                                                       "GL_CURRENT_TEXTURE_COORDS"))]
                     + [("glMultiTexCoord2f", "GL_TEXTURE9", 7, 8),   # Mesa: target & 7
                        ("glActiveTexture", "GL_TEXTURE1"),
                        ("glGetFloatv", "GL_CURRENT_TEXTURE_COORDS"),
                        ("glTexCoord2f", 5, 6), ("glActiveTexture", "GL_TEXTURE0"),
                        ("glGetFloatv", "GL_CURRENT_TEXTURE_COORDS")],
    "texture_bit": _SET_UNIT + [("glActiveTexture", "GL_TEXTURE1"),
                                ("glPushAttrib", "GL_TEXTURE_BIT"),
                                ("glDisable", "GL_TEXTURE_2D"),
                                ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE",
                                 "GL_DECAL"),
                                ("glActiveTexture", "GL_TEXTURE0"),
                                ("glEnable", "GL_TEXTURE_1D"),
                                ("glBindTexture", "GL_TEXTURE_2D", 9),
                                ("glActiveTexture", "GL_TEXTURE3"),
                                ("glPopAttrib",)] + _unit_queries(1) + _unit_queries(0),
    "client": [("glClientActiveTexture", "GL_TEXTURE2"),
               ("glEnableClientState", "GL_TEXTURE_COORD_ARRAY"),
               ("glTexCoordPointer", 3, "GL_FLOAT", 0, np.zeros(9, np.float32)),
               ("glGetIntegerv", "GL_TEXTURE_COORD_ARRAY_SIZE"),
               ("glIsEnabled", "GL_TEXTURE_COORD_ARRAY"),
               ("glClientActiveTexture", "GL_TEXTURE0"),
               ("glIsEnabled", "GL_TEXTURE_COORD_ARRAY"),
               ("glGetIntegerv", "GL_TEXTURE_COORD_ARRAY_SIZE"),
               ("glPushClientAttrib", "GL_CLIENT_VERTEX_ARRAY_BIT"),
               ("glClientActiveTexture", "GL_TEXTURE2"),
               ("glDisableClientState", "GL_TEXTURE_COORD_ARRAY"),
               ("glClientActiveTexture", "GL_TEXTURE5"),
               ("glPopClientAttrib",),
               ("glGetIntegerv", "GL_CLIENT_ACTIVE_TEXTURE"),
               ("glClientActiveTexture", "GL_TEXTURE2"),
               ("glIsEnabled", "GL_TEXTURE_COORD_ARRAY"),
               ("glGetIntegerv", "GL_TEXTURE_COORD_ARRAY_SIZE")],
    "in_begin_end": [("glBegin", "GL_TRIANGLES"), ("glMultiTexCoord2f", "GL_TEXTURE1", 1, 2),
                     ("glEnd",), ("glActiveTexture", "GL_TEXTURE1"),
                     ("glGetFloatv", "GL_CURRENT_TEXTURE_COORDS")],
}


@pytest.mark.parametrize("case", list(CASES))
def test_unit_state_matches_mesa(mesa_ok, case):
    _state_matches(CASES[case])


def _state_matches(calls):
    import warnings

    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(16, 16):
        ref = _run(gl_m, calls)
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    _context.make_context(16, 16)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            got = _run(gl_p, calls)
    finally:
        _context.set_current(None)
    bad = [(c, g, r) for c, g, r in zip(calls, got, ref, strict=True) if g != r]
    assert not bad, "\n".join(f"{c[0]}{tuple(c[1:])[:4]}: phong {g}, Mesa {r}"
                              for c, g, r in bad)


# ---------------------------------------------------------------------------
# Images.

_QUAD = (((-1, 0.8), (0, 0)), ((1, 0.8), (1, 0)), ((1, -1.8), (1, 1)), ((-1, -1.8), (0, 1)))


def _camera(GL, GLU, lit=True, separate=True):
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50, 1, 0.5, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 1.2, 2.6, 0, 0, -0.5, 0, 1, 0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.5, 2, 1.5, 1))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.9, 0.85, 0.8, 0.7))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20)
        if separate:
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    else:
        GL.glColor4f(0.8, 0.7, 0.9, 0.6)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)


def _texture(GL, unit, image, filt="GL_NEAREST", env="GL_MODULATE", wrap="GL_REPEAT",
             target="GL_TEXTURE_2D", enable=True):
    GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
    tgt = getattr(GL, target)
    name = GL.glGenTextures(1)
    GL.glBindTexture(tgt, name)
    if target == "GL_TEXTURE_1D":
        GL.glTexImage1D(tgt, 0, GL.GL_RGBA, image.shape[1], 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                        np.ascontiguousarray(image))
    else:
        GL.glTexImage2D(tgt, 0, GL.GL_RGBA, image.shape[1], image.shape[0], 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(image))
    for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(tgt, p, getattr(GL, filt))
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
        GL.glTexParameteri(tgt, p, getattr(GL, wrap))
    GL.glTexParameterfv(tgt, GL.GL_TEXTURE_BORDER_COLOR, (0.9, 0.2, 0.3, 0.5))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, (0.2, 0.8, 0.4, 0.3))
    if enable:
        GL.glEnable(tgt)
    return name


def _quad(GL, coords, y=-0.4):
    """The floor quad; coords(unit, s, t) -> (s, t) per unit used."""
    GL.glBegin(GL.GL_QUADS)
    for (x, z), (s, t) in _QUAD:
        GL.glNormal3f(0, 1, 0)
        for u, st in coords(s, t).items():
            GL.glMultiTexCoord2f(GL.GL_TEXTURE0 + u, *st)
        GL.glVertex3f(x, y, z)
    GL.glEnd()


def _two(s, t):
    return {0: (1.4 * s - 0.2, 1.4 * t - 0.2), 1: (2 * s + 0.1, 1.5 * t)}


def _match(draw, both=2000):
    """Targets on the pixels Mesa itself decides stably (as test_texture_draw)."""
    clear = np.array([26, 26, 38, 255], np.uint8)
    ref, ref_d = mesa.MesaReference(W, H).render(draw)
    shifted = [mesa.MesaReference(W, H).render(draw, jitter=j) for j in JITTERS]
    unstable = unstable_mask((ref, ref_d), shifted, clear_rgba=clear)
    got, got_d = phong_render(draw, W, H)
    c = compare(ref, ref_d, got, got_d, clear_rgba=clear, ignore=unstable)
    print(f"max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, coverage {c.coverage_mismatch} px; "
          f"ignored {c.ignored} unstable px (raw max |Δ| {c.raw_max_abs}, raw |Δ|>1 "
          f"{c.raw_count_gt1} px)")
    assert c.failures(TARGETS) == [], c
    assert c.both > both
    # the scene must really be textured by more than one unit: differs from unit 0 alone
    return c


@pytest.mark.parametrize("env", ["GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND",
                                 "GL_ADD"])
@pytest.mark.parametrize("lit", [True, False])
def test_two_units_env(mesa_ok, env, lit):
    """Unit 1's environment on unit 0's result (§3.8.13), lit with separate specular."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU, lit=lit)
        _texture(GL, 0, BASE)
        _texture(GL, 1, LIGHT, filt="GL_LINEAR", env=env)
        _quad(GL, _two)
    _match(draw)


def test_lightmap_differs_from_one_unit(mesa_ok):
    """The second unit changes the image (the comparison above is not vacuous)."""
    def draw(GL, GLU, GLUT, second=True):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        _texture(GL, 1, LIGHT, filt="GL_LINEAR", enable=second)
        _quad(GL, _two)
    one, _ = phong_render(lambda *m: draw(*m, second=False), W, H)
    two, _ = phong_render(draw, W, H)
    assert int((one != two).any(-1).sum()) > 2000


def test_only_unit_one(mesa_ok):
    """Unit 0 disabled, unit 1 textures (its coordinates, its environment)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE, enable=False)
        _texture(GL, 1, LIGHT, filt="GL_LINEAR", env="GL_ADD")
        _quad(GL, _two)
    _match(draw)


def test_incomplete_unit_passes_through(mesa_ok):
    """An incomplete texture on unit 0 (mipmap filter, one level) leaves it off."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER,
                           GL.GL_LINEAR_MIPMAP_LINEAR)
        _texture(GL, 1, LIGHT, filt="GL_LINEAR")
        _quad(GL, _two)
    _match(draw)


def _combine(GL, rgb, srcs, ops=("GL_SRC_COLOR", "GL_SRC_COLOR", "GL_SRC_ALPHA"),
             alpha="GL_MODULATE", asrcs=("GL_TEXTURE", "GL_PREVIOUS", "GL_CONSTANT"),
             scale=1.0):
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_COMBINE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB, getattr(GL, rgb))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_ALPHA, getattr(GL, alpha))
    for k, (src, op, asrc) in enumerate(zip(srcs, ops, asrcs, strict=True)):
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_RGB + k, getattr(GL, src))
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_OPERAND0_RGB + k, getattr(GL, op))
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_ALPHA + k, getattr(GL, asrc))
    GL.glTexEnvf(GL.GL_TEXTURE_ENV, GL.GL_RGB_SCALE, scale)


_COMBINES = {
    "interpolate_prev_primary": ("GL_INTERPOLATE", ("GL_PREVIOUS", "GL_PRIMARY_COLOR",
                                                    "GL_TEXTURE")),
    "crossbar_tex0_tex1": ("GL_MODULATE", ("GL_TEXTURE0", "GL_TEXTURE1", "GL_CONSTANT")),
    "crossbar_reversed": ("GL_SUBTRACT", ("GL_TEXTURE1", "GL_TEXTURE0", "GL_CONSTANT")),
    "add_signed_scaled": ("GL_ADD_SIGNED", ("GL_PREVIOUS", "GL_TEXTURE", "GL_CONSTANT")),
    "dot3": ("GL_DOT3_RGB", ("GL_TEXTURE", "GL_PREVIOUS", "GL_CONSTANT")),
}


@pytest.mark.parametrize("name", list(_COMBINES))
def test_combine_on_unit_one(mesa_ok, name):
    rgb, srcs = _COMBINES[name]

    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE, env="GL_MODULATE")
        _texture(GL, 1, LIGHT, filt="GL_LINEAR")
        _combine(GL, rgb, srcs, scale=2.0 if "scaled" in name else 1.0,
                 asrcs=("GL_TEXTURE0", "GL_PREVIOUS", "GL_PRIMARY_COLOR"))
        _quad(GL, _two)
    _match(draw)


def test_combine_unit_zero_reads_unit_one(mesa_ok):
    """Unit 0's GL_COMBINE takes unit 1's texel (crossbar), unit 1 then adds its own."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        _combine(GL, "GL_INTERPOLATE", ("GL_TEXTURE1", "GL_PRIMARY_COLOR", "GL_TEXTURE"),
                 ops=("GL_SRC_COLOR", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_ALPHA"))
        _texture(GL, 1, LIGHT, filt="GL_LINEAR", env="GL_ADD")
        _quad(GL, _two)
    _match(draw)


def test_combine_reads_disabled_unit(mesa_ok):
    """GL_TEXTURE2 of a unit that is not enabled (Mesa: what it reads then)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        _texture(GL, 1, LIGHT, filt="GL_LINEAR")
        _combine(GL, "GL_ADD", ("GL_PREVIOUS", "GL_TEXTURE2", "GL_CONSTANT"),
                 asrcs=("GL_PREVIOUS", "GL_TEXTURE2", "GL_CONSTANT"), alpha="GL_ADD")
        _texture(GL, 2, THIRD, enable=False)
        _quad(GL, _two)
    _match(draw)


def test_eight_units(mesa_ok):
    """All 8 units, mixed environments, each with its own coordinates."""
    envs = ["GL_MODULATE", "GL_ADD", "GL_BLEND", "GL_MODULATE", "GL_DECAL", "GL_ADD",
            "GL_MODULATE", "GL_REPLACE"]
    imgs = [BASE, LIGHT, THIRD, LIGHT, THIRD, BASE, LIGHT, THIRD]

    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        for u in range(8):
            _texture(GL, u, imgs[u] // (1 if u in (0, 7) else 3), env=envs[u],
                     filt="GL_LINEAR" if u % 2 else "GL_NEAREST")
        _quad(GL, lambda s, t: {u: ((1 + 0.3 * u) * s, (1 + 0.2 * u) * t - 0.1 * u)
                                for u in range(8)})
    _match(draw)


def test_unit_texgen_and_matrix(mesa_ok):
    """Unit 1's coordinates generated (OBJECT_LINEAR s, EYE_LINEAR t) and rotated by its
    texture matrix; unit 0's given, under its own matrix."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        GL.glMatrixMode(GL.GL_TEXTURE)
        GL.glScalef(1.3, 0.9, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        _texture(GL, 1, LIGHT, filt="GL_LINEAR")
        GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR)
        GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, (0.7, 0.0, 0.3, 0.1))
        GL.glTexGeni(GL.GL_T, GL.GL_TEXTURE_GEN_MODE, GL.GL_EYE_LINEAR)
        GL.glTexGenfv(GL.GL_T, GL.GL_EYE_PLANE, (0.0, 0.4, 0.6, 0.2))
        GL.glEnable(GL.GL_TEXTURE_GEN_S)
        GL.glEnable(GL.GL_TEXTURE_GEN_T)
        GL.glMatrixMode(GL.GL_TEXTURE)
        GL.glRotatef(25, 0, 0, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        _quad(GL, lambda s, t: {0: (s, t)})
    _match(draw)


def test_sphere_map_on_unit_one(mesa_ok):
    """A lit GLU sphere: base texture on unit 0 (gluQuadricTexture's coordinates), a
    sphere map on unit 1 (texgen), ADD."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE, filt="GL_LINEAR")
        _texture(GL, 1, LIGHT, filt="GL_LINEAR", env="GL_ADD")
        for c in (GL.GL_S, GL.GL_T):
            GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, GL.GL_SPHERE_MAP)
        GL.glEnable(GL.GL_TEXTURE_GEN_S)
        GL.glEnable(GL.GL_TEXTURE_GEN_T)
        q = GLU.gluNewQuadric()
        GLU.gluQuadricTexture(q, GL.GL_TRUE)
        GL.glTranslatef(0, 0.1, -0.4)
        GLU.gluSphere(q, 0.9, 24, 16)
    _match(draw)


def test_mipmaps_per_unit(mesa_ok):
    """Unit 1 mipmapped (its own level of detail from its own size and coordinates)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        _texture(GL, 1, MIPS[0], filt="GL_LINEAR")
        for k, img in enumerate(MIPS[1:], 1):
            GL.glTexImage2D(GL.GL_TEXTURE_2D, k, GL.GL_RGBA, img.shape[1], img.shape[0], 0,
                            GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(img))
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER,
                           GL.GL_NEAREST_MIPMAP_NEAREST)
        _quad(GL, lambda s, t: {0: (s, t), 1: (6 * s, 6 * t)})
    _match(draw)


_VERTS = np.array([(x, -0.4, z) for (x, z), _st in _QUAD], np.float32)
_TC0 = np.array([(1.4 * s - 0.2, 1.4 * t - 0.2) for _xz, (s, t) in _QUAD], np.float32)
_TC1 = np.array([(2 * s + 0.1, 1.5 * t, 0.0, 1.0) for _xz, (s, t) in _QUAD], np.float32)


def _arrays_scene(GL, GLU, vbo=False, display_list=False, element=False):
    _camera(GL, GLU)
    _texture(GL, 0, BASE)
    _texture(GL, 1, LIGHT, filt="GL_LINEAR")
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glNormal3f(0, 1, 0)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, _VERTS)
    GL.glClientActiveTexture(GL.GL_TEXTURE0)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, _TC0)
    GL.glClientActiveTexture(GL.GL_TEXTURE1)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    if vbo:
        buf = GL.glGenBuffers(1)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buf)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, _TC1.nbytes, _TC1, GL.GL_STATIC_DRAW)
        GL.glTexCoordPointer(4, GL.GL_FLOAT, 0, None)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    else:
        GL.glTexCoordPointer(4, GL.GL_FLOAT, 0, _TC1)
    GL.glClientActiveTexture(GL.GL_TEXTURE0)
    if display_list:
        lst = GL.glGenLists(1)
        GL.glNewList(lst, GL.GL_COMPILE)
        GL.glDrawArrays(GL.GL_QUADS, 0, 4)
        GL.glEndList()
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)   # compiled: dereferenced then
        GL.glCallList(lst)
    elif element:
        GL.glBegin(GL.GL_QUADS)
        for i in range(4):
            GL.glArrayElement(i)
        GL.glEnd()
    else:
        GL.glDrawArrays(GL.GL_QUADS, 0, 4)


@pytest.mark.parametrize("how", ["client", "vbo", "display_list", "array_element"])
def test_texcoord_arrays_per_unit(mesa_ok, how):
    _match(lambda GL, GLU, GLUT: _arrays_scene(GL, GLU, vbo=how == "vbo",
                                               display_list=how == "display_list",
                                               element=how == "array_element"))


def test_display_list_with_unit_changes(mesa_ok):
    """glActiveTexture, binds, enables, glTexEnv and glMultiTexCoord compiled into a list."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        names = [_texture(GL, u, img, enable=False) for u, img in ((0, BASE), (1, LIGHT))]
        lst = GL.glGenLists(1)
        GL.glNewList(lst, GL.GL_COMPILE)
        for u, name in enumerate(names):
            GL.glActiveTexture(GL.GL_TEXTURE0 + u)
            GL.glBindTexture(GL.GL_TEXTURE_2D, name)
            GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_ADD)
        _quad(GL, _two)
        GL.glEndList()
        GL.glActiveTexture(GL.GL_TEXTURE1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glCallList(lst)
    _match(draw)


def test_pop_attrib_restores_units(mesa_ok):
    """glPushAttrib(GL_TEXTURE_BIT) / glPopAttrib around changes to both units."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        _texture(GL, 1, LIGHT, filt="GL_LINEAR", env="GL_ADD")
        GL.glPushAttrib(GL.GL_TEXTURE_BIT)
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
        GL.glPopAttrib()
        _quad(GL, _two)
    _match(draw)


# ---------------------------------------------------------------------------
# 1D textures.


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT",
                                  "GL_CLAMP", "GL_CLAMP_TO_BORDER"])
def test_1d_texture(mesa_ok, filt, wrap):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, LINE, filt=filt, wrap=wrap, target="GL_TEXTURE_1D")
        # t varies too (and leaves [0, 1]): a 1D texture must not read it
        _quad(GL, lambda s, t: {0: (2.2 * s - 0.6, 3 * t - 1)})
    _match(draw)


def test_1d_and_2d_units(mesa_ok):
    """A 1D texture on unit 1 over a 2D one on unit 0; on unit 0, GL_TEXTURE_2D takes
    precedence over an enabled GL_TEXTURE_1D (§3.8.16)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        _texture(GL, 0, LINE, target="GL_TEXTURE_1D")
        _texture(GL, 1, LINE, filt="GL_LINEAR", env="GL_ADD", target="GL_TEXTURE_1D")
        _quad(GL, _two)
    _match(draw)


def test_1d_mipmapped(mesa_ok):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        line = np.ascontiguousarray(np.repeat(LINE, 2, axis=1))   # 32 texels
        _texture(GL, 0, line, filt="GL_LINEAR", target="GL_TEXTURE_1D")
        GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
        GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, 32, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, line)
        GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MIN_FILTER,
                           GL.GL_LINEAR_MIPMAP_LINEAR)
        _quad(GL, lambda s, t: {0: (5 * s, t)})
    _match(draw)


# ---------------------------------------------------------------------------
# Cube maps.

CUBE = [_RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8) for _face in range(6)]


def _cube_map(GL, unit, filt="GL_NEAREST", env="GL_MODULATE", wrap="GL_CLAMP_TO_EDGE",
              faces=6):
    GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
    name = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, name)
    for k in range(faces):
        GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, GL.GL_RGBA, 8, 8, 0,
                        GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(CUBE[k]))
    for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, p, getattr(GL, filt))
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T, GL.GL_TEXTURE_WRAP_R):
        GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, p, getattr(GL, wrap))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)


def _sphere(GL, GLU, mode):
    for c in (GL.GL_S, GL.GL_T, GL.GL_R):
        GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, getattr(GL, mode))
    for c in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R):
        GL.glEnable(c)
    q = GLU.gluNewQuadric()
    GL.glTranslatef(0, 0.1, -0.4)
    GL.glRotatef(30, 1, 0.5, 0)
    GLU.gluSphere(q, 0.95, 32, 20)


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("mode", ["GL_REFLECTION_MAP", "GL_NORMAL_MAP"])
def test_cube_map_sphere(mesa_ok, filt, mode):
    """A lit sphere with a cube map from glTexGen(GL_REFLECTION_MAP / GL_NORMAL_MAP):
    every face, the face edges and corners."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _cube_map(GL, 0, filt=filt)
        _sphere(GL, GLU, mode)
    _match(draw)


@pytest.mark.parametrize("wrap", ["GL_CLAMP_TO_EDGE", "GL_REPEAT", "GL_CLAMP"])
@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
def test_cube_map_directions(mesa_ok, wrap, filt):
    """Directions given with glTexCoord3f over a quad that crosses from +Z into the
    ±X and ±Y faces, through the diagonals |s| = |t| = |r| (the face-selection ties)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU, lit=False)
        _cube_map(GL, 0, filt=filt, wrap=wrap, env="GL_REPLACE")
        GL.glBegin(GL.GL_QUADS)
        for (x, z), (s, t) in _QUAD:
            GL.glTexCoord3f(4 * s - 2, 4 * t - 2, 1.0)
            GL.glVertex3f(x, -0.4, z)
        GL.glEnd()
    _match(draw)


def test_cube_map_on_unit_one(mesa_ok):
    """A 2D base on unit 0, a reflection cube map added on unit 1."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE, filt="GL_LINEAR")
        _cube_map(GL, 1, filt="GL_LINEAR", env="GL_ADD")
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR)
        GL.glTexGeni(GL.GL_T, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR)
        GL.glTexGenfv(GL.GL_T, GL.GL_OBJECT_PLANE, (0.0, 0.0, 1.0, 0.0))
        GL.glEnable(GL.GL_TEXTURE_GEN_S)
        GL.glEnable(GL.GL_TEXTURE_GEN_T)
        GL.glActiveTexture(GL.GL_TEXTURE1)
        _sphere(GL, GLU, "GL_REFLECTION_MAP")
    _match(draw)


def test_cube_map_incomplete(mesa_ok):
    """A cube map with a face missing leaves the unit off (and GL_TEXTURE_CUBE_MAP takes
    precedence over the complete 2D texture enabled on the same unit)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE, filt="GL_LINEAR")
        _cube_map(GL, 0, faces=5)
        _sphere(GL, GLU, "GL_NORMAL_MAP")
    _match(draw)


def test_cube_map_beats_2d(mesa_ok):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE, filt="GL_LINEAR")
        _cube_map(GL, 0)
        _sphere(GL, GLU, "GL_REFLECTION_MAP")
    _match(draw)


# ---------------------------------------------------------------------------
# 3D textures.

VOLUME = _RNG.integers(0, 256, (4, 8, 8, 4), dtype=np.uint8)   # depth, height, width
VOL_MIPS = [_RNG.integers(0, 256, (8 >> k, 8 >> k, 8 >> k, 4), dtype=np.uint8)
            for k in range(4)]


def _volume(GL, unit, filt="GL_NEAREST", wrap="GL_REPEAT", env="GL_MODULATE", vol=VOLUME):
    GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
    name = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_3D, name)
    d, h, w = vol.shape[:3]
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGBA, w, h, d, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(vol))
    for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_3D, p, getattr(GL, filt))
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T, GL.GL_TEXTURE_WRAP_R):
        GL.glTexParameteri(GL.GL_TEXTURE_3D, p, getattr(GL, wrap))
    GL.glTexParameterfv(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_BORDER_COLOR, (0.9, 0.2, 0.3, 0.5))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    GL.glEnable(GL.GL_TEXTURE_3D)
    return name


def _slab(GL):
    """The floor with r running across it (and out of [0, 1] at the ends)."""
    GL.glBegin(GL.GL_QUADS)
    for (x, z), (s, t) in _QUAD:
        GL.glNormal3f(0, 1, 0)
        GL.glTexCoord3f(1.6 * s - 0.3, 1.2 * t, 1.8 * s * t - 0.4 + 0.5 * t)
        GL.glVertex3f(x, -0.4, z)
    GL.glEnd()


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT",
                                  "GL_CLAMP", "GL_CLAMP_TO_BORDER"])
def test_3d_texture(mesa_ok, filt, wrap):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _volume(GL, 0, filt=filt, wrap=wrap)
        _slab(GL)
    _match(draw)


def test_3d_subimage_and_unit_one(mesa_ok):
    """glTexSubImage3D into the volume, drawn on unit 1 over a 2D texture; object-linear
    texgen for r."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _texture(GL, 0, BASE)
        _volume(GL, 1, filt="GL_LINEAR", env="GL_ADD")
        GL.glTexSubImage3D(GL.GL_TEXTURE_3D, 0, 2, 1, 1, 4, 3, 2, GL.GL_RGBA,
                           GL.GL_UNSIGNED_BYTE, np.full((2, 3, 4, 4), 30, np.uint8))
        GL.glTexGeni(GL.GL_R, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR)
        GL.glTexGenfv(GL.GL_R, GL.GL_OBJECT_PLANE, (0.3, 0.0, -0.4, 0.2))
        GL.glEnable(GL.GL_TEXTURE_GEN_R)
        _quad(GL, _two)
    _match(draw)


@pytest.mark.parametrize("minf", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR"])
def test_3d_mipmapped(mesa_ok, minf):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        _volume(GL, 0, filt="GL_LINEAR", vol=VOL_MIPS[0])
        for k, v in enumerate(VOL_MIPS[1:], 1):
            n = v.shape[0]
            GL.glTexImage3D(GL.GL_TEXTURE_3D, k, GL.GL_RGBA, n, n, n, 0, GL.GL_RGBA,
                            GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(v))
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, minf))
        GL.glBegin(GL.GL_QUADS)
        for (x, z), (s, t) in _QUAD:
            GL.glNormal3f(0, 1, 0)
            GL.glTexCoord3f(5 * s, 5 * t, 3 * s + 2 * t)
            GL.glVertex3f(x, -0.4, z)
        GL.glEnd()
    _match(draw)


CASES_3D = [("glBindTexture", "GL_TEXTURE_3D", 5),
            ("glTexImage3D", "GL_TEXTURE_3D", 0, "GL_RGB", 2, 2, 2, 0, "GL_RGB",
             "GL_UNSIGNED_BYTE", np.arange(24, dtype=np.uint8)),
            ("glGetTexLevelParameteriv", "GL_TEXTURE_3D", 0, "GL_TEXTURE_DEPTH"),
            ("glGetTexLevelParameteriv", "GL_TEXTURE_3D", 0, "GL_TEXTURE_WIDTH"),
            ("glGetTexLevelParameteriv", "GL_TEXTURE_3D", 0, "GL_TEXTURE_INTERNAL_FORMAT"),
            ("glGetTexLevelParameteriv", "GL_TEXTURE_3D", 1, "GL_TEXTURE_DEPTH"),
            ("glTexImage3D", "GL_TEXTURE_3D", 0, "GL_RGB", 2, 2, -1, 0, "GL_RGB",
             "GL_UNSIGNED_BYTE", None),
            ("glTexImage3D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 2, 0, "GL_RGB",
             "GL_UNSIGNED_BYTE", None),
            ("glTexSubImage3D", "GL_TEXTURE_3D", 0, 1, 1, 1, 1, 1, 1, "GL_RGB",
             "GL_UNSIGNED_BYTE", np.zeros(3, np.uint8)),
            ("glTexSubImage3D", "GL_TEXTURE_3D", 0, 1, 1, 1, 2, 1, 1, "GL_RGB",
             "GL_UNSIGNED_BYTE", np.zeros(6, np.uint8)),
            ("glTexSubImage3D", "GL_TEXTURE_3D", 1, 0, 0, 0, 1, 1, 1, "GL_RGB",
             "GL_UNSIGNED_BYTE", np.zeros(3, np.uint8)),
            ("glTexParameteri", "GL_TEXTURE_3D", "GL_TEXTURE_WRAP_R", "GL_CLAMP_TO_EDGE"),
            ("glGetTexParameteriv", "GL_TEXTURE_3D", "GL_TEXTURE_WRAP_R"),
            ("glGetIntegerv", "GL_TEXTURE_BINDING_3D"),
            ("glGetIntegerv", "GL_MAX_3D_TEXTURE_SIZE"),
            ("glBindTexture", "GL_TEXTURE_1D", 6),
            ("glCopyTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGBA", 0, 0, 8, 0),
            ("glGetTexLevelParameteriv", "GL_TEXTURE_1D", 0, "GL_TEXTURE_WIDTH"),
            ("glCopyTexSubImage1D", "GL_TEXTURE_1D", 0, 4, 0, 0, 4),
            ("glCopyTexSubImage1D", "GL_TEXTURE_1D", 0, 6, 0, 0, 4),
            ("glTexSubImage1D", "GL_TEXTURE_1D", 0, 2, 3, "GL_RGB", "GL_UNSIGNED_BYTE",
             np.zeros(9, np.uint8)),
            ("glTexSubImage1D", "GL_TEXTURE_1D", 0, 7, 3, "GL_RGB", "GL_UNSIGNED_BYTE",
             np.zeros(9, np.uint8))]


def test_3d_and_1d_image_state_matches_mesa(mesa_ok):
    _state_matches(CASES_3D)


CUBE_MIPS = [[_RNG.integers(0, 256, (16 >> k, 16 >> k, 4), dtype=np.uint8) for k in range(5)]
             for _face in range(6)]


@pytest.mark.parametrize("minf", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR",
                                  "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR"])
@pytest.mark.parametrize("generate", [False, True])
def test_cube_map_mipmapped(mesa_ok, minf, generate):
    """A mipmapped cube map on a small reflecting sphere (the level of detail from the
    face coordinates' derivatives), levels given or GL_GENERATE_MIPMAP; GL_LINEAR with
    GL_NEAREST magnification switches filter by the level of detail."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, GL.glGenTextures(1))
        if generate:
            GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
        for f in range(6):
            for k, img in enumerate(CUBE_MIPS[f][:1] if generate else CUBE_MIPS[f]):
                GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, k, GL.GL_RGBA,
                                img.shape[1], img.shape[0], 0, GL.GL_RGBA,
                                GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(img))
        GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, minf))
        GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
        for c in (GL.GL_S, GL.GL_T, GL.GL_R):
            GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, GL.GL_REFLECTION_MAP)
        for c in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R):
            GL.glEnable(c)
        q = GLU.gluNewQuadric()
        GL.glTranslatef(0, 0.1, -0.4)
        GLU.gluSphere(q, 0.9, 32, 20)
        GL.glTranslatef(0.9, -0.3, 0.4)
        GLU.gluSphere(q, 0.25, 16, 10)
    _match(draw)
