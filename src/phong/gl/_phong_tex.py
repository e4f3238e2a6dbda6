"""Texturing under GL_PHONG_WIN (phong's per-pixel lighting, GL_WIN_phong_shading).

A GL_PHONG_WIN draw keeps the visibility path: each pixel's winning fragment is lit
per pixel (phong.pipeline.renderer.phong_fragment_colors). With one 2D texture unit on,
the winner is then textured as GL_SMOOTH's fragments are (GL 2.1 §3.8.13, §3.9): the
texel at its (s/q, t/q) — the ordered path's sampler and level of detail
(phong.pipeline.texturing.texels) — through the texture environment (Table 3.22) on the
clamped lit primary colour, then the clamped secondary colour added (the colour sum),
clamped. The environment is the ordered path's float32 arithmetic (fragment._texenv,
v_decal) written with NumPy float32 operations, which round the same way.
"""

from __future__ import annotations

import numpy as np

from phong.pipeline import fragment
from phong.pipeline import texturing as _texturing

_F32 = np.float32


def supported(texture) -> bool:
    """One 2D texture (not a unit tuple, cube map, 1D or 3D texture, nor GL_COMBINE)."""
    return (isinstance(texture, fragment.Texture2D) and texture.dim == 2
            and texture.env != "combine")


def _env(mode: str, base: str, cf: np.ndarray, ct: np.ndarray, cc: np.ndarray) -> np.ndarray:
    """Table 3.22 on (F, 4) float32 fragment colours cf and texels ct (constant cc (4,)),
    clamped: fragment._texenv channel by channel, DECAL of RGBA as fragment.v_decal."""
    one = _F32(1)
    has_c = base != "alpha"
    has_a = base in ("alpha", "luminance_alpha", "intensity", "rgba")
    out = cf.copy()
    for c in range(4):
        alpha = c == 3
        if alpha and not has_a or not alpha and not has_c:
            continue
        f, t, k = cf[:, c], ct[:, c], cc[c]
        if mode == "modulate":
            v = f * t
        elif mode == "decal":
            if alpha or base not in ("rgb", "rgba"):
                continue
            v = f * (one - ct[:, 3]) + t * ct[:, 3] if base == "rgba" else t
        elif mode == "blend":
            v = f * (one - t) + k * t if (not alpha or base == "intensity") else f * t
        elif mode == "replace":
            v = t
        else:   # add
            v = f + t if (not alpha or base == "intensity") else f * t
        out[:, c] = np.clip(v, _F32(0), one)
    return out


def textured(vis, triangles: np.ndarray, texcoord: np.ndarray, texture, pixel: np.ndarray,
             primary: np.ndarray, secondary: np.ndarray | None) -> np.ndarray:
    """(F, 4) float32: the winners at ``pixel`` of ``vis`` textured — primary (F, 4) and
    secondary (F, 4) or None the clamped lit colours, texcoord (V, 4) (s, t, r, q) per
    vertex after the texture matrix."""
    tex = _texturing.texels(vis, triangles, texcoord, texture)[pixel]
    cc = np.asarray(texture.env_color, _F32)
    out = _env(texture.env, texture.base, np.asarray(primary, _F32), tex, cc)
    if secondary is not None:
        out = np.clip(out + np.asarray(secondary, _F32), _F32(0), _F32(1))
    return out
