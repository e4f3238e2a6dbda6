"""Explain one pixel of a render: every input and term of the lighting equation there.

For a pixel of a :class:`phong.frame.Frame`, :func:`explain` gives the visible
triangle and its barycentrics, where the renderer evaluated the equation for
that shading mode, and for each light L, H (or R), N·L, N·H (or R·V),
attenuation, spot factor and the RGBA contribution of each term, then the sum
before and after clamping.

    flat      one evaluation at the triangle's eye-space centroid, face normal
    gouraud   one evaluation per vertex (vertex normal), each clamped, then the
              colours interpolated with the perspective-correct weights
    phong     one evaluation at the fragment: eye position and normal
              interpolated, the normal renormalized

The numbers are the renderer's own: the inputs come from
:mod:`phong.pipeline` (the same vertex stage, the same interpolation) and every
term from :func:`phong.lighting.shade` / :func:`~phong.lighting.sample_light`;
nothing here re-implements a term. ``Explanation.color`` equals the pixel the
renderer wrote (``Explanation.matches`` says so, tests/test_explain.py checks it).
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass

import numpy as np

from phong.frame import TERMS, Frame, to_rgba8
from phong.lighting import (
    PIXEL_PRECISION,
    Light,
    LightModel,
    Material,
    _unit,
    half_vector,
    reflect,
    sample_light,
    shade,
)
from phong.pipeline.raster import Fragments
from phong.pipeline.renderer import (
    eye_normals,
    flat_inputs,
    frame_fragments,
    interpolate,
    lit_positions,
    phong_inputs,
    vertex_stage,
)

__all__ = ["LightTerms", "LitPoint", "Explanation", "explain", "light_kind"]


def light_kind(light: Light) -> str:
    """'directional', 'point' or 'spot' ('directional spot' for a cone on a w = 0 light)."""
    if light.spot_cutoff == 180.0:
        return "directional" if light.is_directional else "point"
    return "directional spot" if light.is_directional else "spot"


@dataclass(frozen=True)
class LightTerms:
    """What light ``index`` contributes at one lit point (eye space; RGBA (4,) terms).

    ``S`` is H = normalize(L + V) for the Blinn model (GL) or R = 2(N·L)N − L
    for textbook Phong, and ``n_dot_s`` is N·H or R·V accordingly (unclamped).
    ``ambient``, ``diffuse`` and ``specular`` include att·spot; alpha = d_m alpha.
    """

    index: int
    kind: str
    L: np.ndarray
    distance: float
    attenuation: float
    spot: float
    n_dot_l: float
    S_name: str
    S: np.ndarray
    n_dot_s: float
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray


@dataclass(frozen=True)
class LitPoint:
    """One evaluation of the lighting equation: its inputs, per-light terms and sums (RGBA (4,)).

    ``n`` is the normal given to shade(); ``n_used`` the one the equation used
    (−n on a back face with two-sided lighting, where ``back`` is True and the
    back material applies). ``unclamped`` = emission + ambient + diffuse +
    specular (alpha = d_m alpha), summed from the stored float32 terms, so it
    agrees with shade()'s own sum to float32 rounding; ``primary`` /
    ``secondary`` / ``color`` are shade()'s, as :class:`phong.lighting.Shading`.
    """

    label: str
    P: np.ndarray
    n: np.ndarray
    n_used: np.ndarray
    back: bool
    V: np.ndarray
    emission: np.ndarray
    global_ambient: np.ndarray
    lights: tuple[LightTerms, ...]
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    unclamped: np.ndarray
    primary: np.ndarray
    secondary: np.ndarray
    color: np.ndarray


@dataclass(frozen=True)
class Explanation:
    """Why pixel (x, y) (image coordinates, row 0 = top) of a Frame has its colour.

    ``points`` are the lit points (1 for flat and phong, the 3 vertices for
    gouraud), combined with ``weights``. ``position`` / ``normal`` are the
    interpolated eye position and normal as that mode used them (gouraud: the
    interpolation of the vertex values, shown for reference only — Gouraud
    interpolates colours, not normals). ``before_clamp`` is the value clamped
    last (flat/phong: the sum of the terms, or primary + secondary with separate
    specular; gouraud: Σ b·primary + Σ b·secondary); ``color`` the result, and
    ``pixel`` what the Frame holds there.
    """

    x: int
    y: int
    shading: str
    triangle: int
    vertices: np.ndarray
    bary: np.ndarray
    depth: float
    front_facing: bool
    light_model: LightModel
    vertex_positions: np.ndarray
    vertex_normals: np.ndarray | None
    position: np.ndarray
    normal_interpolated: np.ndarray | None
    normal: np.ndarray
    points: tuple[LitPoint, ...]
    weights: np.ndarray
    terms: dict[str, np.ndarray]
    primary: np.ndarray
    secondary: np.ndarray
    before_clamp: np.ndarray
    color: np.ndarray
    pixel: np.ndarray
    texel: np.ndarray | None = None  # the texture's filtered texel (GL_MODULATE), if any

    @property
    def matches(self) -> bool:
        """True when the explained colour is exactly the pixel the renderer wrote."""
        return bool(np.array_equal(self.color, self.pixel))

    @property
    def rgba8(self) -> tuple[int, ...]:
        """The colour as stored in an RGBA8 image: round(c·255)."""
        return tuple(int(v) for v in to_rgba8(self.color))

    def to_dict(self) -> dict:
        """Plain JSON-ready data (lists and floats; an infinite distance is None)."""
        return _plain(dataclasses.asdict(self) | {"matches": self.matches, "rgba8": self.rgba8})

    def to_json(self, indent: int | None = 2) -> str:
        """:meth:`to_dict` as a JSON string."""
        return json.dumps(self.to_dict(), indent=indent)

    def table(self) -> str:
        """A readable multi-line report."""
        return _table(self)


# ---------------------------------------------------------------------------


def _lit_points(labels, P, n, back, lights, material, model, back_material,
                precision=np.float64) -> tuple[LitPoint, ...]:
    """Evaluate the equation at K points (P, n (K, 3); back (K,) bool), term by term, in
    ``precision`` (the renderer's: float32 per pixel, float64 elsewhere)."""
    kw = dict(back_material=back_material, back_facing=back, precision=precision)
    total = shade(P, n, lights, material, model, **kw)
    base = shade(P, n, (), material, model, **kw)  # emission + a_m·a_s, no lights
    no_global = dataclasses.replace(model, ambient=(0.0, 0.0, 0.0, 0.0))
    per_light = [shade(P, n, (lt,), material, no_global, **kw) for lt in lights]
    flip = back & model.two_side
    n_used = np.where(flip[:, None], -n, n)
    V = _unit(-P) if model.local_viewer else np.broadcast_to(np.array([0, 0, 1], P.dtype), P.shape)
    samples = [sample_light(lt, P) for lt in lights]

    out = []
    for k, label in enumerate(labels):
        terms = []
        for i, (lt, s, sh) in enumerate(zip(lights, samples, per_light, strict=True)):
            L = s.L[k]
            if model.specular_model == "blinn":
                S_name, S = "H", half_vector(L[None], V[k][None])[0]
                n_dot_s = float(np.sum(n_used[k] * S))
            else:
                S_name, S = "R", reflect(L[None], n_used[k][None])[0]
                n_dot_s = float(np.sum(S * V[k]))
            terms.append(LightTerms(
                index=i, kind=light_kind(lt), L=np.array(L), distance=float(s.distance[k]),
                attenuation=float(s.attenuation[k]), spot=float(s.spot[k]),
                n_dot_l=float(np.sum(n_used[k] * L)), S_name=S_name, S=S, n_dot_s=n_dot_s,
                ambient=sh.ambient[k], diffuse=sh.diffuse[k], specular=sh.specular[k]))
        # shade() sums in its precision and stores float32 terms: this sum of the stored
        # terms agrees with its clamped colour to float32 rounding.
        unclamped = sum(getattr(total, t)[k].astype(np.float64)
                        for t in ("emission", "ambient", "diffuse", "specular"))
        unclamped[3] = total.diffuse[k, 3]
        out.append(LitPoint(
            label=label, P=P[k], n=n[k], n_used=n_used[k], back=bool(flip[k]), V=np.array(V[k]),
            emission=total.emission[k], global_ambient=base.ambient[k], lights=tuple(terms),
            ambient=total.ambient[k], diffuse=total.diffuse[k], specular=total.specular[k],
            unclamped=unclamped, primary=total.primary[k], secondary=total.secondary[k],
            color=total.color[k]))
    return tuple(out)


def explain(frame: Frame, x: int, y: int) -> Explanation:
    """Explain pixel (x, y) of ``frame`` (image coordinates, row 0 = top); see the module docstring."""
    info = frame.info
    for key in ("mesh", "modelview", "projection", "eye_lights", "material", "light_model", "shading"):
        if key not in info:
            raise ValueError(f"frame must come from phong.pipeline.Renderer.render; its info lacks {key!r}")
    frags = frame_fragments(frame, [(x, y)])
    mesh = info["mesh"]
    t = int(frags.tri[0])
    verts = mesh.triangles[t]
    bary = frags.bary[0]
    front = bool(frags.front_facing[t])
    back = np.array([not front])
    model: LightModel = info["light_model"]
    lights = tuple(info["eye_lights"])
    material: Material = info["material"]
    back_material: Material | None = info.get("back_material")
    shading = info["shading"]

    P_eye, _ = vertex_stage(mesh, info["modelview"], info["projection"])
    local = Fragments(pixel=frags.pixel, tri=np.zeros(1, np.int64), bary=frags.bary,
                      depth=frags.depth, front_facing=np.array([front]))
    tri0 = np.array([[0, 1, 2]])
    vP = P_eye[verts]
    vN = None
    n_interp = None
    if shading == "flat":
        centroid, n = flat_inputs(P_eye, mesh.triangles[[t]])
        points = _lit_points(["centroid"], centroid, n, back, lights, material, model, back_material)
        position, normal, weights = centroid[0], n[0], np.ones(1)
        p = points[0]
        primary, secondary = p.primary, p.secondary
    else:
        vN = eye_normals(mesh, info["modelview"], info.get("normal_weights", "angle"))[verts]
        P_frag, n_interp, n = phong_inputs(vP, vN, tri0, local)
        position = P_frag[0]
        if shading == "gouraud":
            labels = [f"vertex {int(v)}" for v in verts]
            vP = lit_positions(mesh, info["modelview"], verts)  # float64, as lit there
            points = _lit_points(labels, vP, vN, np.repeat(back, 3), lights, material, model,
                                 back_material)
            normal, weights = _unit(n_interp)[0], bary
            primary = interpolate(local, tri0, np.stack([q.primary for q in points]))[0]
            secondary = interpolate(local, tri0, np.stack([q.secondary for q in points]))[0]
        else:
            points = _lit_points(["fragment"], P_frag, n, back, lights, material, model,
                                 back_material, PIXEL_PRECISION)
            normal, weights = n[0], np.ones(1)
            p = points[0]
            primary, secondary = p.primary, p.secondary
        n_interp = n_interp[0]

    if shading == "gouraud":
        terms = {name: interpolate(local, tri0, np.stack([getattr(q, name) for q in points]))[0]
                 for name in TERMS}
        before = primary + secondary
        color = np.clip(before, 0.0, 1.0)
    else:
        p = points[0]
        terms = {name: getattr(p, name) for name in TERMS}
        before = primary + secondary if model.separate_specular else p.unclamped
        color = p.color
        if shading == "flat" and model.separate_specular:  # (the float32 colour sum)
            color = np.clip(np.float32(primary) + np.float32(secondary), 0.0, 1.0)
    texel = None
    if info.get("texture") is not None:  # texturing (§3.8, GL_MODULATE), then the colour sum
        from phong.pipeline.texturing import modulate

        texel = info["texels"]()[y, x]
        prim = np.asarray(primary, np.float32)[None]
        sec = (np.asarray(secondary, np.float32) if model.separate_specular
               else np.zeros(4, np.float32))[None]
        before = prim[0] * texel + sec[0]
        color = modulate(prim, sec, texel[None], info["texture"].stage)[0]
    # The colour buffer and term images are float32: the value written is the result
    # rounded to that (flat shading evaluates the equation in float64).
    color = np.asarray(color, dtype=frame.color.dtype)
    terms = {name: np.asarray(v, dtype=frame.color.dtype) for name, v in terms.items()}
    return Explanation(
        x=int(x), y=int(y), shading=shading, triangle=t, vertices=np.array(verts), bary=bary,
        depth=float(frags.depth[0]), front_facing=front, light_model=model, vertex_positions=vP,
        vertex_normals=vN, position=position, normal_interpolated=n_interp, normal=normal,
        points=points, weights=np.asarray(weights), terms=terms, primary=primary,
        secondary=secondary, before_clamp=before, color=color, pixel=frame.color[y, x],
        texel=texel)


# ---------------------------------------------------------------------------
# Output: plain data for JSON, and the readable table.


def _plain(obj):
    if isinstance(obj, dict):
        return {k: _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _plain(obj.tolist())
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, (np.integer, np.bool_)):
        return obj.item()
    if isinstance(obj, (Light, Material)):
        return _plain({f.name: getattr(obj, f.name) for f in dataclasses.fields(obj) if f.init})
    return obj


def _v(a, digits: int = 4) -> str:
    return "(" + ", ".join(f"{float(x):.{digits}f}" for x in np.asarray(a).ravel()) + ")"


def _f(x: float, digits: int = 4) -> str:
    return "inf" if not math.isfinite(x) else f"{x:.{digits}f}"


_MODES = {
    "flat": "flat: lit once per triangle, at its eye-space centroid with the face normal",
    "gouraud": "Gouraud: lit at the 3 vertices, each colour clamped, then interpolated",
    "phong": "Phong: eye position and normal interpolated, n renormalized, lit per pixel",
}


def _point_lines(p: LitPoint, model: LightModel) -> list[str]:
    viewer = "local viewer: V = normalize(-P)" if model.local_viewer else "infinite viewer"
    side = "back face: back material, -n" if p.back else "front material"
    lines = [f"  lit point {p.label}: P = {_v(p.P)}  n = {_v(p.n_used)}  ({side})",
             f"    V = {_v(p.V)} ({viewer})"]
    spec = "N.H" if model.specular_model == "blinn" else "R.V"
    for lt in p.lights:
        lines.append(
            f"    light {lt.index} ({lt.kind}): L = {_v(lt.L)}  {lt.S_name} = {_v(lt.S)}  "
            f"N.L = {_f(lt.n_dot_l)}  {spec} = {_f(lt.n_dot_s)}  d = {_f(lt.distance)}  "
            f"att = {_f(lt.attenuation)}  spot = {_f(lt.spot)}")
        for name in ("ambient", "diffuse", "specular"):
            lines.append(f"      {name:<9} {_v(getattr(lt, name))}")
    lines += [
        f"    emission e_m             {_v(p.emission)}",
        f"    global ambient a_m*a_s   {_v(p.global_ambient)}",
        f"    ambient (all)            {_v(p.ambient)}",
        f"    diffuse (all)            {_v(p.diffuse)}",
        f"    specular (all)           {_v(p.specular)}",
        f"    sum before clamping      {_v(p.unclamped)}",
    ]
    if model.separate_specular:
        lines += [f"    primary  clamp(e+a+d)    {_v(p.primary)}",
                  f"    secondary clamp(s)       {_v(p.secondary)}"]
    lines.append(f"    clamped                  {_v(p.color)}")
    return lines


def _table(e: Explanation) -> str:
    m = e.light_model
    flags = [f"specular model {m.specular_model}", "local viewer" if m.local_viewer else "infinite viewer"]
    if m.two_side:
        flags.append("two-sided")
    if m.separate_specular:
        flags.append("separate specular")
    lines = [
        f"pixel ({e.x}, {e.y}) (row 0 = top): {_MODES[e.shading]}",
        f"  {', '.join(flags)}; all vectors in eye space (eye at the origin looking down -z)",
        f"triangle {e.triangle} ({'front' if e.front_facing else 'back'} facing), "
        f"vertices {', '.join(str(int(v)) for v in e.vertices)}, "
        f"barycentrics {_v(e.bary)}, depth {e.depth:.6f}",
    ]
    for k, v in enumerate(e.vertices):
        nrm = f"  n = {_v(e.vertex_normals[k])}" if e.vertex_normals is not None else ""
        lines.append(f"  vertex {int(v)}: P = {_v(e.vertex_positions[k])}{nrm}")
    if e.shading == "flat":
        lines.append(f"centroid P = {_v(e.position)}  face normal n = {_v(e.normal)}")
    elif e.shading == "phong":
        lines.append(f"interpolated P = {_v(e.position)}  sum b.n = {_v(e.normal_interpolated)} "
                     f"(|.| = {np.linalg.norm(e.normal_interpolated):.4f})  "
                     f"renormalized n = {_v(e.normal)}")
    else:
        lines.append(f"(for reference: interpolated P = {_v(e.position)}, "
                     f"normalize(sum b.n) = {_v(e.normal)}; Gouraud interpolates colours)")
    for p in e.points:
        lines += _point_lines(p, m)
    if e.shading == "gouraud":
        lines.append(f"interpolation with weights b = {_v(e.weights)}:")
        lines.append(f"  sum b.primary              {_v(e.primary)}")
        if m.separate_specular:
            lines.append(f"  sum b.secondary            {_v(e.secondary)}")
        for name in TERMS:
            lines.append(f"  sum b.{name:<21}{_v(e.terms[name])}")
    if e.texel is not None:
        lines.append(f"texel (GL_MODULATE)         {_v(e.texel)}  -> clamp(primary * texel)"
                     + (" + secondary" if m.separate_specular else ""))
    lines += [
        f"sum before the final clamp  {_v(e.before_clamp)}",
        f"colour (clamped)            {_v(e.color)}  rgba8 {e.rgba8}",
        f"pixel written               {_v(e.pixel)}  "
        + ("(matches)" if e.matches else "(DIFFERS: please report this as a bug)"),
    ]
    return "\n".join(lines)
