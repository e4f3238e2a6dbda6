"""The lighting equation of OpenGL 2.1, §2.14.1, for one point: the reference.

A slow, plain-Python function in the spec's own names, written from the spec text: what
every fast path computes (:mod:`phong.pipeline.light.lanes` and through it ``shade()``,
the image kernels and the GL layer), and the oracle the tests compare them with. Read
this first; each vectorised loop of the kernels names the line of it it computes.

The spec's notation: for points P1, P2, ``P1P2`` is the unit vector from P1 to P2 and
``||P1P2||`` their distance; ``x ⊙ y = max(x · y, 0)``; ``*`` multiplies colours
component-wise. With V the point being lit, n its unit normal, P_e = (0, 0, 0) the eye::

    c = e_cm + a_cm * a_cs
        + Σ_i att_i spot_i [ a_cm * a_cli
                           + (n ⊙ VP_pli) d_cm * d_cli
                           + f_i (n ⊙ ĥ_i)^s_rm s_cm * s_cli ]

    h_i    = VP_pli + VP_e  (local viewer, v_bs true)  or  VP_pli + (0, 0, 1)
    f_i    = 1 if n · VP_pli ≠ 0 (lit side, > 0) else 0
    att_i  = 1 / (k_0i + k_1i ||VP_pli|| + k_2i ||VP_pli||²) if P_pli's w ≠ 0, else 1
    spot_i = (P_pliV ⊙ ŝ_dli)^s_rli inside the cone (P_pliV · ŝ_dli ≥ cos c_rli),
             0 outside, 1 when c_rli = 180
    alpha  = the alpha of d_cm

A directional light (w = 0) shines from P_pli's xyz: VP_pli is that unit direction.
With GL_SEPARATE_SPECULAR_COLOR the specular sum is the secondary colour c_sec and c_pri
is the rest, each clamped to [0, 1]; else c = c_pri + c_sec is clamped once, at the end
(§2.14.6-§2.14.7). Two-sided lighting lights a back face with the back material and −n.
``0^0 = 1``. ``specular_model="phong"`` (not GL) replaces n ⊙ ĥ_i by R ⊙ VP_e with
R = 2 (n · VP_pli) n − VP_pli, the textbook Phong model.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["Lit", "lit_point", "unit"]


def unit(v) -> np.ndarray:
    """v / ||v||; a vector too short to have a direction (zero) stays zero."""
    v = np.asarray(v, float)
    r = math.sqrt(float(v @ v))
    return v / r if 0.0 < r < math.inf else np.zeros_like(v)


@dataclass(frozen=True)
class Lit:
    """The colours at one point (RGBA (4,) each): c (GL's one colour, clamped), c_pri and
    c_sec (the two colours of separate specular, clamped; c_sec = 0 without it), and the
    unclamped sums over the lights: emission e_cm, ambient (a_cm*a_cs + Σ att spot
    a_cm*a_cli), diffuse, specular (alpha of each = d_cm's)."""

    c: np.ndarray
    c_pri: np.ndarray
    c_sec: np.ndarray
    emission: np.ndarray
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray


def lit_point(V_point: Sequence[float], n: Sequence[float], lights, material, model,
              back: bool = False, back_material=None) -> Lit:
    """GL 2.1 §2.14.1 at the eye-space point ``V_point`` (3,) with normal ``n`` (3,), as given
    (GL does not normalise it). ``lights``: phong Lights in eye space; ``material``,
    ``back_material``: phong Materials (one colour each); ``model``: a LightModel; ``back``:
    the point is on a back face (used with two-sided lighting)."""
    V = np.asarray(V_point, float)
    n = np.asarray(n, float)
    if back and model.two_side:  # §2.14.1, two-sided lighting
        material = back_material if back_material is not None else material
        n = -n
    a_cm, d_cm, s_cm, e_cm = (np.asarray(x, float)[:3] for x in (
        material.ambient, material.diffuse, material.specular, material.emission))
    s_rm = float(material.shininess)
    a_cs = np.asarray(model.ambient, float)[:3]
    VP_e = unit(-V) if model.local_viewer else np.array([0.0, 0.0, 1.0])

    ambient = a_cm * a_cs
    diffuse = np.zeros(3)
    specular = np.zeros(3)
    for light in lights:
        P_pli = np.asarray(light.position, float)
        a_cli, d_cli, s_cli = (np.asarray(x, float)[:3] for x in (
            light.ambient, light.diffuse, light.specular))
        k_0i, k_1i, k_2i = (light.constant_attenuation, light.linear_attenuation,
                            light.quadratic_attenuation)
        s_dli, s_rli, c_rli = light.spot_direction, light.spot_exponent, light.spot_cutoff

        if P_pli[3] == 0.0:  # directional: from P_pli's xyz, no attenuation
            VP_pli = unit(P_pli[:3])
            att_i = 1.0
        else:
            q = P_pli[:3] / P_pli[3] - V
            d = math.sqrt(float(q @ q))  # ||VP_pli||
            VP_pli = unit(q)  # a light at the point itself: no direction
            att_i = 1.0 / (k_0i + k_1i * d + k_2i * d * d)

        if c_rli == 180.0:
            spot_i = 1.0
        else:
            P_pliV_dot_s = float(-VP_pli @ unit(s_dli))  # P_pliV = −VP_pli
            inside = P_pliV_dot_s >= math.cos(math.radians(c_rli))
            spot_i = max(P_pliV_dot_s, 0.0) ** s_rli if inside else 0.0

        n_dot_VP = float(n @ VP_pli)
        f_i = 1.0 if n_dot_VP > 0.0 else 0.0
        if model.specular_model == "blinn":
            h_i = VP_pli + VP_e
            n_dot_h = max(float(n @ unit(h_i)), 0.0)  # n ⊙ ĥ_i
        else:  # textbook Phong: R ⊙ VP_e
            R = 2.0 * n_dot_VP * n - VP_pli
            n_dot_h = max(float(R @ VP_e), 0.0)

        ambient = ambient + att_i * spot_i * (a_cm * a_cli)
        diffuse = diffuse + att_i * spot_i * max(n_dot_VP, 0.0) * (d_cm * d_cli)
        specular = specular + att_i * spot_i * f_i * n_dot_h ** s_rm * (s_cm * s_cli)

    alpha = float(np.asarray(material.diffuse, float)[3])
    alpha01 = min(max(alpha, 0.0), 1.0)
    if model.separate_specular:  # §2.14.6-7: c_pri and c_sec clamped apart, then summed
        c_pri = np.clip(e_cm + ambient + diffuse, 0.0, 1.0)
        c_sec = np.clip(specular, 0.0, 1.0)
        c = np.clip(c_pri + c_sec, 0.0, 1.0)
    else:
        c = c_pri = np.clip(e_cm + ambient + diffuse + specular, 0.0, 1.0)
        c_sec = np.zeros(3)

    def rgba(rgb, a=alpha):
        return np.array([*rgb, a])

    return Lit(c=rgba(c, alpha01), c_pri=rgba(c_pri, alpha01), c_sec=rgba(c_sec, 0.0),
               emission=rgba(e_cm), ambient=rgba(ambient), diffuse=rgba(diffuse),
               specular=rgba(specular))
