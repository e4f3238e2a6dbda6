"""The helper's first share of a cold forward-shaded image (forward.helper_share) is the
very specialization forward_tiles calls, so that this process's forward_tiles compiles
none of it again, and its per-entry setup (jit.always_inline) is in place in
forward_tiles' code, not a call."""

from __future__ import annotations

import pytest

from _compiles import run_child

_CHILD = """
    from phong.pipeline import renderer  # declares the shares
    from phong.pipeline.resolve import forward
    from phong.runtime import warmup

    work = os.environ["_TEST_WORK"]
    first = warmup._first_share(work)
    assert forward._forward_setup in [fn for fn, _ in first]
    for fn, sig in first:
        fn.compile(sig)
    listen()
    forward.forward_tiles(*warmup.example_args(forward.forward_tiles))
    again = sorted({fn.py_func.__name__ for fn, _ in first} & {f.__name__ for f in compiled})
    assert forward.forward_tiles.py_func in compiled
    assert not again, again
    # the setup loaded (here: compiled) once, and forward_tiles has no call of it
    setup = forward._forward_setup
    assert len(setup.signatures) == 1
    symbol = setup.overloads[setup.signatures[0]].fndesc.mangled_name
    ir = forward.forward_tiles.inspect_llvm(forward.forward_tiles.signatures[0])
    calls = [line for line in ir.splitlines() if "call" in line and symbol in line]
    assert not calls, calls
    assert "alwaysinline" in setup.inspect_llvm(setup.signatures[0])
"""


@pytest.mark.parametrize("work", ["gouraud_forward", "flat_forward"])
def test_helper_share_is_what_forward_tiles_calls(tmp_path, work):
    """In a fresh cache: after the helper's first share compiles, forward_tiles (its
    example, the narrow default-model specialization) compiles none of it again, and
    its LLVM IR has no call of _forward_setup (alwaysinline)."""
    run_child(_CHILD, tmp_path, _TEST_WORK=work)
