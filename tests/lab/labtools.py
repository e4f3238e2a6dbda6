"""Helpers of the lab's tests: the `phong lab` subprocess and a page with its console errors."""

from __future__ import annotations

import base64
import io
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
MAX_UPLOAD = 300_000
PHONG = str(Path(sys.executable).with_name("phong"))  # the console script, as a user runs it


@dataclass
class Lab:
    url: str
    token: str
    port: int
    proc: subprocess.Popen

    @property
    def base(self) -> str:
        return f"http://127.0.0.1:{self.port}"


def start_lab(*args: str) -> Lab:
    """`phong lab ARGS --no-browser` in a subprocess; returns once it printed its address."""
    proc = subprocess.Popen([PHONG, "lab", *args, "--no-browser"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if not line.startswith("phong lab: http://127.0.0.1:"):
        proc.kill()
        raise AssertionError(f"phong lab printed {line!r}; stderr: {proc.stderr.read()}")
    url = line.split(": ", 1)[1].strip()
    port = int(url.split(":")[2].split("/")[0])
    return Lab(url, url.split("token=")[1], port, proc)


def stop_lab(lab: Lab) -> None:
    if lab.proc.poll() is None:
        lab.proc.terminate()
        try:
            lab.proc.wait(10)
        except subprocess.TimeoutExpired:
            lab.proc.kill()


class Page:
    """A lab page with its console errors collected."""

    def __init__(self, page) -> None:
        self.page = page
        self.errors: list[str] = []
        page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: self.errors.append(f"page error: {e}"))

    def open(self, url: str) -> Page:
        self.page.goto(url)
        self.page.wait_for_function("window.phongLab && window.phongLab.stats.frames > 0", timeout=60_000)
        self.wait_idle()
        return self

    def wait_idle(self) -> None:
        """Until the latest state's image is displayed (nothing in flight, nothing dirty)."""
        self.page.wait_for_function("window.phongLab.idle()", timeout=60_000)

    def state(self) -> dict:
        return self.page.evaluate("window.phongLab.getState()")

    def set_state(self, state: dict) -> None:
        self.page.evaluate("s => window.phongLab.setState(s)", state)
        self.wait_idle()

    def pixels(self) -> np.ndarray:
        """The displayed image as (H, W, 4) uint8, read back from the canvas."""
        url = self.page.evaluate("document.querySelector('canvas.lab-image').toDataURL('image/png')")
        return np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGBA"))

    def canvas_point(self, x: int, y: int) -> tuple[float, float]:
        """Page coordinates of image pixel (x, y)'s centre."""
        box = self.page.locator("canvas.lab-image").bounding_box()
        w, h = self.page.evaluate("[document.querySelector('canvas.lab-image').width,"
                                  " document.querySelector('canvas.lab-image').height]")
        return box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h


def png(path: str | Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGBA"))
