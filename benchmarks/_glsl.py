"""A per-fragment Phong program specialized to the bench's scenes (``--glsl specialized``).

The default phong rows use phong.reference.glsl's program, which handles all of GL's
lighting state at run time (8 lights switched by uniforms, spot cones, two-sided
lighting, colour material, separate specular): llvmpipe cannot unroll its light loop
and pays for every branch. This one is what an application would write for these
scenes — ``NL`` point lights with attenuation, Blinn specular, infinite viewer, front
material — the same equation, so the images agree with the reference program's to
1/255.
"""

from __future__ import annotations

VERTEX = """\
#version 120
varying vec3 v_eye;
varying vec3 v_normal;
void main() {
    vec4 e = gl_ModelViewMatrix * gl_Vertex;
    v_eye = e.xyz / e.w;
    v_normal = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
"""

FRAGMENT = """\
#version 120
#define NL {n_lights}
varying vec3 v_eye;
varying vec3 v_normal;
void main() {{
    vec3 n = normalize(v_normal);
    vec3 c = gl_FrontMaterial.emission.rgb
           + gl_FrontMaterial.ambient.rgb * gl_LightModel.ambient.rgb;
    for (int i = 0; i < NL; ++i) {{
        vec3 d = gl_LightSource[i].position.xyz / gl_LightSource[i].position.w - v_eye;
        float dist = length(d);
        vec3 L = d / dist;
        float att = 1.0 / (gl_LightSource[i].constantAttenuation
                           + gl_LightSource[i].linearAttenuation * dist
                           + gl_LightSource[i].quadraticAttenuation * dist * dist);
        float ndl = dot(n, L);
        vec3 t = gl_FrontMaterial.ambient.rgb * gl_LightSource[i].ambient.rgb
               + max(ndl, 0.0) * gl_FrontMaterial.diffuse.rgb * gl_LightSource[i].diffuse.rgb;
        if (ndl > 0.0) {{
            float s = max(dot(n, normalize(L + vec3(0.0, 0.0, 1.0))), 0.0);
            t += pow(s, gl_FrontMaterial.shininess)
               * gl_FrontMaterial.specular.rgb * gl_LightSource[i].specular.rgb;
        }}
        c += att * t;
    }}
    gl_FragColor = clamp(vec4(c, gl_FrontMaterial.diffuse.a), 0.0, 1.0);
}}
"""


def program(GL, n_lights: int) -> int:
    """Compile and link the program for ``n_lights`` lights (1..8) in the current context."""
    prog = GL.glCreateProgram()
    for kind, src in ((GL.GL_VERTEX_SHADER, VERTEX),
                      (GL.GL_FRAGMENT_SHADER, FRAGMENT.format(n_lights=int(n_lights)))):
        shader = GL.glCreateShader(kind)
        GL.glShaderSource(shader, src)
        GL.glCompileShader(shader)
        if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
            raise RuntimeError(f"bench shader failed to compile: {GL.glGetShaderInfoLog(shader)!r}")
        GL.glAttachShader(prog, shader)
    GL.glLinkProgram(prog)
    if not GL.glGetProgramiv(prog, GL.GL_LINK_STATUS):
        raise RuntimeError(f"bench shader failed to link: {GL.glGetProgramInfoLog(prog)!r}")
    return prog
