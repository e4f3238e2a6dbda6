"""The resolve stage: from what the rasterizer kept to colours in the image.

- :mod:`.image` — the visibility-buffer path: per tile, straight to RGBA8 / float pixels;
- :mod:`.fragments` — per-fragment gathers, interpolation and writes (the Fragments path).
"""
