# Robust inverse kinematics (rust/src/ik_robust.rs, cpp/src/ik_robust.cpp, capi/src/ik.rs).
#
#   make test-ik          the solver's Rust tests (fixed-seed smoke of the properties, the
#                         no-allocation check) and the IK property fixtures through the Rust
#                         runner (part of `make test`; the C and C++ surfaces run the same
#                         fixtures in `make conformance` and their tests in test-capi)
#   make ik-fixtures      regenerate fixtures/ik/IKSolver.json (conformance/ik/generate_ik.py)
#   make analytic-fixtures  regenerate fixtures/ik/Subproblems.json and IKinAnalytic.json
#                         (conformance/ik/generate_analytic.py: mpmath, ik_geo, the reference
#                         and Pinocchio in build/urdf-venv; about two minutes)
#   make analytic-fixtures-check  regenerate them into build/ and compare with the committed
#                         files at 1e-12 (part of test-urdf)
#   make bench-ik         TRAC-IK's protocol on the UR5 and the Panda (10,000 queries each):
#                         Rust, C++, C ABI, IKinSpace, KDL NR_JL, RTB ik_LM, timed in
#                         interleaved rounds by bench/ik/driver.py (every contestant on the
#                         same chunk of queries each round, order shuffled per round, all
#                         workers pinned to IK_CPU); writes build/bench/ik.json, ik.md, ik.svg.
#                         Not part of `make test`.
#   make bench-ik-quick   the same on 1,000 queries per robot (10 rounds): for developers
#   make ik-bench-selftest  the benchmark's bookkeeping checks (bench/ik/test_ik_bench.py:
#                         rounds cover every query once, per-round ratio statistics; no
#                         timing); run before every bench-ik
#   make bench-ik-stability  three runs (build/bench/ik-stability/run-{1,2,3}), per robot and
#                         ratio the three values, their largest deviation, verdict ±10 %
#                         (IK_QUERIES=1000 for three quick runs)
#
# IK_QUERIES (10000), IK_ROUNDS (default about 100 queries a round), IK_SEED (the shuffles'
# seed; default from the clock, recorded), IK_CPU (1) the CPU the workers are pinned to.
# Timing refuses to start when the 1-minute load average is above MR_BENCH_MAX_LOAD (0.5),
# after waiting up to MR_BENCH_SETTLE (300) seconds for it to fall.

IK_BENCH_DIR  := $(BUILD)/bench/ik
IK_BENCH_OUT  := $(BUILD)/bench
IK_QUERIES    ?= 10000
IK_CPU        ?= 1
IK_RTB_VENV   := $(IK_BENCH_DIR)/venv
IK_KDL_PKG    := liborocos-kdl-dev
IK_ROUNDS     ?=
IK_SEED       ?=
IK_STABILITY  := $(IK_BENCH_OUT)/ik-stability
# The driver's workers, one per family; {queries} is the robot's query file.
IK_WORKERS    := --worker "rust=$(ROOT)/target/release/mr_bench_ik --worker {queries}" \
                 --worker "cpp=$(IK_BENCH_DIR)/bench_ik --worker {queries}" \
                 --worker "rtb=$(IK_RTB_VENV)/bin/python $(ROOT)/bench/ik/bench_rtb.py --worker {queries}"
IK_DRIVER     := $(PYTHON) bench/ik/driver.py --targets-dir $(IK_BENCH_DIR) --cpu $(IK_CPU) \
                 $(if $(IK_ROUNDS),--rounds $(IK_ROUNDS)) $(if $(IK_SEED),--seed $(IK_SEED)) \
                 $(IK_WORKERS)

.PHONY: analytic-fixtures analytic-fixtures-check
.PHONY: test-ik ik-fixtures bench-ik bench-ik-quick bench-ik-stability ik-bench-build \
        ik-bench-deps ik-bench-targets ik-bench-selftest
TEST_TARGETS += test-ik

test-ik: deps-rust
	cargo test -j $(JOBS) --release --locked -p modern_robotics --test ik_robust --test ik_robust_alloc \
	  --test analytic_ik --test analytic_ik_alloc
	cargo test -j $(JOBS) --release --locked -p modern_robotics --lib ik_robust
	cargo test -j $(JOBS) --release --locked -p modern_robotics --lib analytic_ik
	cargo build -j $(JOBS) --release --locked -p mr_conformance
	$(ROOT)/target/release/mr_conformance fixtures/ik/IKSolver.json

ik-fixtures: deps-venv
	$(PYTHON) conformance/ik/generate_ik.py --out fixtures/ik/IKSolver.json

ANALYTIC_REGEN := $(BUILD)/analytic-fixtures-regen

analytic-fixtures: deps-urdf
	$(URDF_PYTHON) conformance/ik/generate_analytic.py --out fixtures/ik

analytic-fixtures-check: deps-urdf
	@rm -rf $(ANALYTIC_REGEN) && mkdir -p $(ANALYTIC_REGEN)
	$(URDF_PYTHON) conformance/ik/generate_analytic.py --out $(ANALYTIC_REGEN)
	$(URDF_PYTHON) conformance/compare_fixtures.py --glob '*.json' --exclude IKSolver.json \
	  fixtures/ik $(ANALYTIC_REGEN)

ik-bench-deps: deps-venv
	@dpkg -s $(IK_KDL_PKG) >/dev/null 2>&1 || { $(SUDO) apt-get update -qq; \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $(IK_KDL_PKG); }
	@test -x $(IK_RTB_VENV)/bin/python || python3 -m venv $(IK_RTB_VENV)
	@$(IK_RTB_VENV)/bin/python -m pip install -q --disable-pip-version-check -r bench/ik/requirements.txt

ik-bench-build: ik-bench-deps
	cargo build -j $(JOBS) --release --locked -p modern_robotics_capi
	cargo build -j $(JOBS) --release --manifest-path bench/ik/rust/Cargo.toml --target-dir $(ROOT)/target
	@$(MAKE) --no-print-directory $(IK_BENCH_DIR)/bench_ik

# The C++ harness, rebuilt only when a source, a header or the C ABI's library changed (a
# build just before timing lifts the load average the driver waits on).
$(IK_BENCH_DIR)/bench_ik: bench/ik/cpp/bench_ik.cpp cpp/src/ik_robust.cpp \
    $(wildcard cpp/include/modern_robotics/*.hpp) capi/include/modern_robotics.h \
    $(ROOT)/target/release/libmodern_robotics_capi.a
	@mkdir -p $(IK_BENCH_DIR)
	g++ -std=c++17 -O3 -DNDEBUG -Wall -Wextra -Werror -I$(ROOT)/cpp/include -I$(ROOT)/cpp/src -I$(ROOT)/capi/include \
	  -I/usr/include/eigen3 bench/ik/cpp/bench_ik.cpp cpp/src/ik_robust.cpp \
	  $(ROOT)/target/release/libmodern_robotics_capi.a -lorocos-kdl -larmadillo -lpthread -ldl -lm \
	  -o $@

ik-bench-selftest: deps-venv
	$(PYTHON) -m pytest -q bench/ik/test_ik_bench.py

ik-bench-targets: deps-venv
	$(PYTHON) bench/ik/make_targets.py --out-dir $(IK_BENCH_DIR) --n $(IK_QUERIES)

bench-ik: ik-bench-build ik-bench-selftest ik-bench-targets
	$(IK_DRIVER) --out-dir $(IK_BENCH_DIR)
	$(PYTHON) bench/ik/report.py --dir $(IK_BENCH_DIR) --out-dir $(IK_BENCH_OUT)

bench-ik-quick:
	$(MAKE) --no-print-directory bench-ik IK_QUERIES=1000

bench-ik-stability: ik-bench-build ik-bench-selftest ik-bench-targets
	$(PYTHON) bench/ik/stability.py --runs 3 --targets-dir $(IK_BENCH_DIR) \
	  --out-dir $(IK_STABILITY) -- $(IK_DRIVER)
