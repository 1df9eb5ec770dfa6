# Detrive: the two quick-start commands are `make demo` and `make test`.
# Both run `make setup` first, which is idempotent: Debian packages, the
# Python environment in .venv/ and the release build are each redone only
# when their inputs change (stamps in .setup/).

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help

VENV   := .venv
PY     := $(VENV)/bin/python
STAMPS := .setup
# The Python of the fresh machine (pyenv's CPython 3.11 here).
PYTHON ?= python3

# Runtime libraries: MuJoCo offscreen rendering (EGL / OSMesa), SUMO's
# shared objects, iproute2 for the multi-host tests.
APT_PACKAGES := libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0 libosmesa6 \
                libgl1 libatomic1 libx11-6 libxext6 libxrender1 iproute2

export PATH := $(CURDIR)/$(VENV)/bin:$(PATH)

.PHONY: help setup build demo test test-rust test-python lint bench fuzz clean

help: ## List the targets.
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | column -t -s $$'\t'

setup: $(STAMPS)/apt $(STAMPS)/venv build ## Install everything and build (idempotent).

$(STAMPS)/apt: Makefile
	@mkdir -p $(STAMPS)
	@missing=$$(for p in $(APT_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' "$$p" 2>/dev/null | grep -q 'install ok installed' || echo "$$p"; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "setup: installing Debian packages:" $$missing; \
	  sudo=$$([ "$$(id -u)" = 0 ] || echo sudo); \
	  $$sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -qq $$missing >/dev/null; \
	else echo "setup: Debian packages present"; fi
	@touch $@

$(STAMPS)/venv: sim_adapters/requirements.txt sim_adapters/pyproject.toml
	@mkdir -p $(STAMPS)
	@[ -x $(PY) ] || { echo "setup: creating $(VENV)"; $(PYTHON) -m venv $(VENV); }
	@echo "setup: installing Python packages (torch is ~4.7 GB the first time; pip caches it)"
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r sim_adapters/requirements.txt
	$(PY) -m pip install -q --no-deps --no-build-isolation -e sim_adapters
	@# tch links the wheel's libtorch through this link (see .cargo/config.toml).
	ln -sfn "$$($(PY) -c 'import torch, os; print(os.path.dirname(torch.__file__))')" $(VENV)/libtorch
	@touch $@

build: $(STAMPS)/venv ## Build the workspace in release mode.
	cargo build --release --workspace

DEMO_PORT ?= 17447
demo: setup ## The main job: a demo drive on the embedded default (MuJoCo).
	@echo "Detrive demo. 1) The privileged expert drives the MuJoCo validation suite (real physics,"
	@echo "   camera, traffic, lights, pedestrians), published on Zenoh, scored by the leaderboard rules."
	@cd sim_adapters && ../$(PY) -m detrive_sim.mujoco run --suite validation --driver expert \
	    --listen tcp/127.0.0.1:$(DEMO_PORT) --summary-json ../$(STAMPS)/demo-expert.json > /dev/null
	@echo "2) 'detrive serve' drives two MuJoCo egos in lockstep with a compact Detrive model over Zenoh."
	@echo "   The model is freshly initialised: trained weights arrive with the learning issue, so expect"
	@echo "   a poor score; what this shows is the whole loop, camera to waypoints to PID to physics."
	@./target/release/detrive model init --config compact --out $(STAMPS)/demo-compact.safetensors
	@./target/release/detrive serve --world demo --checkpoint $(STAMPS)/demo-compact.safetensors \
	    --exit-with-world --report-every-s 10 --connect tcp/127.0.0.1:$(DEMO_PORT) \
	    --metrics-json $(STAMPS)/demo-agent.json > /dev/null & agent=$$!; \
	cd sim_adapters && ../$(PY) -m detrive_sim.mujoco run --world demo --scenario val-town-0 --vehicles 2 \
	    --max-steps 400 --listen tcp/127.0.0.1:$(DEMO_PORT) \
	    --summary-json ../$(STAMPS)/demo-model.json > /dev/null; status=$$?; wait $$agent; \
	echo "summaries: $(STAMPS)/demo-expert.json, $(STAMPS)/demo-model.json (simulator), $(STAMPS)/demo-agent.json (agent)"; \
	exit $$status

test: setup test-rust test-python ## Run the whole test suite.

test-rust: $(STAMPS)/venv
	cargo test --release --workspace

test-python: $(STAMPS)/venv
	cd sim_adapters && ../$(PY) -m pytest

lint: $(STAMPS)/venv ## cargo fmt, clippy -D warnings, ruff.
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	$(VENV)/bin/ruff check sim_adapters agent/tools
	$(VENV)/bin/ruff format --check sim_adapters agent/tools

bench: setup ## Benchmarks: codec, bridge vs raw Zenoh, models vs PyTorch, MuJoCo (figures, not gates).
	cargo bench -p detrive-protocol --bench codec
	cd sim_adapters && ../$(PY) -m detrive_sim.bench_bridge --json ../bench/out/bridge.json
	cd sim_adapters && ../$(PY) -m detrive_sim.bench_bridge --fleet 1,8,32 --json ../bench/out/fleet.json
	$(PY) agent/tools/bench_models.py --configs compact,cilrs,released-ii --batch 1,8 --json bench/out/models.json
	cd sim_adapters && ../$(PY) -m detrive_sim.mujoco bench --vehicles 1,4 --summary-json ../bench/out/mujoco.json

FUZZ_SECONDS ?= 120
fuzz: $(STAMPS)/venv ## Fuzz the decoder for FUZZ_SECONDS (cargo-fuzz on the stable toolchain).
	@command -v cargo-fuzz >/dev/null || cargo install --locked cargo-fuzz
	mkdir -p protocol/fuzz/corpus/decode
	cd protocol/fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run decode corpus/decode ../tests/vectors -- -max_total_time=$(FUZZ_SECONDS)

clean: ## Remove build outputs and stamps (keeps .venv/).
	cargo clean
	rm -rf $(STAMPS)/venv $(STAMPS)/apt
