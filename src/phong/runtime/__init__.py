"""Compile-time and run-time machinery of the kernels, no stage of the pipeline:

- :mod:`phong.runtime.jit`: the Numba options of helpers and the scalar intrinsics;
- :mod:`phong.runtime.threads`: the worker threads that run nogil kernels on shares;
- :mod:`phong.runtime.warmup`: the cold-cache compile helper process.

Imports nothing else of phong (an import-linter contract in pyproject.toml).
"""
