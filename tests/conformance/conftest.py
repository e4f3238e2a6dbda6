"""Fixtures of the conformance tests: the Mesa reference and phong.gl.

A missing reference (or a phong.gl that cannot render) FAILS the tests that need
it, with the reason: they never skip (`make test` installs Mesa). PyOpenGL fixes its
platform at its first import, process-wide, so the environment for EGL +
llvmpipe is set here, at collection, before any test module imports OpenGL.
"""

from __future__ import annotations

import pytest

from phong.reference import mesa

mesa.configure_environment()



def _require(ok: bool, why: str, what: str) -> None:
    if ok:
        return
    pytest.fail(f"{what} unavailable: {why} (the comparison must run for real; "
                "`make test` installs Mesa)", pytrace=False)


@pytest.fixture(scope="session")
def mesa_ok() -> str:
    """The reference's description; fails when it is missing."""
    ok, why = mesa.available()
    _require(ok, why, "Mesa llvmpipe reference")
    return why


@pytest.fixture(scope="session")
def phong_ok(mesa_ok: str) -> str:
    from phong.conformance.runner import phong_available

    ok, why = phong_available()
    _require(ok, why, "phong.gl")
    return mesa_ok


@pytest.fixture()
def reference(mesa_ok: str):
    """A 64×64 Mesa reference."""
    return mesa.MesaReference(64, 64)
