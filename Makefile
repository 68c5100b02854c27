# Two commands do all the set-up on a fresh machine:
#   make run    runs the main job
#   make test   runs lint, type checks and the tests
# Each creates .venv on first use; a second call with everything in place starts at once.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
OUT ?= results

.PHONY: run test lint typecheck pytest bench clean

$(STAMP): requirements.txt requirements-dev.txt constraints.txt setup.py setup.cfg
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check \
		-r requirements.txt -r requirements-dev.txt -c constraints.txt
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $(STAMP)

run: $(STAMP)
	$(BIN)/tdrslip fixed-points --k 5 --c 1.0 --tau 0.3 --beta-deg 70:88:1 --out $(OUT)/fixed_points.json
	@echo "output: $(OUT)/fixed_points.json"

lint: $(STAMP)
	$(BIN)/ruff check .

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP)
	$(BIN)/python -m pytest

test: lint typecheck pytest

bench: $(STAMP)
	$(BIN)/python benchmarks/return_map.py

clean:
	rm -rf $(VENV) build install log
