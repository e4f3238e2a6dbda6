"""The raster stage's tables, declared once (see phong.runtime.layout).

``VERT`` — a window-space vertex (one row of ``verts``, (N, VERT.size) float64), written by
:func:`phong.pipeline.raster._clip.transform_vertices`: X, Y in fixed point (1/256 pixel,
exact floats), z_w, 1/w (−1 for a vertex behind the eye or culled by its outcode), and
x_w, y_w, the float32 window position.

``ENTRY`` — the resolve-time constants of one setup triangle (one row of ``tab``, per tile
and bin entry), written by ``_entry_edges`` / ``_entry_setup`` and read by the resolve
kernels and the image stage: the edge functions e1, e2 (e = A·x + B·y + C, with the fill
rule's bias in C) of edges 1 and 2, 2·area, the depth plane z = z_c + z_x·x + z_y·y, the
vertex map's kind (KIND_*), 1/w per setup vertex, the triangle (setup triangle, or the
original one once the map is set), and the 3×3 map from setup-vertex weights to
original-vertex weights (row r: setup vertex r).
"""

from phong.runtime.layout import Layout

__all__ = ["VERT", "ENTRY"]

VERT = Layout("window vertex", X=1, Y=1, z=1, inv_w=1, x=1, y=1)
V_X, V_Y, V_Z, V_INV_W, V_XW, V_YW = VERT.X, VERT.Y, VERT.z, VERT.inv_w, VERT.x, VERT.y

ENTRY = Layout("raster entry", e1_a=1, e1_b=1, e1_c=1, e2_a=1, e2_b=1, e2_c=1, area2=1,
               z_c=1, z_y=1, kind=1, z_x=1, inv_w=3, tri=1, vmap=9)
E1_A, E1_B, E1_C = ENTRY.e1_a, ENTRY.e1_b, ENTRY.e1_c
E2_A, E2_B, E2_C = ENTRY.e2_a, ENTRY.e2_b, ENTRY.e2_c
AREA2, Z_C, Z_X, Z_Y = ENTRY.area2, ENTRY.z_c, ENTRY.z_x, ENTRY.z_y
KIND, INV_W, TRI, VMAP = ENTRY.kind, ENTRY.inv_w, ENTRY.tri, ENTRY.vmap
ENTRY_COLS = ENTRY.size
# ENTRY's kind: how setup vertices map to the original triangle's
KIND_IDENTITY, KIND_SWAPPED, KIND_CLIPPED = 0.0, 1.0, 2.0  # (swapped: vertices 1 and 2)
