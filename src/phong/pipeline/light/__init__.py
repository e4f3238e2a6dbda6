"""The light stage: GL 2.1 §2.14.1.

- :mod:`.reference` — the equation as a readable scalar function in the spec's names
  (the tests' oracle; start here);
- :mod:`.lanes` — the same equation over batches of points in SIMD lanes (every
  shading path and the GL layer light through it), lights, materials, ``shade()``.
"""

from phong.pipeline.light.lanes import (
    MAX_SHININESS,
    MAX_SPOT_EXPONENT,
    PIXEL_PRECISION,
    Light,
    LightModel,
    LightSample,
    Material,
    Shading,
    attenuation,
    half_vector,
    light_table,
    model_flags,
    per_point_material,
    reflect,
    sample_light,
    shade,
    uniform_tables,
)

__all__ = ["Light", "Material", "LightModel", "Shading", "LightSample", "shade",
           "sample_light", "attenuation", "half_vector", "reflect", "light_table",
           "model_flags", "per_point_material", "uniform_tables", "MAX_SHININESS", "MAX_SPOT_EXPONENT",
           "PIXEL_PRECISION"]
