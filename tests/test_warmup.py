"""The cold-cache helper compiles exactly the kernel specializations a render uses."""

import numpy as np

from phong import _warmup
from phong.lighting import Light, Material
from phong.mesh import uv_sphere_with_triangles
from phong.pipeline import Camera, Renderer


def test_helper_kernels_match_the_render_specializations():
    r = Renderer(32, 24)
    mesh = uv_sphere_with_triangles(500)
    cam = Camera.look_at((0, 0, 3.2), (0, 0, 0), fovy=40, near=1, far=10)
    for shading in ("gouraud", "phong", "flat"):
        frame = r.render(mesh, [Light.point((2, 2, 2))], Material(), camera=cam,
                         shading=shading, terms=False, cull="back")
        assert frame.rgba8.shape == (24, 32, 4)
    kernels = _warmup._helper_kernels()
    before = [len(k.signatures) for k in kernels]
    assert all(before)
    _warmup.compile_helper_kernels()  # must find every signature already compiled
    assert [len(k.signatures) for k in kernels] == before


def test_wait_for_without_helper_returns():
    _warmup.wait_for(_warmup._helper_kernels()[0])
    _warmup.wait_for(np.sum)  # not a kernel at all
