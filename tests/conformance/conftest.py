"""Fixtures of the conformance tests: the Mesa reference and phong.gl.

With CI=true a missing reference (or a phong.gl that cannot render) FAILS the
tests that need it; elsewhere they skip with the reason. PyOpenGL fixes its
platform at its first import, process-wide, so the environment for EGL +
llvmpipe is set here, at collection, before any test module imports OpenGL.
"""

from __future__ import annotations

import os

import pytest

from phong.reference import mesa

mesa.configure_environment()

IN_CI = os.environ.get("CI", "").lower() in ("1", "true", "yes")


def _require(ok: bool, why: str, what: str) -> None:
    if ok:
        return
    message = f"{what} unavailable: {why}"
    if IN_CI:
        pytest.fail(f"{message} (CI=true: the comparison must run for real)", pytrace=False)
    print(message)
    pytest.skip(message)


@pytest.fixture(scope="session")
def mesa_ok() -> str:
    """The reference's description; fails (CI) or skips (elsewhere) when it is missing."""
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
