# phong — two commands: `make demo`, `make test`.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
MESA_PKGS := libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0 libglu1-mesa libglut3.12 \
	xvfb libglx0 libglx-mesa0 libx11-6

.PHONY: demo test bench figures conformance lint mesa chromium lab clean

$(VENV)/.installed: pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test,figures,lab]'
# an editable install leaves no bytecode; compileall writes it even where
# PYTHONDONTWRITEBYTECODE=1 (else every fresh process compiles phong's source again)
	$(PY) -m compileall -q src
	touch $@

demo: $(VENV)/.installed
	$(VENV)/bin/phong demo -o demo.png --compile-examples

# Headless Mesa (llvmpipe through EGL surfaceless) is the reference renderer of the tests;
# the real libGLU and freeglut (libglut.so.3) are the references of phong.gl's GLU and GLUT.
# Xvfb + GLX give llvmpipe a window-system framebuffer with an accumulation buffer (glAccum).
mesa:
	@if ! ldconfig -p | grep -q 'libEGL_mesa.so.0' || ! ldconfig -p | grep -q 'libOpenGL.so.0' \
	    || ! ldconfig -p | grep -q 'libGLU.so.1' || ! ldconfig -p | grep -q 'libglut.so.3' \
	    || ! ldconfig -p | grep -q 'libGLX_mesa.so.0' || ! command -v Xvfb >/dev/null \
	    || ! ls /usr/lib/*/dri/swrast_dri.so >/dev/null 2>&1; then \
	  echo "installing Debian packages for headless Mesa (+ libGLU, freeglut, Xvfb + GLX for the accumulation buffer): $(MESA_PKGS)"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO="sudo"; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $(MESA_PKGS); \
	fi

# Debian's Chromium is the browser of the lab's tests (Playwright drives it; no browser download).
chromium:
	@if ! test -x /usr/bin/chromium; then \
	  echo "installing Debian's chromium for the lab's browser tests"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO="sudo"; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq chromium; \
	fi

test: $(VENV)/.installed mesa chromium
	$(PY) -m pytest -q $(PYTEST_ARGS)

bench: $(VENV)/.installed mesa
	$(PY) benchmarks/bench.py $(BENCH_ARGS)
	$(PY) benchmarks/bench_batch.py
	$(PY) benchmarks/lab.py

figures: $(VENV)/.installed
	$(VENV)/bin/phong figures --out figures

lab: $(VENV)/.installed
	$(VENV)/bin/phong lab

conformance: $(VENV)/.installed mesa
	$(VENV)/bin/phong conformance --count 1000 --size 256x256 --report report

lint: $(VENV)/.installed
	$(VENV)/bin/ruff check src tests benchmarks
	$(VENV)/bin/lint-imports

clean:
	rm -rf $(VENV) build src/*.egg-info demo.png report figures
