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
	@# pip itself first: the venv's pip 23 would install the editable project the old way
	$(BIN)/python -m pip install --quiet --disable-pip-version-check pip==26.3 setuptools==65.5.0 wheel==0.45.1
	$(BIN)/python -m pip install --quiet --disable-pip-version-check \
		-r requirements.txt -r requirements-dev.txt -c constraints.txt
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $(STAMP)

# The main job (until the experiment campaign lands): the default fixed-point atlas, the
# paper's Section II figures and findings from it, and plans for the paper's six experiments.
run: $(STAMP)
	$(BIN)/tdrslip atlas --out $(OUT)/atlas.json
	$(BIN)/tdrslip report --atlas $(OUT)/atlas.json --out $(OUT)/report
	@for d in none 500k 1M; do for s in 1.5 2.0; do \
		echo "--- plan: $$s m/s, damper $$d"; \
		$(BIN)/tdrslip plan --speed $$s --damper $$d --atlas $(OUT)/atlas.json || true; \
	done; done
	@echo "outputs: $(OUT)/atlas.json, $(OUT)/report/report.md (figures beside it)"

lint: $(STAMP)
	$(BIN)/ruff check .

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP)
	$(BIN)/python -m pytest

test: lint typecheck pytest

bench: $(STAMP)
	@for b in benchmarks/*.py; do echo "=== $$b"; $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) build install log
