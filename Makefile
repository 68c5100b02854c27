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

# The main job: the fixed-point atlas (fast when it exists), the paper's full running campaign in
# simulation (all 5 runs of each of the six experiments, issue 16; nodes forked from a warm zygote)
# with its analysis and summary table, then the atlas report (Section II figures and findings).
# The campaign exits 3 when some runs failed (recorded with their reasons): not an error here.
run: $(STAMP)
	$(BIN)/tdrslip atlas --out $(OUT)/atlas.json
	$(BIN)/tdrslip campaign run --all --out $(OUT)/campaign || test $$? -eq 3
	$(BIN)/tdrslip report --atlas $(OUT)/atlas.json --out $(OUT)/report
	@echo "outputs: $(OUT)/atlas.json; campaign $(OUT)/campaign/<experiment>/run_k/ (run.json, bag, logs);"
	@echo "         analysis $(OUT)/campaign/analysis/ (summary.md, summary.json, fig8_strides.png, fig9_pitch.png);"
	@echo "         atlas report $(OUT)/report/report.md (figures beside it)"

lint: $(STAMP)
	$(BIN)/ruff check .

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP)
	$(BIN)/python -m pytest

test: lint typecheck pytest

# Benchmarks that compare given inputs (bags, run folders, another tree) run by hand, not here.
BENCH_NEED_INPUT := analysis.py bag_identity.py dds_profile_ab.py kernel_ab.py yaw_per_stride.py

bench: $(STAMP)
	@for b in benchmarks/*.py; do \
		case " $(BENCH_NEED_INPUT) " in *" $$(basename $$b) "*) echo "=== $$b: needs inputs, see its docstring"; continue;; esac; \
		echo "=== $$b"; $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) build install log
