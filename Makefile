# mjtown: `make run` sets everything up and runs the main job; `make test` runs the tests.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
PSTAMP := $(VENV)/.installed-policy
export MUJOCO_GL ?= egl
export PYOPENGL_PLATFORM ?= egl

.PHONY: setup setup-policy gl run lint test test-slow bench bench-models demo smoke worlds clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip
	$(VENV)/bin/pip install -q -e '.[test]'
	touch $(STAMP)

# The policy side (torch CPU build, efficientnet-pytorch, tensorboard), the Ray
# backend and PPO (stable-baselines3): tests and `policy ...`; the benchmark
# itself (`make run`) installs and runs without them.
$(PSTAMP): $(STAMP)
	$(VENV)/bin/pip install -q -e '.[test,policy,ray,rl]'
	touch $(PSTAMP)

gl:
	@bash tools/ensure_gl.sh

setup: gl $(STAMP)

setup-policy: setup $(PSTAMP)

worlds: setup
	$(PY) -m worlds build all

# The main job: the expert on CARLA's town05_long routes (no scenarios, ClearNoon).
run: setup
	$(PY) -m worlds build Town05
	$(VENV)/bin/leaderboard run --routes town05_long --checkpoint out/town05_long.json --overwrite

# Score the smoke suite with the expert and compare with the committed baseline.
smoke: setup
	$(VENV)/bin/leaderboard run --routes smoke --checkpoint out/ci/smoke.json --overwrite
	$(VENV)/bin/leaderboard compare out/ci/smoke.json leaderboard/baselines/smoke_expert.json --max-ds-drop 5

demo: setup
	$(PY) -m sim.snapshot --town Town05 --out out/snapshots --overview
	$(PY) -m sim.snapshot --town Town03 --out out/snapshots --overview
	$(PY) -m sim.video --town Town05 --out out/video
	$(PY) -m scenarios weather-sheet --town Town05 --out out/weather
	$(PY) -m scenarios event-sheet --out out/events

# Style and the layer contract: ruff (pinned in the test extra), then imports that
# point down only, no module cycles, no module over 600 lines (tools/layers.py).
lint: setup
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	$(PY) tools/layers.py

test: setup-policy lint
	$(PY) -m pytest

test-slow: setup-policy
	$(PY) -m pytest -m slow

bench: setup
	$(PY) bench/sim_speed.py --town Town05
	$(PY) bench/traffic_speed.py --town Town05
	$(PY) bench/leaderboard_speed.py

bench-models: setup-policy
	$(PY) bench/model_speed.py

clean:
	rm -rf $(VENV) out
