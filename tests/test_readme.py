"""The README's Python examples run as written and give what the text says."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

README = Path(__file__).resolve().parents[1] / "README.md"


def _blocks():
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def test_readme_examples_run(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    blocks = _blocks()
    assert len(blocks) >= 2
    ns: dict = {}
    exec(compile(blocks[0], "README-1", "exec"), ns)
    assert ns["frame"].rgba8.shape == (256, 256, 4)
    for name in ("sphere.png", "sphere_ambient.png", "sphere_diffuse.png", "sphere_specular.png",
                 "sphere_emission.png"):
        assert (tmp_path / name).exists()
    ns = {}
    exec(compile(blocks[1], "README-2", "exec"), ns)
    rgba = ns["rgba"]
    assert rgba.shape == (256, 256, 4) and rgba.dtype == np.uint8
    # The teapot is drawn and lit in the middle; the corner is the clear colour (black).
    assert rgba[128, 128, :3].max() > 30 and not rgba[0, 0, :3].any()
