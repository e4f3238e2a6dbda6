"""The public lighting API (GL 2.1 §2.14.1): lights, materials, the light model and
``shade()``. The light stage itself is :mod:`phong.pipeline.light`."""

from phong.pipeline.light import *  # noqa: F403
from phong.pipeline.light import __all__  # noqa: F401
from phong.pipeline.light.lanes import _unit  # noqa: F401  (phong.explain)
