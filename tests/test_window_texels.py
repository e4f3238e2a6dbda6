"""fragment.window_texels (the texels of glBitmap / glDrawPixels / glCopyPixels fragments,
compiled apart from window_fragments) = the shared samplers _texel / _texel_f as the
pixel path used them before (GL 2.1 §3.8; docs/GL-SEMANTICS.md §14, §18, §27): every
unit's texel at its uniform coordinates and unit 0's at per-fragment coordinates, bit
for bit, on random units (1D / 2D / 3D / cube, every wrap, filters, mipmaps with lod
bias and clamps, wide and narrow formats, several units)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.pipeline import fragment as F

WRAPS = list(F.TEX_WRAPS)
MINS = list(F.TEX_MIN_FILTERS)


def _reference(tex, tlev, tops, tenv, u, cs, ct, cr, cq):
    """Unit u's texel at (s, t, r, q) as window_fragments computed it before window_texels
    (one _texel / _texel_f call per channel), from Python on the same njit helpers."""
    q = np.float64(cq)
    s = np.float32(np.float64(cs) / q)
    t = np.float32(np.float64(ct) / q)
    rq = np.float32(np.float64(cr) / q)
    if tops[u, F.T_DIM] == 1:
        t = np.float32(0.5)
    lv0 = lv1 = wmip = 0
    filt = int(tops[u, F.T_FILTER])
    if tops[u, F.T_LOD] != 0:
        lv0, lv1, wmip, filt = F._lod_levels(tops[u], tenv[u], np.float32(0.0))
    if tops[u, F.T_DIM] == 6:
        face, s, t = F._cube_face(s, t, rq)
        s, t = np.float32(s), np.float32(t)   # back from Python floats: the kernel keeps float32
        lv0, lv1 = 6 * lv0 + face, 6 * lv1 + face
    base = int(tops[u, F.T_LBASE])
    out = np.zeros(4, np.float32)
    if not F._aos(tops[u]):
        fpart = (F._lod_fpart(tops[u], tenv[u], np.float32(0.0)) if lv0 != lv1
                 else np.float32(0.0))
        for c in range(4):
            out[c] = F._texel_f(tex, tlev, tops[u], tenv[u], s, t, rq, np.int64(lv0 + base),
                                np.int64(lv1 + base), np.float32(fpart), np.int64(filt),
                                np.int64(c))
        return out
    for c in range(4):
        v = F._texel(tex, tlev, tops[u], tenv[u], s, t, np.int64(lv0 + base),
                     np.int64(lv1 + base), np.int64(wmip), np.int64(filt), np.int64(c), rq)
        out[c] = np.float32(v) * np.float32(1.0 / 255.0)
    return out


@st.composite
def _unit(draw):
    dim = draw(st.sampled_from([1, 2, 3, 6]))
    wide = draw(st.booleans())
    narrow = not wide and draw(st.booleans())
    kind, top = (np.uint16, 4095) if wide else (np.uint8, 255)
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    n = draw(st.sampled_from([1, 2, 3, 4, 8]))
    shape = (n, n, n, 4) if dim == 3 else ((1, n, 4) if dim == 1 else (n, n, 4))
    img = lambda sh: rng.integers(0, top + 1, sh, dtype=np.int64).astype(kind)  # noqa: E731
    minf = draw(st.sampled_from(MINS))
    levels, faces = [], ()
    if dim == 6:
        faces = tuple(img(shape) for _ in range(5))
    if F.TEX_MIN_FILTERS[minf][1]:   # a mipmap chain down to 1 texel
        m = n
        while m > 1:
            m //= 2
            sh = ((m, m, m, 4) if dim == 3 else ((1, m, 4) if dim == 1 else (m, m, 4)))
            levels.extend(img(sh) for _ in range(6 if dim == 6 else 1))
    return F.Texture2D(
        img(shape), base=draw(st.sampled_from(list(F.TEX_BASES))),
        wrap_s=draw(st.sampled_from(WRAPS)), wrap_t=draw(st.sampled_from(WRAPS)),
        wrap_r=draw(st.sampled_from(WRAPS)), filter=draw(st.sampled_from(list(F.TEX_FILTERS))),
        min_filter=minf, levels=tuple(levels), faces=faces, dim=dim,
        border=tuple(draw(st.floats(-0.5, 1.5, width=32)) for _ in range(4)),
        lod_bias=draw(st.sampled_from([0.0, 0.0, 0.7, 1.5, -1.0])),
        min_lod=draw(st.sampled_from([-1000.0, 0.4, 1.3, 2.0])),
        max_lod=draw(st.sampled_from([1000.0, 1.0, 2.5, 0.4])),
        wide=(12, 12, 10, 16) if wide else (), narrow=(5, 6, 5, 1) if narrow else ())




@settings(max_examples=150, deadline=None)
@given(units=st.lists(st.one_of(st.none(), _unit()), min_size=1, max_size=3),
       n=st.integers(0, 6), own=st.booleans(), data=st.data())
def test_window_texels_are_the_shared_samplers(units, n, own, data):
    tex, tlev, tops, tenv = F.pack_texture(tuple(units))
    rng = np.random.default_rng(data.draw(st.integers(0, 2**32 - 1)))
    coords = rng.uniform(-2.5, 3.5, (tops.shape[0], 4)).astype(np.float32)
    coords[:, 3] = rng.choice([1.0, 2.0, 0.5, -1.5], tops.shape[0])
    fcoords = np.zeros((n if own else 0, 4), np.float32)
    if own:
        fcoords[:] = rng.uniform(-2.5, 3.5, (n, 4))
        fcoords[:, 3] = rng.choice([1.0, 2.0, 0.75], n)
    tcol, tcol0 = F.window_texels(tex, tlev, tops, tenv, coords, fcoords, n)
    assert tcol.shape == (max(tops.shape[0], 8), 4) and tcol.dtype == np.float32
    per_fragment = own and n > 0 and tops[0, F.T_ON] != 0
    assert tcol0.shape == ((n if per_fragment else 0), 4)
    for u in range(tcol.shape[0]):
        if u >= tops.shape[0] or tops[u, F.T_ON] == 0:
            assert not tcol[u].any()
        elif not (per_fragment and u == 0):
            assert tcol[u].tobytes() == _reference(tex, tlev, tops, tenv, u, *coords[u]).tobytes()
    for k in range(tcol0.shape[0]):
        assert tcol0[k].tobytes() == _reference(tex, tlev, tops, tenv, 0, *fcoords[k]).tobytes()


def _grid_unit(rng, dim, wrap, minf, wide, min_lod):
    kind, top = (np.uint16, 65535) if wide else (np.uint8, 255)

    def img(m):
        sh = (m, m, m, 4) if dim == 3 else ((1, m, 4) if dim == 1 else (m, m, 4))
        return rng.integers(0, top + 1, sh).astype(kind)

    levels = [img(m) for m in (2, 1) for _ in range(6 if dim == 6 else 1)]
    return F.Texture2D(img(4), wrap_s=wrap, wrap_t=wrap, wrap_r=wrap, filter="linear",
                       min_filter=minf, dim=dim,
                       levels=tuple(levels) if F.TEX_MIN_FILTERS[minf][1] else (),
                       faces=tuple(img(4) for _ in range(5)) if dim == 6 else (),
                       border=(0.2, 1.3, -0.1, 0.6), min_lod=min_lod,
                       wide=(16, 16, 16, 16) if wide else ())


def test_window_texels_every_wrap_filter_and_dimension():
    """A grid over dimension × wrap × min filter × format × lod clamp (a linear mip filter
    at a fractional min lod lerps two levels at λ = −∞)."""
    rng = np.random.default_rng(5)
    coords = np.array([[0.37, -0.61, 1.23, 1.0]], np.float32)
    fcoords = rng.uniform(-1.5, 2.5, (3, 4)).astype(np.float32)
    fcoords[:, 3] = 1.0
    none = np.zeros((0, 4), np.float32)
    lerped = 0
    for dim in (1, 2, 3, 6):
        for wrap in WRAPS:
            for minf in MINS:
                for wide in (False, True):
                    for min_lod in (-1000.0, 0.4):
                        t = _grid_unit(rng, dim, wrap, minf, wide, min_lod)
                        tex, tlev, tops, tenv = F.pack_texture(t)
                        lerped += int(F._lod_levels(tops[0], tenv[0], np.float32(0.0))[2] > 0)
                        tcol, tcol0 = F.window_texels(tex, tlev, tops, tenv, coords, none, 3)
                        want = _reference(tex, tlev, tops, tenv, 0, *coords[0])
                        assert tcol[0].tobytes() == want.tobytes(), (dim, wrap, minf, wide, min_lod)
                        assert not tcol[1:].any() and tcol0.shape == (0, 4)
                        tcol, tcol0 = F.window_texels(tex, tlev, tops, tenv, coords, fcoords, 3)
                        for k in range(3):
                            want = _reference(tex, tlev, tops, tenv, 0, *fcoords[k])
                            assert tcol0[k].tobytes() == want.tobytes(), (dim, wrap, minf, k)
    assert lerped > 0
