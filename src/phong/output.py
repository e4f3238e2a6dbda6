"""Writing images: the formats Pillow writes (PNG, JPEG, WebP, TIFF), checked before a
render; opaque unless transparent; atomic writes (temporary file, then rename); ``-`` is
standard output."""

from __future__ import annotations

import io
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

from phong.frame import TERMS, Frame, to_rgba8

__all__ = ["FORMATS", "check_output", "final_rgba8", "term_rgba8", "write_image", "encode"]

# suffix → Pillow format; JPEG has no alpha channel (dropped when written)
FORMATS = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG", ".webp": "WEBP", ".tif": "TIFF",
           ".tiff": "TIFF"}


def check_output(path: str, fmt: str | None = None) -> str:
    """The Pillow format of an output path (``-``: PNG unless ``fmt``); ValueError naming
    the allowed suffixes, so that a bad ``-o`` fails before the render."""
    if fmt is not None:
        f = fmt.upper().replace("JPG", "JPEG").replace("TIF", "TIFF").replace("TIFFF", "TIFF")
        if f not in set(FORMATS.values()):
            raise ValueError(f"--format must be one of png, jpeg, webp, tiff; got {fmt!r}")
        return f
    if path == "-":
        return "PNG"
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"--output must end in one of {', '.join(FORMATS)} (the format is "
                         f"taken from the suffix); got {path!r}")
    parent = Path(path).parent
    if not parent.is_dir():
        raise ValueError(f"--output directory {str(parent)!r} does not exist")
    return FORMATS[suffix]


def _coverage(frame: Frame) -> np.ndarray:
    cov = frame.info.get("coverage")
    return cov if cov is not None else frame.mask.astype(np.float64)


def final_rgba8(frame: Frame, background, transparent: bool = False) -> np.ndarray:
    """The image as written: alpha 255 everywhere unless ``transparent``; then the background
    has alpha 0 and a covered pixel keeps the material's alpha (× coverage when
    antialiased, the colour un-premultiplied from the samples)."""
    if not transparent:
        img = frame.rgba8.copy()
        img[..., 3] = 255
        return img
    cov = _coverage(frame)
    color = frame.color.astype(np.float64)
    bg = np.asarray(background, dtype=np.float64)
    # mean of samples = cov·c_obj + (1 − cov)·bg  →  c_obj = (mean − (1 − cov)·bg) / cov
    out = np.zeros_like(color)
    some = cov > 0
    c = cov[some][:, None]
    out[some, :3] = (color[some, :3] - (1.0 - c) * bg[:3]) / c
    out[some, 3] = color[some, 3] - (1.0 - c[:, 0]) * bg[3]  # = material alpha × coverage
    return to_rgba8(out)


def term_rgba8(frame: Frame, name: str, background, transparent: bool = False) -> np.ndarray:
    """One term image (clamped for display) over the same background as the colour image."""
    if name not in TERMS or not frame.terms:
        raise ValueError(f"term must be one of {list(TERMS)} (render with terms=True); got {name!r}")
    cov = _coverage(frame)[..., None]
    bg = np.asarray(background, dtype=np.float64)
    term = np.clip(frame.terms[name].astype(np.float64), 0.0, 1.0)
    rgb = term[..., :3] * cov + (1.0 - cov) * bg[:3] if frame.info.get("coverage") is not None \
        else np.where(cov > 0, term[..., :3], bg[:3])
    alpha = cov[..., 0] if transparent else np.ones(cov.shape[:2])
    return to_rgba8(np.concatenate([rgb, alpha[..., None]], axis=-1))


def encode(rgba8: np.ndarray, fmt: str, compress_level: int = 6) -> bytes:
    """The image as bytes of a Pillow format (JPEG: alpha dropped); ``compress_level``: PNG's
    zlib level (batch frames use 1: lossless still, about 2.5× faster to write)."""
    from PIL import Image

    im = Image.fromarray(np.ascontiguousarray(rgba8), "RGBA")
    if fmt == "JPEG":
        im = im.convert("RGB")
    buf = io.BytesIO()
    opts = {"quality": 95} if fmt == "JPEG" else {"compress_level": compress_level} \
        if fmt == "PNG" else {}
    im.save(buf, format=fmt, **opts)
    return buf.getvalue()


def write_bytes_atomic(path: str | Path, data: bytes, durable: bool = False) -> Path:
    """Write ``data`` to a temporary file beside ``path``, then rename it over ``path``: a
    reader (or a rerun after a killed process) sees the old file or the whole new one,
    never half of one. ``durable``: fsync before the rename too (survives a power cut;
    costs 5–20 ms here)."""
    p = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            if durable:
                fh.flush()
                os.fsync(fh.fileno())
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return p


def write_image(rgba8: np.ndarray, path: str, fmt: str | None = None) -> str:
    """Write an RGBA8 image (format from the suffix, or ``fmt``); ``-``: to standard output."""
    f = check_output(path, fmt)
    data = encode(rgba8, f)
    if path == "-":
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return "-"
    write_bytes_atomic(path, data)
    return path
