# safeplan: the two commands a newcomer needs are `make run` and `make test`.
SHELL := /bin/bash
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
EXTRAS := dev,gnn,bridge,eval
# The CPU build of torch, installed before the extras so that nothing pulls a CUDA one.
TORCH ?= torch==2.13.0
PYTEST_ARGS ?=

.PHONY: train-gat fmt install run test lint typecheck unit integration contract api api-check bench eval eval-quick eval-safety eval-language eval-dialogue up down compose-check clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip

# Reinstall only when the project metadata changed.
$(STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet "$(TORCH)"
	$(PY) -m pip install --quiet -e ".[$(EXTRAS)]"
	touch $(STAMP)

install: $(STAMP) ## create .venv and install the project with every extra

run: install ## start the embedded stack with the home scene (Ctrl-C stops it)
	$(PY) -m services.stack up --scene home

test: install lint typecheck ## ruff, mypy and the whole test suite (what CI runs)
	$(PY) -m pytest $(PYTEST_ARGS)

lint: install
	$(VENV)/bin/ruff check services tests bench
	$(VENV)/bin/ruff format --check services tests bench

typecheck: install
	$(VENV)/bin/mypy

unit: install
	$(PY) -m pytest tests/unit $(PYTEST_ARGS)

integration: install
	$(PY) -m pytest tests/integration $(PYTEST_ARGS)

# HTTP-only tests against a running stack: SAFEPLAN_EKG_URL=http://host:8001 make contract
contract: install
	$(PY) -m pytest tests/contract $(PYTEST_ARGS)

api: install ## regenerate api/openapi/*.json and api/schemas/*.schema.json
	$(PY) -m services.apispec write

api-check: install
	$(PY) -m services.apispec check

bench: install ## benchmarks; figures printed and written to bench/results/
	$(PY) bench/ekg.py
	$(PY) bench/validator.py
	$(PY) bench/planner.py
	$(PY) bench/bridge.py
	$(PY) bench/load.py
	$(PY) bench/safety.py
	$(PY) bench/language.py
	$(PY) bench/dialogue.py

eval: install ## the paper's evaluation: every scenario, every ablation (bench/results/eval.md)
	$(PY) -m services.evaluation

eval-quick: install ## a subset of it in two configurations (what `make test` runs too)
	$(PY) -m services.evaluation --quick

eval-safety: install ## the plan-level safety suite (eval/scenarios/safety/): refused %, per family
	$(PY) bench/safety.py

eval-language: install ## the instruction-level language suite (eval/scenarios/language/)
	$(PY) bench/language.py

eval-dialogue: install ## clarification calibrated on ../shared/eval/ambik_calib (asked / over-asked / resolved)
	$(PY) bench/dialogue.py

train-gat: install ## train the safety GAT (CPU, ~1 min); writes weights and model card
	$(PY) -m services.validator.attention.train

up: ## the full stack on Neo4j + Redis with docker compose
	docker compose up -d --build

down:
	docker compose down

# Parses docker-compose.yml without a Docker engine. docker-compose 1.29 gets its own
# venv: it pins PyYAML<6, whose sdist only builds with Cython<3 and no build isolation.
compose-check:
	test -x .compose-venv/bin/docker-compose || ( \
	  $(PYTHON) -m venv .compose-venv && \
	  .compose-venv/bin/pip install --quiet wheel "cython<3" && \
	  .compose-venv/bin/pip install --quiet --no-build-isolation "pyyaml==5.4.1" && \
	  .compose-venv/bin/pip install --quiet docker-compose )
	.compose-venv/bin/docker-compose -f docker-compose.yml config --quiet && echo "docker-compose.yml: valid"

clean:
	rm -rf $(VENV) .mypy_cache .ruff_cache .pytest_cache

fmt: install ## apply ruff's fixes and formatting
	$(VENV)/bin/ruff check --fix services tests bench
	$(VENV)/bin/ruff format services tests bench
