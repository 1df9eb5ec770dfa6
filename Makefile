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

.PHONY: help setup build demo test test-rust test-python test-fuzz lint bench bench-all fuzz clean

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
	@# No pip cache: the wheels (torch's are ~4.7 GB) would sit on disk twice,
	@# and a rerun reuses the installed .venv/ anyway.
	@echo "setup: installing Python packages (torch is ~4.7 GB the first time)"
	$(PY) -m pip install -q --no-cache-dir --upgrade pip
	$(PY) -m pip install -q --no-cache-dir -r sim_adapters/requirements.txt
	$(PY) -m pip install -q --no-deps --no-build-isolation -e sim_adapters
	@# tch links the wheel's libtorch through this link (see .cargo/config.toml).
	ln -sfn "$$($(PY) -c 'import torch, os; print(os.path.dirname(torch.__file__))')" $(VENV)/libtorch
	@touch $@

build: $(STAMPS)/venv ## Build the workspace in release mode.
	cargo build --release --workspace

SHIPPED_MODEL := models/compact-mujoco.safetensors
DEMO_ROUTES := --scenario test-town2-0 --scenario test-pedestrian-0
demo: setup ## The main job: the shipped Detrive model drives MuJoCo test routes over Zenoh, scored.
	@echo "Detrive demo: the shipped compact Detrive model ($(SHIPPED_MODEL), trained here by imitation"
	@echo "of the RL expert on MuJoCo plus two DAgger iterations with it) drives two test routes no training saw:"
	@echo "the simulator (python -m detrive_sim.mujoco) and the agent (detrive) are separate processes"
	@echo "talking over Zenoh in lockstep; the leaderboard rules score every route."
	./target/release/detrive eval --policy $(SHIPPED_MODEL) $(DEMO_ROUTES) --out runs/demo-model
	@echo "For comparison, the privileged expert on the same routes:"
	./target/release/detrive eval --policy expert $(DEMO_ROUTES) --out runs/demo-expert
	@echo "results: runs/demo-model/results.json, runs/demo-expert/results.json; logs beside them;"
	@echo "each route's driven trajectory over the map, infractions marked: runs/demo-model/plots/*.png"
	@echo "the front camera with the model's predicted waypoints, target point and detected boxes drawn in:"
	@echo "  runs/demo-model/video/*.gif"
	@echo "the model's training log and loss curve: models/compact-mujoco/train_log.json, loss.svg"

test: setup test-rust test-python test-fuzz ## Run the whole test suite (Rust, Python, bounded fuzzing).

test-rust: $(STAMPS)/venv
	cargo test --release --workspace

test-python: $(STAMPS)/venv
	cd sim_adapters && ../$(PY) -m pytest

lint: $(STAMPS)/venv ## cargo fmt, clippy -D warnings, rustdoc -D warnings, ruff.
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
	$(VENV)/bin/ruff check sim_adapters agent/tools bench
	$(VENV)/bin/ruff format --check sim_adapters agent/tools bench

# Each step goes through bench/timed, which adds its wall time to
# bench/out/wall.tsv; bench/report.py prints them with the figures.
# `make bench` runs the comparisons issue 9 names (codec, bridge vs raw
# Zenoh, fleets with `detrive bench`, models and training vs PyTorch);
# `make bench-all` adds the deployments, a Rust simulator loop, the paper
# model's training, the released Detrive-II, the simulators and collection
# (about 200 s more), which the 15 minutes from a fresh clone left no room
# for on a slow hour. Each starts from an empty bench/out/, so the report
# never shows a figure of an earlier run.
T := bench/timed
define bench-core
	@rm -rf bench/out && mkdir -p bench/out
	@# Criterion's medians settle in 2 s, and 10,000 bootstrap resamples
	@# (its default: 100,000) serve the intervals: bench/out/wall.tsv's codec
	@# step, build done, 30 s with 3 s and the default, 20 s so. --workspace
	@# resolves features as the release build did, so the build reuses its
	@# dependencies (with -p detrive-protocol alone, serde, syn and the like
	@# were compiled again: 50 s of a fresh clone's bench).
	$(T) codec cargo bench --workspace --bench codec -- --warm-up-time 1 --measurement-time 2 --nresamples 10000
	$(T) codec-python -C sim_adapters ../$(PY) -m detrive_sim.bench_codec --json ../bench/out/codec-python.json
	$(T) bridge -C sim_adapters ../$(PY) -m detrive_sim.bench_bridge --repeats 5 --spin-us 250 \
	    --json ../bench/out/bridge.json
	$(T) fleet ./target/release/detrive bench --vehicles 1,8,32 --json bench/out/fleet.json
	$(T) fleet-model ./target/release/detrive bench --vehicles 1,4,8,12 --steps 100 \
	    --checkpoint $(SHIPPED_MODEL) --json bench/out/fleet-model.json
	@# The compact model is timed in the sweep below.
	$(T) models $(PY) agent/tools/bench_models.py --configs cilrs --batch 1,8 --iters 10 \
	    --json bench/out/models.json
	@# The goals' comparisons take turns, two rounds a side (--rounds: a spell of the
	@# machine running slower weighs on both sides, not on the one it fell in).
	$(T) models-sweep $(PY) agent/tools/bench_models.py --configs compact --batch 1,4,16,32 --matmul \
	    --rounds 2 --iters 10 --json bench/out/models-sweep.json
	@# Training: about 0.35 s a compact step (the paper's model, 5 s a step, is in bench-all).
	$(T) train $(PY) agent/tools/bench_models.py --train --configs compact --batch 32 --rounds 2 --iters 3 \
	    --warmup 2 --json bench/out/train.json
endef

bench: setup ## Benchmarks (figures, not gates): codec, bridge vs raw Zenoh, fleets, models and training vs PyTorch.
	$(bench-core)
	$(PY) bench/report.py

bench-all: setup ## `make bench` plus the deployments, a Rust simulator loop, the paper model's training, Released-II, MuJoCo, SUMO and expert collection.
	$(bench-core)
	$(T) topologies ./target/release/bench-topologies --steps 300 --repeats 3 --json bench/out/topologies.json
	@# What a native simulator runtime would cost: the step in Rust against a raw loop from Rust.
	$(T) rust-simulator-build cargo build --release --workspace --example rust_simulator_loop
	$(T) rust-simulator ./target/release/examples/rust_simulator_loop --detrive ./target/release/detrive \
	    --shm both --repeats 5 --json bench/out/rust-simulator.json
	@# The paper's model trains at about 5 s a step: one timed a side a round, after one warm-up.
	@# In two rounds it took 51-74 s of a fresh clone's make bench (836-863 s, with 8-9 min builds).
	$(T) train-paper $(PY) agent/tools/bench_models.py --train --configs paper --batch 8 --rounds 2 --iters 1 \
	    --warmup 1 --json bench/out/train-paper.json
	@# Released-II takes 0.1 s a frame: one warm-up iteration and 5 timed ones a point, each side.
	$(T) models-released $(PY) agent/tools/bench_models.py --configs released-ii --batch 1,8 --iters 5 --warmup 1 \
	    --json bench/out/models-released.json
	$(T) mujoco -C sim_adapters ../$(PY) -m detrive_sim.mujoco bench --vehicles 1,4 --summary-json ../bench/out/mujoco.json
	$(T) sumo -C sim_adapters ../$(PY) -m detrive_sim.sumo bench --vehicles 1,8 --steps 100 --summary-json ../bench/out/sumo.json
	$(T) collect -C sim_adapters ../$(PY) -m detrive_sim.mujoco.collect --scenario town-loop-0 --out ../bench/out/collect
	$(PY) bench/report.py

# Every decoder a remote peer reaches: message payloads (decode) and keys
# (keys). Seeds: the golden vectors and protocol/fuzz/seeds/; what the fuzzer
# finds goes to protocol/fuzz/corpus/ (not committed), crashes to artifacts/.
FUZZ_TARGETS := decode keys
FUZZ_SEEDS_decode := ../tests/vectors
FUZZ_SEEDS_keys := seeds/keys
FUZZ_SECONDS ?= 120
fuzz: ## Fuzz every decoder for FUZZ_SECONDS each (cargo-fuzz on the stable toolchain).
	@command -v cargo-fuzz >/dev/null || cargo install --locked cargo-fuzz
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p protocol/fuzz/corpus/$$t; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  seeds=$$(case $$t in decode) echo "$(FUZZ_SEEDS_decode)";; keys) echo "$(FUZZ_SEEDS_keys)";; esac); \
	  log=protocol/fuzz/fuzz-$$t.log; \
	  if (cd protocol/fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run $$t corpus/$$t $$seeds -- \
	      -max_total_time=$(FUZZ_SECONDS)) >$$log 2>&1; then \
	    grep -E '^(INFO: seed corpus|Done )' $$log; \
	  else tail -60 $$log; echo "fuzz: $$t failed (full log $$log, the input in protocol/fuzz/artifacts/$$t/)"; exit 1; fi; \
	done

test-fuzz: ## The bounded fuzz run of make test: every target for 30 s from its seeds.
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=30

clean: ## Remove build outputs and stamps (keeps .venv/).
	cargo clean
	rm -rf $(STAMPS)/venv $(STAMPS)/apt
