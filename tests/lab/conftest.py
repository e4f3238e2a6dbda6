"""A real `phong lab` server (a subprocess, as a user starts it) and Debian's Chromium,
driven by Playwright for Python. No browser is downloaded: `make test` installs
Debian's chromium, and a missing one fails these tests, it does not skip them."""

from __future__ import annotations

import os
import shutil
import tempfile

import pytest
from labtools import CHROMIUM, CHROMIUM_ARGS, MAX_UPLOAD, Page, start_lab, stop_lab


@pytest.fixture(scope="session")
def lab():
    server = start_lab("sphere", "--max-upload", str(MAX_UPLOAD))
    yield server
    stop_lab(server)


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright

    assert os.access(CHROMIUM, os.X_OK), f"{CHROMIUM} is missing: `make test` installs Debian's chromium"
    profile = tempfile.mkdtemp(prefix="phong-lab-chromium-")
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 1000})
        yield context
        context.close()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture
def open_page(browser, lab):
    """open_page(url=None) -> Page; asserts at teardown that no page logged a console error."""
    pages: list[Page] = []

    def make(url: str | None = None, allow: tuple[str, ...] = ()) -> Page:
        p = Page(browser.new_page())
        p.allow = allow
        pages.append(p)
        return p.open(url or lab.url)

    yield make
    for p in pages:
        errors = [e for e in p.errors if not any(a in e for a in p.allow)]
        p.page.close()
        assert errors == [], f"console errors: {errors}"
