"""GL_NORMALIZE's compiled eye normals (phong.gl._eyenormals) equal
phong.pipeline.vertex.gl_normals bit for bit: finite, huge, zero and non-finite rows."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from phong.gl import _eyenormals
from phong.pipeline import vertex

_VALUES = st.one_of(st.floats(-1e3, 1e3), st.sampled_from([0.0, -0.0, 1e200, -1e200, 1e-200,
                                                          np.inf, -np.inf, np.nan]))


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def test_random_rows_and_matrices() -> None:
    rng = np.random.default_rng(7)
    for _ in range(50):
        n = rng.standard_normal((500, 3)) * rng.uniform(0.01, 100.0, (500, 1))
        m = rng.standard_normal((3, 3)) * rng.uniform(0.01, 10.0)
        assert _same(_eyenormals.normalized(n, m), vertex.gl_normals(n, m, True, False))
        assert _same(_eyenormals.normalized(n, m), vertex.gl_normals(n, m, True, True))


def test_zero_length_and_float32_overflow() -> None:
    n = np.array([[0.0, 0.0, 0.0], [-0.0, 0.0, -0.0], [1e20, 1e20, 0.0], [3e19, 0.0, 0.0],
                  [1.0, 2.0, 3.0]])
    m = np.eye(3)
    got = _eyenormals.normalized(n, m)
    assert _same(got, vertex.gl_normals(n, m, True, False))
    assert got[2].tolist() == [0.0, 0.0, 0.0]   # |n|² beyond float32: Mesa's 1/sqrt(inf)


@settings(max_examples=300, deadline=None)
@given(arrays(np.float64, (6, 3), elements=_VALUES), arrays(np.float64, (3, 3), elements=_VALUES))
def test_any_values(n: np.ndarray, m: np.ndarray) -> None:
    with np.errstate(all="ignore"):
        want = vertex.gl_normals(n, m, True, False)
    assert _same(_eyenormals.normalized(n, m), want)
