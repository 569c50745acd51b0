# The Python package modern_robotics_rs (python/: pyo3 + numpy, built by maturin).
#
#   make python-install   build the package (release) and pip-install it into the venv
#                         (the project's .venv by default; MR_PY_VENV=dir for another one);
#                         rebuilt only when its sources or the crate's change
#   make test-python      python-install, then cargo fmt/clippy of the extension and pytest
#                         python/tests (the reference's docstring examples, a reference
#                         script with only the import changed, bad inputs, Model and the
#                         batched calls, the derivatives against central differences, the
#                         iLQR example examples/python/ilqr_swingup.py); part of `make test`
#   make test-python-fresh  what a user does: a new venv (build/python-fresh) with only the
#                         reference and the test requirements, `pip install ./python` (pip's
#                         own isolated build through maturin), then the reference's docstring
#                         examples against the installed package, run from outside the source
#                         tree; part of `make test`
#   make bench-python     batched UR5 FK over 10^6 states: the per-call loop, the batch on a
#                         pool of one thread and on one of every usable core (and of two),
#                         timed in interleaved rounds (medians, quartiles, the per-round
#                         speed-up all cores / one thread), with the CPU model, cores and
#                         load; writes build/bench/python-batched.json. Needs an idle
#                         machine for the multi-core figure. With MR_PY_TORCH=1 also
#                         installs pytorch-mr (and torch, ~5 GB; python/requirements-torch.txt)
#                         and times its batched FKinSpace in the same rounds, e.g.
#                         make bench-python MR_PY_TORCH=1 MR_PY_VENV=build/torch-venv
#                         (MR_PY_BENCH_N states, MR_PY_BENCH_ROUNDS rounds)
#
# Needs the Rust toolchain (deps-rust) and pip's access to PyPI for maturin (pinned in
# python/pyproject.toml) and the test requirements (python/requirements-test.txt).

MR_PY_VENV    ?= $(VENV)
MR_PY         := $(MR_PY_VENV)/bin/python
MR_PY_STAMP   := $(MR_PY_VENV)/.modern_robotics_rs-installed
MR_PY_SOURCES := $(shell find python/src python/modern_robotics_rs rust/src -type f 2>/dev/null) \
                 python/Cargo.toml python/pyproject.toml rust/Cargo.toml Cargo.lock
MR_PY_BENCH_N ?= 1000000
MR_PY_BENCH_ROUNDS ?= 25

.PHONY: python-install test-python test-python-fresh bench-python
TEST_TARGETS += test-python test-python-fresh

MR_PY_FRESH := $(BUILD)/python-fresh

python-install: deps-venv deps-rust $(MR_PY_STAMP)

$(MR_PY_STAMP): $(MR_PY_SOURCES) python/requirements-test.txt conformance/requirements.txt
	@test -x $(MR_PY) || python3 -m venv $(MR_PY_VENV)
	$(MR_PY) -m pip install -q --disable-pip-version-check -r conformance/requirements.txt \
	  -r python/requirements-test.txt
	CARGO_BUILD_JOBS=$(JOBS) $(MR_PY) -m pip install -q --disable-pip-version-check \
	  --force-reinstall --no-deps ./python
	@touch $@

test-python: python-install
	cargo fmt -p modern_robotics_py -- --check
	cargo clippy -q --locked -j $(JOBS) -p modern_robotics_py --all-targets -- -D warnings
	cargo test -q --release --locked -j $(JOBS) -p modern_robotics_py
	MPLBACKEND=Agg $(MR_PY) -m pytest -q python/tests

test-python-fresh: deps-rust
	rm -rf $(MR_PY_FRESH)
	python3 -m venv $(MR_PY_FRESH)
	$(MR_PY_FRESH)/bin/python -m pip install -q --disable-pip-version-check \
	  -r conformance/requirements.txt -r python/requirements-test.txt
	CARGO_BUILD_JOBS=$(JOBS) $(MR_PY_FRESH)/bin/python -m pip install -q \
	  --disable-pip-version-check ./python
	cd $(MR_PY_FRESH) && $(MR_PY_FRESH)/bin/python -c \
	  "import modern_robotics_rs as m, sys; assert m.__file__.startswith(sys.prefix), m.__file__"
	cd $(MR_PY_FRESH) && MPLBACKEND=Agg $(MR_PY_FRESH)/bin/python -m pytest -q -p no:cacheprovider \
	  $(ROOT)/python/tests/test_docstring_examples.py

bench-python: python-install
	@if [ "$(MR_PY_TORCH)" = 1 ]; then \
	  $(MR_PY) -m pip install -q --disable-pip-version-check -r python/requirements-torch.txt; fi
	@mkdir -p $(BUILD)/bench
	MR_PY_TORCH=$(MR_PY_TORCH) $(MR_PY) python/bench/batched.py --states $(MR_PY_BENCH_N) \
	  --rounds $(MR_PY_BENCH_ROUNDS) --out $(BUILD)/bench/python-batched.json
export MR_PYTHON := $(abspath $(MR_PY))
