# mjtown: `make run` sets everything up and runs the main job; `make test` runs the tests.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
export MUJOCO_GL ?= egl
export PYOPENGL_PLATFORM ?= egl

.PHONY: setup gl run test test-slow bench worlds clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip
	$(VENV)/bin/pip install -q -e '.[test]'
	touch $(STAMP)

gl:
	@bash tools/ensure_gl.sh

setup: gl $(STAMP)

worlds: setup
	$(PY) -m worlds build all

run: setup
	$(PY) -m worlds build all
	$(PY) -m sim.snapshot --town Town05 --out out/snapshots
	$(PY) -m sim.snapshot --town Town03 --out out/snapshots
	$(PY) bench/sim_speed.py --town Town05

test: setup
	$(PY) -m pytest

test-slow: setup
	$(PY) -m pytest -m slow

bench: setup
	$(PY) bench/sim_speed.py --town Town05

clean:
	rm -rf $(VENV) out
