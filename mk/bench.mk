# Benchmarks side by side: our Rust crate (and its Model), our C++ library (and mr::Model),
# our C ABI (and its mr_model handle), the Python reference (and modern_robotics_rs when
# python/ has a package) and Pinocchio, on the same random states of the UR5 and the
# Panda, timed in interleaved rounds under one driver (bench/driver.py).
#
#   make bench                  install, build, check every contestant against the
#                               reference, time (full: 300 rounds, about 7 minutes), write
#                               build/bench/compare.{json,md,svg}
#   make bench-quick            the same with 24 short rounds (MR_BENCH_QUICK=1): for developers
#   make bench-check            build and run only the pre-timing checks of every worker
#   make bench-check-stability  the whole comparison three times, every ratio side by side
#                               (MR_BENCH_QUICK=1 for three quick runs)
#   make bench-criterion        the Rust crate's and the C ABI's criterion benches (cargo bench)
#
# Timing refuses to start when the 1-minute load average is above 0.5
# (MR_BENCH_MAX_LOAD=... to override). MR_BENCH_CPU picks the CPU the workers are pinned to.
# Not part of `make test` (a cold build of the Pinocchio harness alone takes minutes).
# See bench/README.md.

BENCH_DIR      := $(BUILD)/bench
BENCH_VENV     := $(BUILD)/bench-venv
BENCH_PY       := $(BENCH_VENV)/bin/python
BENCH_STATES   := $(BENCH_DIR)/states.json
BENCH_CMAKE    := $(BENCH_DIR)/cmake
BENCH_PIN      := $(BENCH_DIR)/pinocchio
# Pinocchio's prefix inside the bench venv (pip's cmeel packages install there).
BENCH_CMEEL     = $(shell $(BENCH_PY) -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix
BENCH_RUST_WORKER := $(ROOT)/target/release/mr_bench_worker
# The workers of the interleaved driver, one per contestant family.
BENCH_WORKERS  := --worker "rust=$(BENCH_RUST_WORKER)" \
                  --worker "cpp=$(BENCH_CMAKE)/bench/mr_cpp_bench --worker" \
                  --worker "pinocchio=$(BENCH_PIN)/pinocchio_bench --worker" \
                  --worker "python=$(BENCH_PY) $(ROOT)/bench/python/worker.py"
BENCH_DRIVER   := $(BENCH_PY) bench/driver.py --states $(BENCH_STATES) $(BENCH_WORKERS)

.PHONY: bench bench-quick bench-deps bench-build bench-check bench-check-stability \
        bench-states bench-criterion

bench-deps: deps-apt deps-rust $(BENCH_VENV)/.installed $(BENCH_VENV)/.python-rs

$(BENCH_VENV)/.installed: bench/requirements.txt
	@test -x $(BENCH_PY) || python3 -m venv $(BENCH_VENV)
	$(BENCH_PY) -m pip install -q --disable-pip-version-check -r bench/requirements.txt
	@touch $@

# The Python package over the Rust crate (column python_rs), when python/ has one: installed
# into the bench venv; without it the column is left out quietly. A package that does not
# build is reported and left out too (the other columns do not depend on it).
BENCH_PYRS_SRC := $(wildcard python/pyproject.toml python/Cargo.toml python/src/*.rs python/*/*.py \
                    rust/Cargo.toml rust/src/*.rs rust/src/*/*.rs) Cargo.lock
$(BENCH_VENV)/.python-rs: $(BENCH_VENV)/.installed $(BENCH_PYRS_SRC)
	@if [ -f python/pyproject.toml ]; then \
	  echo "installing ./python (modern_robotics_rs) into the bench venv"; \
	  $(BENCH_PY) -m pip install -q --disable-pip-version-check --force-reinstall --no-deps ./python \
	    || echo "bench: ./python did not install; the python_rs column is left out"; \
	fi
	@touch $@

bench-states: $(BENCH_STATES)

$(BENCH_STATES): bench/python/make_states.py bench/python/derivative_oracle.py fixtures/robots/ur5.json fixtures/robots/panda.json $(BENCH_VENV)/.installed
	@mkdir -p $(BENCH_DIR)
	$(BENCH_PY) bench/python/make_states.py --out $@

# Our C++ library and its harness: the top-level project with MR_BUILD_BENCH=ON in a build
# directory of its own (so the shared build/cmake keeps its cache); no -march=native, like
# every other column.
# Pinocchio: a standalone project, never with -march=native (its PyPI libraries are
# baseline x86-64).
# The Rust worker: release profile (the workspace's: codegen-units 1, thin LTO).
bench-build: bench-deps
	cmake -S . -B $(BENCH_CMAKE) -DCMAKE_BUILD_TYPE=Release -DMR_BUILD_BENCH=ON \
	  -DMR_BUILD_TESTS=OFF -DMR_BUILD_CAPI=OFF -DMR_BUILD_CONFORMANCE=OFF >/dev/null
	cmake --build $(BENCH_CMAKE) --target mr_cpp_bench -j$(JOBS)
	cmake -S bench/pinocchio -B $(BENCH_PIN) -DCMAKE_BUILD_TYPE=Release \
	  -DCMAKE_PREFIX_PATH="$(BENCH_CMEEL)" >/dev/null
	cmake --build $(BENCH_PIN) -j$(JOBS)
	cargo build --release -q -p mr_bench --bin mr_bench_worker -j$(JOBS)

bench-check: bench-build $(BENCH_STATES)
	$(BENCH_DRIVER) --check-only

bench: bench-build $(BENCH_STATES)
	$(BENCH_DRIVER) --out $(BENCH_DIR)/results.json
	$(BENCH_PY) bench/compare.py --results $(BENCH_DIR)/results.json --out-dir $(BENCH_DIR)

bench-quick: bench-build $(BENCH_STATES)
	$(BENCH_DRIVER) --quick --out $(BENCH_DIR)/results.json
	$(BENCH_PY) bench/compare.py --results $(BENCH_DIR)/results.json --out-dir $(BENCH_DIR)

bench-check-stability: bench-build $(BENCH_STATES)
	$(BENCH_PY) bench/stability.py --runs 3 --out-dir $(BENCH_DIR)/stability -- $(BENCH_DRIVER)

# The criterion benches (one surface at a time, not interleaved): a quick look at the Rust
# crate or the C ABI alone. MR_BENCH_QUICK=1 shortens them.
bench-criterion: bench-deps $(BENCH_STATES)
	MR_BENCH_STATES=$(BENCH_STATES) cargo bench -p mr_bench --bench rust --bench capi -j$(JOBS) \
	  -- --noplot 2>&1 | grep -v '^Benchmarking '
