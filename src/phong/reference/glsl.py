"""Mesa's side of per-pixel Phong: a GLSL 1.20 program that evaluates the
fixed-function lighting equation (GL 2.1 §2.14.1, docs/GL-SEMANTICS.md §1)
once per fragment.

The program reads the compatibility-profile built-ins — ``gl_LightSource[]``,
``gl_FrontMaterial`` / ``gl_BackMaterial``, ``gl_LightModel``, ``gl_NormalScale``
— so every glLight / glMaterial / glLightModel call of a scene reaches it
unchanged. What GLSL has no built-in for (which lights and caps are enabled,
the light-model flags, glColorMaterial) is passed as uniforms that
:class:`PhongProgram` refreshes from the GL state itself (glIsEnabled /
glGetIntegerv), so the scene needs no knowledge of the shader.

Per vertex the program does what fixed function does before lighting: eye
position ``MV·v`` (its xyz, not divided by w, as Mesa's fixed function lights it),
normal ``M^-T n`` followed by GL_NORMALIZE or GL_RESCALE_NORMAL when enabled, and the
position through ``ftransform()`` so coverage is invariant with the fixed-function path. Per fragment the
interpolated (perspective-correct) normal is renormalized and the equation is
evaluated with the interpolated eye position: Blinn half vector, infinite or
local viewer, attenuation, spot cone on every light type, two-sided lighting
(back material and −n where ``!gl_FrontFacing``), separate specular (primary
and secondary clamped apart, then summed), and glColorMaterial fed by the
interpolated vertex colour.

Shininess 0 follows Mesa's fixed function as measured (22.3.6), which is not
simply 0^0 = 1 (the specular factor where n·L > 0):

- when *every* material side in use has shininess 0 (the front; front and back
  under two-sided lighting), the factor is 1 — even where n·h <= 0 — for a light
  that is neither attenuated nor a spot, and **(n·L)^(n·L)** for a light that is
  positional with attenuation other than (1, 0, 0) or has a cutoff other than
  180 (any w). The latter is a Mesa quirk (its generated vertex program feeds
  n·L where the shininess should be), reproduced here because it is what
  Mesa's fixed function gives;
- when the other side's shininess is not 0, a side with shininess 0 gets 1
  where n·h > 0 and 0 where n·h <= 0.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["VERTEX_SHADER", "FRAGMENT_SHADER", "PhongProgram", "MAX_LIGHTS"]

MAX_LIGHTS = 8

VERTEX_SHADER = """\
#version 120
// Fixed-function vertex stage up to, not including, the lighting equation.
uniform bool u_normalize;       // GL_NORMALIZE
uniform bool u_rescale;         // GL_RESCALE_NORMAL
varying vec3 v_eye;             // eye-space position: xyz, not divided by w, as fixed
                                // function lights it (docs/GL-SEMANTICS.md §11)
varying vec3 v_normal;          // eye-space normal, as fixed function would light it

void main() {
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    v_eye = eye.xyz;
    vec3 n = gl_NormalMatrix * gl_Normal;
    if (u_normalize) {
        n = normalize(n);
    } else if (u_rescale) {
        n = n * gl_NormalScale;
    }
    v_normal = n;
    gl_FrontColor = gl_Color;
    gl_BackColor = gl_Color;
    gl_Position = ftransform();
}
"""

FRAGMENT_SHADER = """\
#version 120
// The GL 2.1 lighting equation (§2.14.1), evaluated per fragment.
uniform bool u_lighting;             // GL_LIGHTING
uniform bool u_light_on[8];          // GL_LIGHTi
uniform bool u_local_viewer;         // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform bool u_two_side;             // GL_LIGHT_MODEL_TWO_SIDE
uniform bool u_separate_specular;    // GL_LIGHT_MODEL_COLOR_CONTROL
uniform bool u_cm_front;             // glColorMaterial tracks the front material
uniform bool u_cm_back;              // ... the back material
uniform int u_cm_mode;               // 0 ambient, 1 diffuse, 2 specular, 3 emission,
                                     // 4 ambient and diffuse
uniform bool u_shininess_all_zero;   // every material side in use has shininess 0
uniform bool u_light_att_or_spot[8]; // positional with attenuation != (1, 0, 0), or cutoff != 180
varying vec3 v_eye;
varying vec3 v_normal;

struct Mat { vec4 e; vec4 a; vec4 d; vec4 s; float sh; };

Mat track_color(Mat m, bool tracked) {
    if (tracked) {
        if (u_cm_mode == 0 || u_cm_mode == 4) m.a = gl_Color;
        if (u_cm_mode == 1 || u_cm_mode == 4) m.d = gl_Color;
        if (u_cm_mode == 2) m.s = gl_Color;
        if (u_cm_mode == 3) m.e = gl_Color;
    }
    return m;
}

// x^e for x >= 0 with 0^0 = 1 (docs/GL-SEMANTICS.md §1); GLSL leaves pow(0, 0) undefined.
float power0(float x, float e) {
    return e == 0.0 ? 1.0 : pow(max(x, 0.0), e);
}

// The specular factor (n ⊙ h)^s, for n·L > 0, as Mesa's fixed function computes it
// (measured, Mesa 22.3.6; see the module docstring for the shininess-0 cases).
float specular_power(float ndl, float ndh, float s, bool att_or_spot) {
    if (s == 0.0) {
        if (u_shininess_all_zero) return att_or_spot ? pow(ndl, ndl) : 1.0;
        return ndh > 0.0 ? 1.0 : 0.0;
    }
    return pow(max(ndh, 0.0), s);
}

void main() {
    if (!u_lighting) {
        gl_FragColor = gl_Color;
        return;
    }
    Mat m;
    vec3 n = v_normal;
    float len = length(n);
    if (len > 0.0) n = n / len;
    if (u_two_side && !gl_FrontFacing) {
        m = Mat(gl_BackMaterial.emission, gl_BackMaterial.ambient, gl_BackMaterial.diffuse,
                gl_BackMaterial.specular, gl_BackMaterial.shininess);
        m = track_color(m, u_cm_back);
        n = -n;
    } else {
        m = Mat(gl_FrontMaterial.emission, gl_FrontMaterial.ambient, gl_FrontMaterial.diffuse,
                gl_FrontMaterial.specular, gl_FrontMaterial.shininess);
        m = track_color(m, u_cm_front);
    }
    vec3 v = u_local_viewer ? normalize(-v_eye) : vec3(0.0, 0.0, 1.0);

    vec3 primary = m.e.rgb + m.a.rgb * gl_LightModel.ambient.rgb;
    vec3 secondary = vec3(0.0);
    for (int i = 0; i < 8; ++i) {
        if (!u_light_on[i]) continue;
        vec4 p = gl_LightSource[i].position;
        vec3 L;
        float att = 1.0;
        if (p.w != 0.0) {
            vec3 d = p.xyz / p.w - v_eye;
            float dist = length(d);
            L = d / dist;
            att = 1.0 / (gl_LightSource[i].constantAttenuation
                         + gl_LightSource[i].linearAttenuation * dist
                         + gl_LightSource[i].quadraticAttenuation * dist * dist);
        } else {
            L = normalize(p.xyz);
        }
        float spot = 1.0;
        if (gl_LightSource[i].spotCutoff != 180.0) {
            float c = dot(-L, normalize(gl_LightSource[i].spotDirection));
            spot = c >= gl_LightSource[i].spotCosCutoff
                 ? power0(c, gl_LightSource[i].spotExponent) : 0.0;
        }
        float ndl = dot(n, L);
        vec3 term = m.a.rgb * gl_LightSource[i].ambient.rgb
                  + max(ndl, 0.0) * m.d.rgb * gl_LightSource[i].diffuse.rgb;
        primary += att * spot * term;
        if (ndl > 0.0) {
            vec3 h = normalize(L + v);
            float f = specular_power(ndl, dot(n, h), m.sh, u_light_att_or_spot[i]);
            secondary += att * spot * f * m.s.rgb * gl_LightSource[i].specular.rgb;
        }
    }
    vec4 color;
    if (u_separate_specular) {
        color = vec4(clamp(primary, 0.0, 1.0) + clamp(secondary, 0.0, 1.0), m.d.a);
    } else {
        color = vec4(primary + secondary, m.d.a);
    }
    gl_FragColor = clamp(color, 0.0, 1.0);
}
"""


class PhongProgram:
    """The compiled program in the current context, and its uniform refresh.

    ``gl`` is PyOpenGL's ``OpenGL.GL`` module with a current context.
    """

    def __init__(self, gl: Any) -> None:
        self._gl = gl
        vs = self._compile(gl.GL_VERTEX_SHADER, VERTEX_SHADER)
        fs = self._compile(gl.GL_FRAGMENT_SHADER, FRAGMENT_SHADER)
        prog = gl.glCreateProgram()
        gl.glAttachShader(prog, vs)
        gl.glAttachShader(prog, fs)
        gl.glLinkProgram(prog)
        if not gl.glGetProgramiv(prog, gl.GL_LINK_STATUS):
            log = gl.glGetProgramInfoLog(prog)
            raise RuntimeError(f"per-pixel Phong program failed to link: {log!r}")
        self.program = prog
        names = ("u_normalize", "u_rescale", "u_lighting", "u_light_on", "u_local_viewer",
                 "u_two_side", "u_separate_specular", "u_cm_front", "u_cm_back", "u_cm_mode",
                 "u_shininess_all_zero", "u_light_att_or_spot")
        self._loc = {name: gl.glGetUniformLocation(prog, name) for name in names}

    def _compile(self, kind: int, source: str) -> int:
        gl = self._gl
        shader = gl.glCreateShader(kind)
        gl.glShaderSource(shader, source)
        gl.glCompileShader(shader)
        if not gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS):
            log = gl.glGetShaderInfoLog(shader)
            raise RuntimeError(f"per-pixel Phong shader failed to compile: {log!r}")
        return shader

    def refresh(self) -> None:
        """Copy the enables, light-model flags and glColorMaterial state into the uniforms.

        Must be called outside glBegin/glEnd with the program current.
        """
        gl = self._gl
        loc = self._loc
        on = gl.glIsEnabled
        gl.glUniform1i(loc["u_normalize"], int(on(gl.GL_NORMALIZE)))
        gl.glUniform1i(loc["u_rescale"], int(on(gl.GL_RESCALE_NORMAL)))
        gl.glUniform1i(loc["u_lighting"], int(on(gl.GL_LIGHTING)))
        lights = [int(on(gl.GL_LIGHT0 + i)) for i in range(MAX_LIGHTS)]
        gl.glUniform1iv(loc["u_light_on"], MAX_LIGHTS, lights)
        gl.glUniform1iv(loc["u_light_att_or_spot"], MAX_LIGHTS,
                        [int(_attenuated_or_spot(gl, i)) for i in range(MAX_LIGHTS)])
        geti = gl.glGetIntegerv
        gl.glUniform1i(loc["u_local_viewer"], int(geti(gl.GL_LIGHT_MODEL_LOCAL_VIEWER) != 0))
        two_side = int(geti(gl.GL_LIGHT_MODEL_TWO_SIDE)) != 0
        gl.glUniform1i(loc["u_two_side"], int(two_side))
        shininess = [float(np.ravel(gl.glGetMaterialfv(face, gl.GL_SHININESS))[0])
                     for face in ((gl.GL_FRONT, gl.GL_BACK) if two_side else (gl.GL_FRONT,))]
        gl.glUniform1i(loc["u_shininess_all_zero"], int(all(v == 0.0 for v in shininess)))
        separate = int(geti(gl.GL_LIGHT_MODEL_COLOR_CONTROL)) == gl.GL_SEPARATE_SPECULAR_COLOR
        gl.glUniform1i(loc["u_separate_specular"], int(separate))
        tracking = bool(on(gl.GL_COLOR_MATERIAL))
        face = int(geti(gl.GL_COLOR_MATERIAL_FACE))
        gl.glUniform1i(loc["u_cm_front"],
                       int(tracking and face in (gl.GL_FRONT, gl.GL_FRONT_AND_BACK)))
        gl.glUniform1i(loc["u_cm_back"],
                       int(tracking and face in (gl.GL_BACK, gl.GL_FRONT_AND_BACK)))
        modes = {int(gl.GL_AMBIENT): 0, int(gl.GL_DIFFUSE): 1, int(gl.GL_SPECULAR): 2,
                 int(gl.GL_EMISSION): 3, int(gl.GL_AMBIENT_AND_DIFFUSE): 4}
        gl.glUniform1i(loc["u_cm_mode"], modes[int(geti(gl.GL_COLOR_MATERIAL_PARAMETER))])


def _attenuated_or_spot(gl: Any, i: int) -> bool:
    """Light i is positional with attenuation != (1, 0, 0), or has a spot cutoff != 180."""
    light = gl.GL_LIGHT0 + i

    def get(pname: int) -> np.ndarray:
        return np.ravel(gl.glGetLightfv(light, pname))

    if float(get(gl.GL_SPOT_CUTOFF)[0]) != 180.0:
        return True
    if float(get(gl.GL_POSITION)[3]) == 0.0:
        return False
    k = (float(get(gl.GL_CONSTANT_ATTENUATION)[0]), float(get(gl.GL_LINEAR_ATTENUATION)[0]),
         float(get(gl.GL_QUADRATIC_ATTENUATION)[0]))
    return k != (1.0, 0.0, 0.0)
