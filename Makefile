# Two entry points (see README): `make demo` runs the main job on the embedded default,
# `make test` runs the test suite. Both create .venv when missing and reuse it when present.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
export MUJOCO_GL ?= egl
export HF_HUB_OFFLINE ?= 1
export TOKENIZERS_PARALLELISM ?= false
# One torch/OpenMP thread per process: on 2 cores the default pool spin-waits and thrashes as soon
# as a second process (pytest-xdist worker, env worker, data-loader worker) wants a core.
export OMP_NUM_THREADS ?= 1

.PHONY: demo test reproduce bench contact-sheet clean-venv

# constraints.txt: the exact versions CI and the recorded results used (pyproject keeps ranges).
$(STAMP): pyproject.toml constraints.txt
	@test -x $(PY) || "$$(scripts/find_python.sh)" -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -c constraints.txt -e ".[dev]"
	@touch $(STAMP)

# torchcodec (LeRobot's faster video decoder) needs FFmpeg's shared libraries: installed once per
# .venv where apt-get can (scripts/install_ffmpeg.sh); elsewhere one line says PyAV decodes instead.
DECODER := $(VENV)/.video-decoder
$(DECODER): $(STAMP)
	@scripts/install_ffmpeg.sh $(PY)
	@touch $@

test: $(STAMP) $(DECODER)
	$(PY) -m pytest -n 2 --dist loadgroup --timeout=900 --durations=20 tests

demo: $(STAMP) $(DECODER)
	$(PY) -m seawave_sim.demo

# The CPU-scale reproduction of the paper's tables (2.0 h on 2 cores on 2026-12-18; resumes when rerun):
# docs/RESULTS.md and docs/results/. Options: `.venv/bin/python -m seawave_sim.reproduce.pipeline --help`.
reproduce: $(STAMP) $(DECODER)
	$(PY) -m seawave_sim.reproduce.pipeline --publish_dir=docs

contact-sheet: $(STAMP)
	$(VENV)/bin/seawave-contact-sheet --output=docs/seawave_contact_sheet.png

bench: $(STAMP)
	$(PY) benchmarks/bench_env.py --output=benchmarks/env_results.json

clean-venv:
	rm -rf $(VENV)
