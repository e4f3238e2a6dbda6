"""Declared layouts of the kernels' flat buffers and tables.

A kernel addresses a table row or a batch buffer by offsets. Each buffer declares its
fields once, in order, with their widths; the offsets are derived from the declaration
(pbrt-v4's ``.soa`` idea, without a generator), and modules bind them to module-level
constants, which Numba freezes into the compiled code::

    ENTRY = Layout("raster entry", e1_a=1, e1_b=1, e1_c=1, inv_w=3)
    E1_A, INV_W = ENTRY.e1_a, ENTRY.inv_w        # 0, 3;  ENTRY.size == 6
"""

from __future__ import annotations

__all__ = ["Layout"]


class Layout:
    """Fields laid one after another in declaration order: ``layout.<field>`` is a
    field's first offset, ``layout.size`` the total width, ``layout.width(name)`` a
    field's own width."""

    def __init__(self, name: str, **fields: int) -> None:
        self.name = name
        self._widths: dict[str, int] = {}
        offset = 0
        for field, width in fields.items():
            if not isinstance(width, int) or width < 1:
                raise ValueError(f"{name}: field {field!r} must have a width >= 1; got {width!r}")
            self._widths[field] = width
            object.__setattr__(self, field, offset)
            offset += width
        self.size = offset

    def width(self, field: str) -> int:
        return self._widths[field]

    def fields(self) -> list[tuple[str, int, int]]:
        """(name, offset, width) of every field, in order."""
        return [(f, getattr(self, f), w) for f, w in self._widths.items()]

    def __repr__(self) -> str:
        body = ", ".join(f"{f}@{o}:{w}" for f, o, w in self.fields())
        return f"Layout({self.name!r}: {body}; size {self.size})"
