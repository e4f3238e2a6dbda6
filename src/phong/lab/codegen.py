"""The lab's state as code: a PyOpenGL + GLUT program in the lecture's API, and a phong snippet.

The program sets exactly what the lab's render uses: the camera's view and projection
matrices loaded as the core computed them (``glLoadMatrixd``; the ``gluLookAt`` /
``gluPerspective`` call they equal is in a comment: libGLU computes in float, the core in
double), the lights with ``glLightfv`` under the view matrix (world space, as
``phong render --light``; GL stores their eye-space position and direction as float32,
and so does the core's renderer), the material with ``glMaterialfv``, the light model with
``glLightModel*``. The values the lab hands the core are float32 numbers already
(:func:`phong.lab.state.f32`), so GL's float storage of them changes nothing.

The mesh goes in **eye space**, drawn with an identity modelview after the lights, as
phong computes it, so that GL transforms, lights and rasterizes the very numbers phong
does: smooth shading (:func:`smooth_geometry`) the eye positions M·v in double and the
unit eye normals; flat shading (:func:`flat_geometry`) each triangle as a fan of three
around its eye-space centroid, the last vertex of each (GL_FLAT's provoking vertex)
carrying the face normal, or whole and unlit in phong's colour where fans would not give
phong's pixels. Where GL has no equivalent, the program says so (:func:`exactness`):
Phong's R·V is not a GL specular model. docs/LAB.md: why each is exact, and what was
measured.
"""

from __future__ import annotations

import base64
import zlib
from dataclasses import dataclass

import numpy as np

from phong.lab.state import LabState

_SHADE_MODEL = {"flat": "GL_FLAT", "gouraud": "GL_SMOOTH", "phong": "GL_PHONG_WIN"}


def exactness(state: LabState) -> dict:
    """Whether ``phong run`` of the program gives the lab's image bit for bit, and if not why."""
    reasons = []
    if state.light_model.specular_model == "phong":
        reasons.append("Phong R·V is not a GL specular model: the program uses GL's Blinn N·H")
    return {"exact": not reasons, "reasons": reasons}


def _arr(a: np.ndarray) -> str:
    """A NumPy array as a compact literal the program decodes: zlib + base64 of its bytes."""
    a = np.ascontiguousarray(a)
    data = base64.b64encode(zlib.compress(a.tobytes(), 9)).decode()
    lines = [data[i:i + 100] for i in range(0, len(data), 100)]
    body = "\n".join(f'    "{line}"' for line in lines)
    return f'_array("{a.dtype.str}", {a.shape!r}, (\n{body}\n))'


def _v(t) -> str:
    return "(" + ", ".join(repr(float(x)) for x in t) + ")"


def smooth_geometry(state: LabState, scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Smooth shading's mesh as the program gives it to GL, in eye space (drawn with an
    identity modelview), so that GL lights, interpolates and rasterizes the very numbers
    phong does: vertices (V, 3) float64, normals (V, 3) float32, triangles (T, 3) uint32.

    The vertices are the eye positions M·v before their rounding to float32, from which
    the core computes the clip coordinates and at which Gouraud lights a vertex
    (``renderer._EyeSpace.lit``); GL's identity modelview and projection give the same
    clip coordinates and light the same positions, and GL_PHONG_WIN rounds them to
    float32 as the core's Phong pixels do (``resolve.fragments.position_normal``). The
    normals are the core's unit eye normals (``renderer.eye_normals``: the mesh's own, else
    the lab's vertex normals, through the inverse-transpose, normalized, float32): GL's
    inverse-transpose of the identity leaves them as they are (GL_NORMALIZE is off)."""
    from phong.pipeline import vertex
    from phong.pipeline.renderer import eye_normals

    mesh, camera = scene.mesh, scene.camera
    w, h = state.size
    modelview = camera.view @ np.eye(4)  # the renderer's (no model matrix)
    eye64, _ = vertex.positions(mesh.vertices, modelview, camera.projection_for(w, h), clip=False,
                                eye_dtype=np.float64)
    N = eye_normals(mesh, modelview, state.normals)
    return eye64, N, np.asarray(mesh.triangles, np.uint32)


@dataclass(frozen=True)
class FlatGeometry:
    """Flat shading's mesh for GL, in eye space (see :func:`flat_geometry`).

    ``vertices``, ``normals`` (4K, 3) float64 and ``triangles`` (3K, 3) uint32: the K mesh
    triangles ``fans`` (K,) as fans around their centroids; ``thin_vertices`` (3J, 3) float64
    and ``thin_colors`` (3J, 4) float32: the J mesh triangles ``thin`` (J,) drawn unlit with
    the colour phong lit them with."""

    vertices: np.ndarray
    normals: np.ndarray
    triangles: np.ndarray
    thin_vertices: np.ndarray
    thin_colors: np.ndarray
    fans: np.ndarray
    thin: np.ndarray


def _area2(X: np.ndarray, Y: np.ndarray, a, b, c) -> np.ndarray:
    """Twice the signed fixed-point area of triangles (a, b, c) (index arrays), exact int64."""
    return (X[b] - X[a]) * (Y[c] - Y[a]) - (X[c] - X[a]) * (Y[b] - Y[a])


def _gl_winners(verts: np.ndarray, tris: np.ndarray, owner: np.ndarray, projection: np.ndarray,
                size: tuple[int, int], cull: str) -> np.ndarray:
    """The mesh triangle GL draws at each pixel (H·W,) (row 0 = bottom, −1 none) for the
    eye-space triangles ``tris`` of ``verts`` (drawn in this order, identity modelview),
    ``owner`` (len(tris),): the mesh triangle each belongs to. phong.gl's own arithmetic:
    its transform (vertex.homogeneous) and its rasterizer call (gl._context.flush)."""
    from phong.pipeline import vertex
    from phong.pipeline.raster import RasterTarget, rasterize

    w, h = size
    obj = np.concatenate([verts, np.ones((len(verts), 1))], axis=1)[tris.ravel()]
    clip = vertex.homogeneous(obj, np.eye(4), projection)[1]
    target = RasterTarget(w, h)
    target.clear_depth(1.0)
    frags = rasterize(target, clip, np.arange(clip.shape[0]).reshape(-1, 3), viewport=(0, 0, w, h),
                      cull=cull, depth_func="less")
    out = np.full(w * h, -1, np.int64)
    out[frags.pixel] = owner[frags.tri]
    return out


def flat_geometry(state: LabState, scene) -> FlatGeometry:
    """The flat mesh as the program gives it to GL, in eye space (drawn with an identity
    modelview), so that GL lights the very numbers phong lights.

    Phong lights a flat triangle once, at its eye-space centroid with its unit face normal
    (``renderer.flat_inputs`` of the float32 eye positions); GL_FLAT gives a triangle the
    colour of its last vertex (GL 2.1 §2.14.7). So each triangle is drawn as a fan of three
    around its centroid, the last vertex of each, carrying the face normal: the core's own
    centroid and normal. The corners are the eye positions before their rounding to
    float32, from which the core computes the clip coordinates: GL's projection of them
    gives the same clip coordinates, hence the same outer edges, and the fill rule shares
    the inner ones, when the centroid's window position on the 1/256-pixel grid lies in
    the triangle's. The fans' depth planes go through the same points as the triangle's,
    but are fitted through the centroid's own window depth: equal to the ulp, not to the
    bit. So some triangles are drawn whole instead, unlit, in the colour phong lit them
    with (the thin_* arrays): one so thin that its centroid falls outside it on the grid
    (the fans would cover other pixels), one that needs clipping (a corner outside the view
    volume: the fans would be clipped apart), and one whose fans change which triangle GL
    draws at some pixel (their depth an ulp off the triangle's, where two surfaces meet):
    the fans and whole triangles are rasterized as phong.gl rasterizes them
    (:func:`_gl_winners`) and compared with phong's own image, pixel by pixel, until they
    agree. One the grid flattens to no area, which phong does not draw, is left out."""
    from phong.pipeline import Renderer, vertex
    from phong.pipeline.light import shade
    from phong.pipeline.raster.core import window_vertices
    from phong.pipeline.renderer import color_sum, flat_inputs

    mesh, camera = scene.mesh, scene.camera
    w, h = state.size
    modelview = camera.view @ np.eye(4)  # the renderer's (no model matrix)
    projection = camera.projection_for(w, h)
    t = np.asarray(mesh.triangles, np.int64)
    K = len(t)
    P_eye, _ = vertex.positions(mesh.vertices, modelview, projection, clip=False)
    eye64, _ = vertex.positions(mesh.vertices, modelview, projection, clip=False,
                                eye_dtype=np.float64)
    centroid, n = flat_inputs(P_eye, t)
    # Where GL puts corners and centroids on the grid: its own projection (identity
    # modelview), then the rasterizer's snapping.
    ones = np.ones((len(eye64) + K, 1))
    obj = np.concatenate([np.concatenate([eye64, centroid]), ones], axis=1)
    win, outcode = window_vertices(vertex.homogeneous(obj, np.eye(4), projection)[1], (0, 0, w, h))
    X, Y = win[:, 0].astype(np.int64), win[:, 1].astype(np.int64)
    inside = (outcode == 0) & (win[:, 3] > 0)
    g = len(eye64) + np.arange(K)
    a, b, c = t[:, 0], t[:, 1], t[:, 2]
    A = _area2(X, Y, a, b, c)
    subs = np.stack([_area2(X, Y, a, b, g), _area2(X, Y, b, c, g), _area2(X, Y, c, a, g)], axis=1)
    corners_in = inside[a] & inside[b] & inside[c]
    snapped = corners_in & inside[g]
    empty = snapped & (A == 0)
    whole = ~empty & (~snapped | (subs * np.sign(A)[:, None] < 0).any(axis=1))

    # phong's own image of the state: which triangle it draws where, and their facing
    frame = Renderer(w, h).render(mesh, scene.lights, scene.material, camera=camera, shading="flat",
                                  light_model=scene.light_model, back_material=state.materials()[1],
                                  cull=state.cull, normal_weights=state.normals, terms=False)
    mine = frame.triangle[::-1].ravel()   # GL orientation, row 0 = bottom
    front_facing = frame.info["front_facing"]
    fan = np.array([[0, 1, 3], [1, 2, 3], [2, 0, 3]], np.uint32)
    while True:
        fan_t, whole_t = np.flatnonzero(~(empty | whole)), np.flatnonzero(whole)
        verts = np.concatenate([eye64[t[fan_t]], centroid[fan_t, None]], axis=1).reshape(-1, 3)
        base = 4 * np.arange(len(fan_t), dtype=np.uint32)[:, None]
        tris = (base[:, None, :] + fan[None]).reshape(-1, 3)
        allv = np.concatenate([verts, eye64[t[whole_t]].reshape(-1, 3)])
        solo = len(verts) + np.arange(3 * len(whole_t), dtype=np.uint32).reshape(-1, 3)
        allt = np.concatenate([tris, solo])
        owner = np.concatenate([np.repeat(fan_t, 3), whole_t])
        gl = _gl_winners(allv, allt, owner, projection, (w, h), state.cull)
        off = gl != mine
        if not off.any():
            break
        involved = np.union1d(gl[off], mine[off])
        involved = involved[(involved >= 0)]
        involved = involved[~whole[involved]]
        if involved.size == 0:  # (all of them drawn whole already: as phong draws them)
            raise AssertionError("the flat program's triangles do not give phong's image")
        whole[involved] = True
    colors = np.empty((0, 4), np.float32)
    if whole_t.size:  # lit as renderer._Scene.triangle_colors lights them
        front_m, back = state.materials()
        lights = [lt.transformed(camera.view, stored=np.float32) for lt in scene.lights]
        sh = shade(centroid[whole_t], n[whole_t], lights, front_m, scene.light_model,
                   back_material=back, back_facing=~front_facing[whole_t], terms=False,
                   precision=np.float64)
        col = color_sum(sh) if scene.light_model.separate_specular else sh.color
        colors = np.repeat(np.asarray(col, np.float32), 3, axis=0)
    return FlatGeometry(verts, np.repeat(n[fan_t], 4, axis=0), tris,
                        eye64[t[whole_t]].reshape(-1, 3), colors, fan_t, whole_t)


def pyopengl_program(state: LabState, mesh) -> str:
    """A runnable PyOpenGL + GLUT program drawing ``state`` (``python prog.py`` or ``phong run``)."""
    scene = state.scene(mesh)
    w, h = state.size
    view = scene.camera.view
    proj = scene.camera.projection_for(w, h)
    lo, hi = mesh.bounds
    eye = state.eye(mesh)
    centre = (lo + hi) / 2
    cam = scene.camera
    flat = state.shading == "flat"
    if flat:
        geo = flat_geometry(state, scene)
        V, N, T = geo.vertices, geo.normals, geo.triangles
    else:
        V, N, T = smooth_geometry(state, scene)
    lm = scene.light_model
    ex = exactness(state)
    out = []
    add = out.append
    add('"""The phong lab\'s state as a PyOpenGL + GLUT program (GL 2.1 fixed-function lighting).')
    add("")
    add("Run it with real OpenGL (`python lab_program.py`) or headless with phong")
    add("(`phong run lab_program.py -o lab.png`), which gives the lab's image bit for bit")
    if ex["exact"]:
        add("for this state.")
    else:
        add("except where this state asks for what GL does not have:")
        for r in ex["reasons"]:
            add(f"  - {r}.")
    add('"""')
    add("")
    add("import base64")
    add("import zlib")
    add("")
    add("import numpy as np")
    add("from OpenGL.GL import *")
    add("from OpenGL.GLU import *")
    add("from OpenGL.GLUT import *")
    if state.shading == "phong":
        add("")
        add("try:  # per-pixel Phong shading: the GL_WIN_phong_shading extension")
        add("    GL_PHONG_WIN")
        add("except NameError:")
        add("    from OpenGL.GL.WIN.phong_shading import GL_PHONG_WIN")
    add("")
    add(f"WIDTH, HEIGHT = {w}, {h}")
    add("")
    add("# The camera, as phong computed it in double precision. It equals")
    add(f"#   gluPerspective({cam.fovy!r}, {w}/{h}, {cam.near!r}, {cam.far!r})")
    add(f"#   gluLookAt(*{_v(eye)}, *{_v(centre)}, 0, 1, 0)")
    add("# up to libGLU's float arithmetic.")
    add(f"PROJECTION = {_v(proj.T.ravel())}  # column-major, as glLoadMatrixd reads it")
    add(f"VIEW = {_v(view.T.ravel())}")
    add("")
    add("")
    add("def _array(dtype, shape, chunks):")
    add("    return np.frombuffer(zlib.decompress(base64.b64decode(''.join(chunks))),")
    add("                         dtype=np.dtype(dtype)).reshape(shape)")
    add("")
    add("")
    label = mesh.name or state.mesh.source
    if flat:
        add(f"# The mesh ({label}) for flat shading, in eye space: {len(T) // 3} triangles, each drawn")
        add("# as three around its centroid, the last vertex of each (GL_FLAT's provoking vertex),")
        add("# which carries the face normal. Eye space, because phong lights a flat triangle at")
        add("# its eye-space centroid with its eye-space face normal: given here as phong computed")
        add("# them and drawn with an identity modelview, GL lights the centroid with the same")
        add("# numbers (its own transform of an object-space centroid and normal would round")
        add("# differently and could move a pixel by one level). The corners are VIEW times the")
        add("# mesh's vertices, in double precision.")
        left_out = len(mesh.triangles) - geo.fans.size - geo.thin.size
        if left_out:
            add(f"# ({left_out} triangle(s) that GL's grid of 1/256 pixel flattens to no area are left out:")
            add("# neither phong nor GL draws them.)")
    else:
        add(f"# The mesh ({label}: {len(V)} vertices, {len(T)} triangles), in eye space: the")
        add("# vertices are VIEW times the mesh's, in double precision, and the normals the unit")
        add("# eye-space normals phong lights with (float32), drawn with an identity modelview.")
        add("# So GL transforms, lights and interpolates the very numbers phong does (its own")
        add("# transform of the object-space mesh would round differently and could move a")
        add("# pixel by one level).")
    add(f"VERTICES = {_arr(V)}")
    add(f"NORMALS = {_arr(N)}")
    add(f"TRIANGLES = {_arr(T)}")
    thin = flat and len(geo.thin_vertices) > 0
    if thin:
        add("")
        add(f"# {len(geo.thin_vertices) // 3} triangle(s) too thin to split at the centroid: on GL's grid")
        add("# of 1/256 pixel the centroid falls outside, and the three would cover other pixels.")
        add("# Each is drawn whole and unlit, in the colour phong lit it with (at its centroid).")
        add(f"THIN_VERTICES = {_arr(geo.thin_vertices)}")
        add(f"THIN_COLORS = {_arr(geo.thin_colors)}")
    add("")
    add("")
    add("def init():")
    add(f"    glClearColor(*{_v((*state.background, 1.0))})")
    add("    glEnable(GL_DEPTH_TEST)")
    if state.cull != "none":
        add("    glEnable(GL_CULL_FACE)")
        add(f"    glCullFace({'GL_BACK' if state.cull == 'back' else 'GL_FRONT'})")
    add("    glEnable(GL_LIGHTING)")
    add(f"    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {_v(lm.ambient)})")
    add(f"    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, {'GL_TRUE' if lm.local_viewer else 'GL_FALSE'})")
    add(f"    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, {'GL_TRUE' if lm.two_side else 'GL_FALSE'})")
    add("    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, "
        + ("GL_SEPARATE_SPECULAR_COLOR)" if lm.separate_specular else "GL_SINGLE_COLOR)"))
    if lm.specular_model == "phong":
        add("    # (the lab uses Phong's R·V; GL has only Blinn's N·H)")
    mats = [("GL_FRONT_AND_BACK", state.material.core())] if state.back_material is None else [
        ("GL_FRONT", state.material.core()), ("GL_BACK", state.back_material.core())]
    for face, m in mats:
        add(f"    glMaterialfv({face}, GL_AMBIENT, {_v(m.ambient)})")
        add(f"    glMaterialfv({face}, GL_DIFFUSE, {_v(m.diffuse)})")
        add(f"    glMaterialfv({face}, GL_SPECULAR, {_v(m.specular)})")
        add(f"    glMaterialfv({face}, GL_EMISSION, {_v(m.emission)})")
        add(f"    glMaterialf({face}, GL_SHININESS, {m.shininess!r})")
    add(f"    glShadeModel({_SHADE_MODEL[state.shading]})"
        + ("  # each triangle's colour: its last vertex's, the centroid" if flat else ""))
    add("    glEnableClientState(GL_VERTEX_ARRAY)")
    add("    glEnableClientState(GL_NORMAL_ARRAY)")
    add("")
    add("")
    add("def display():")
    add("    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)")
    add("    glMatrixMode(GL_PROJECTION)")
    add("    glLoadMatrixd(PROJECTION)")
    add("    glMatrixMode(GL_MODELVIEW)")
    add("    glLoadMatrixd(VIEW)")
    add("    # Lights in world space: glLightfv takes them through the modelview (= VIEW) now.")
    for i, (lab, lt) in enumerate(zip(state.lights, scene.lights, strict=True)):
        L = f"GL_LIGHT{i}"
        add(f"    glEnable({L})  # {lab.kind}")
        add(f"    glLightfv({L}, GL_POSITION, {_v(lt.position)})")
        add(f"    glLightfv({L}, GL_AMBIENT, {_v(lt.ambient)})")
        add(f"    glLightfv({L}, GL_DIFFUSE, {_v(lt.diffuse)})")
        add(f"    glLightfv({L}, GL_SPECULAR, {_v(lt.specular)})")
        if lab.kind != "directional":
            add(f"    glLightf({L}, GL_CONSTANT_ATTENUATION, {lt.constant_attenuation!r})")
            add(f"    glLightf({L}, GL_LINEAR_ATTENUATION, {lt.linear_attenuation!r})")
            add(f"    glLightf({L}, GL_QUADRATIC_ATTENUATION, {lt.quadratic_attenuation!r})")
        if lab.kind == "spot":
            add(f"    glLightfv({L}, GL_SPOT_DIRECTION, {_v(lt.spot_direction)})")
            add(f"    glLightf({L}, GL_SPOT_CUTOFF, {lt.spot_cutoff!r})")
            add(f"    glLightf({L}, GL_SPOT_EXPONENT, {lt.spot_exponent!r})")
    add("    glLoadIdentity()  # the mesh is in eye space already (see VERTICES)")
    add("    glVertexPointer(3, GL_DOUBLE, 0, VERTICES)")
    add(f"    glNormalPointer({'GL_DOUBLE' if flat else 'GL_FLOAT'}, 0, NORMALS)")
    add("    glDrawElements(GL_TRIANGLES, TRIANGLES.size, GL_UNSIGNED_INT, TRIANGLES)")
    if thin:
        add("    glDisable(GL_LIGHTING)  # the thin triangles: their colours as phong lit them")
        add("    glDisableClientState(GL_NORMAL_ARRAY)")
        add("    glEnableClientState(GL_COLOR_ARRAY)")
        add("    glVertexPointer(3, GL_DOUBLE, 0, THIN_VERTICES)")
        add("    glColorPointer(4, GL_FLOAT, 0, THIN_COLORS)")
        add("    glDrawArrays(GL_TRIANGLES, 0, len(THIN_VERTICES))")
        add("    glDisableClientState(GL_COLOR_ARRAY)")
        add("    glEnableClientState(GL_NORMAL_ARRAY)")
        add("    glEnable(GL_LIGHTING)")
    add("    glutSwapBuffers()")
    add("")
    add("")
    add("glutInit()")
    add("glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA | GLUT_DOUBLE | GLUT_DEPTH)  # alpha: k_d's alpha")
    add("glutInitWindowSize(WIDTH, HEIGHT)")
    add('glutCreateWindow(b"phong lab")')
    add("init()")
    add("glutDisplayFunc(display)")
    add("glutMainLoop()")
    return "\n".join(out) + "\n"


def phong_snippet(state: LabState, mesh, mesh_arg: str) -> str:
    """The state as phong Python: the same objects the lab renders (float32 values, as the lab
    hands them to the core), then the PNG."""
    from phong.lab.state import PRIMITIVES

    scene = state.scene(mesh)
    lm = scene.light_model
    w, h = state.size
    out = ["import phong", "from phong import Light, LightModel, Material",
           "from phong.commands.render import auto_camera, load_mesh",
           "from phong.pipeline import Renderer", ""]
    if state.mesh.source in PRIMITIVES:
        out.append(f"mesh = load_mesh({state.mesh.source!r}, {state.mesh.detail!r})"
                   "  # phong render's primitives")
    else:
        out.append(f"mesh = phong.load({mesh_arg!r})")
    out.append(f"camera = auto_camera(mesh, {w}, {h}, {state.camera.fov!r}, eye={_v(state.eye(mesh))})")
    out.append("")
    out.append("lights = [")
    for lab, lt in zip(state.lights, scene.lights, strict=True):
        kw = f"ambient={_v(lt.ambient[:3])}, diffuse={_v(lt.diffuse[:3])}, specular={_v(lt.specular[:3])}"
        att = _v((lt.constant_attenuation, lt.linear_attenuation, lt.quadratic_attenuation))
        if lab.kind == "directional":
            out.append(f"    Light.directional({_v(lt.position[:3])}, {kw}),")
        elif lab.kind == "point":
            out.append(f"    Light.point({_v(lt.position[:3])}, attenuation={att}, {kw}),")
        else:
            out.append(f"    Light.spot({_v(lt.position[:3])}, {_v(lt.spot_direction)}, "
                       f"cutoff={lt.spot_cutoff!r}, exponent={lt.spot_exponent!r}, attenuation={att}, {kw}),")
    out.append("]")

    def mat(name, mm):
        out.append(f"{name} = Material(ambient={_v(mm.ambient)}, diffuse={_v(mm.diffuse)},")
        out.append(f"    specular={_v(mm.specular)}, emission={_v(mm.emission)}, shininess={mm.shininess!r})")

    front, back = state.materials()  # (a tiny shininess: see LabState.materials)
    mat("material", front)
    if back is not None:
        mat("back_material", back)
    out.append(f"model = LightModel(ambient={_v(lm.ambient)}, local_viewer={lm.local_viewer}, "
               f"two_side={lm.two_side},")
    out.append(f"    separate_specular={lm.separate_specular}, specular_model={lm.specular_model!r})")
    out.append("")
    out.append(f"frame = Renderer({w}, {h}).render(")
    out.append(f"    mesh, lights, material, camera=camera, shading={state.shading!r}, light_model=model,")
    out.append(f"    background={_v((*state.background, 1.0))}, cull={state.cull!r}, "
               f"normal_weights={state.normals!r},")
    if state.back_material is not None:
        out.append("    back_material=back_material,")
    out.append(")")
    out.append('frame.save("lab.png", terms=True)  # + lab_ambient.png, lab_diffuse.png, ...')
    return "\n".join(out) + "\n"
