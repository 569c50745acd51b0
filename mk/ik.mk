# Robust inverse kinematics (rust/src/ik_robust.rs, cpp/src/ik_robust.cpp, capi/src/ik.rs).
#
#   make test-ik          the solver's Rust tests (fixed-seed smoke of the properties, the
#                         no-allocation check) and the IK property fixtures through the Rust
#                         runner (part of `make test`; the C and C++ surfaces run the same
#                         fixtures in `make conformance` and their tests in test-capi)
#   make ik-fixtures      regenerate fixtures/ik/IKSolver.json (conformance/ik/generate_ik.py)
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
#   make bench-aik        every IK solution of a 6R arm (AnalyticIkSolver, docs/SPEC.md §11) on
#                         10,000 poses per robot (the UR5; a PUMA 560 from its DH table):
#                         FK of joint vectors drawn within the limits (bench/aik/make_poses.py),
#                         the same poses for every contestant, each timing per pose the call
#                         that returns all solutions — rust_aik (Rust), cpp_aik (native C++,
#                         linked from the installed library), capi_aik (a C program against
#                         the installed C ABI, static, via pkg-config: no LTO across the
#                         boundary), py_aik (modern_robotics_rs per call), py_ikgeo (PyPI
#                         ik_geo 1.0.3), rust_ikgeo (crates.io ik-geo 0.1.2), rust_ik (our
#                         numerical IkSolver, guess 0 clamped into the limits: one solution);
#                         bench/ik/driver.py's interleaved rounds (AIK_PASSES passes of each
#                         chunk), all workers pinned to IK_CPU; bench/aik/aik_report.py checks
#                         every solution (FK recomputed, θ* found modulo a turn, the solution
#                         count distribution) and writes build/bench/aik.json, aik.md, aik.svg.
#                         The targets, judged on the medians of the per-round ratios (✓/✗ in
#                         aik.md):
#                           py_aik    ≤ 0.5 × py_ikgeo     (Python, all solutions, per call)
#                           rust_aik  ≤ 0.1 × rust_ik      (all solutions vs one numerical)
#                           cpp_aik   ≤ 1.15 × rust_aik
#                           capi_aik  ≤ 1.1 × rust_aik
#                           rust_aik  ≤ 0.5 × rust_ikgeo
#                         Not part of `make test`.
#   make bench-aik-quick  the same on 1,000 poses per robot (AIK_POSES=1000)
#   make aik-bench-profile  where each native all-solutions call spends its instructions
#                         (callgrind: instructions per call and the top functions, rust_aik,
#                         rust_ikgeo, cpp_aik, capi_aik; this VM has no hardware counters for
#                         perf); writes build/bench/aik-profile.md. Needs the poses (a
#                         bench-aik run, or aik-bench-poses)
#   make aik-bench-selftest  bench-aik's bookkeeping (bench/aik/test_aik_bench.py: the FK
#                         check, θ* modulo a turn, the count distribution, the ratio targets,
#                         IK-Geo's form of the chains, the driver's passes; no timing); run
#                         before every bench-aik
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

.PHONY: test-ik ik-fixtures bench-ik bench-ik-quick bench-ik-stability ik-bench-build \
        ik-bench-deps ik-bench-targets ik-bench-selftest \
        bench-aik bench-aik-quick aik-bench-build aik-bench-deps aik-bench-install \
        aik-bench-poses aik-bench-selftest aik-bench-profile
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
$(IK_BENCH_DIR)/bench_ik: bench/ik/cpp/bench_ik.cpp bench/ik/cpp/queries.hpp cpp/src/ik_robust.cpp \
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

# --- make bench-aik ----------------------------------------------------------------------
# Everything under build/bench/aik: the poses and results, the bench venv (ik_geo and
# modern_robotics_rs), a CMake build of the C++ library and the C ABI alone (no tests,
# conformance or benchmarks) installed into build/bench/aik/install, and the C and C++
# workers built against that installation as a downstream user would.
AIK_DIR       := $(BUILD)/bench/aik
AIK_OUT       := $(BUILD)/bench
AIK_POSES     ?= 10000
AIK_PASSES    ?= 10
AIK_ROBOTS    := UR5 PUMA560
AIK_VENV      := $(AIK_DIR)/venv
AIK_PY        := $(AIK_VENV)/bin/python
AIK_CMAKE     := $(AIK_DIR)/cmake
AIK_PREFIX    := $(AIK_DIR)/install
AIK_PKG       := PKG_CONFIG_PATH=$(AIK_PREFIX)/lib/pkgconfig pkg-config
AIK_WORKERS   := --worker "rust=$(ROOT)/target/release/mr_bench_aik --worker {queries}" \
                 --worker "cpp=$(AIK_DIR)/bench_aik --worker {queries}" \
                 --worker "c=$(AIK_DIR)/bench_aik_capi --worker {queries}" \
                 --worker "python=$(AIK_PY) $(ROOT)/bench/aik/bench_py.py --worker {queries}"
AIK_DRIVER    := $(PYTHON) bench/ik/driver.py --targets-dir $(AIK_DIR) --robots $(AIK_ROBOTS) \
                 --cpu $(IK_CPU) --passes $(AIK_PASSES) \
                 $(if $(IK_ROUNDS),--rounds $(IK_ROUNDS)) $(if $(IK_SEED),--seed $(IK_SEED)) \
                 $(AIK_WORKERS)

aik-bench-deps: deps-venv deps-rust $(AIK_VENV)/.installed $(AIK_VENV)/.python-rs

$(AIK_VENV)/.installed: bench/aik/requirements.txt
	@test -x $(AIK_PY) || python3 -m venv $(AIK_VENV)
	$(AIK_PY) -m pip install -q --disable-pip-version-check -r bench/aik/requirements.txt
	@touch $@

# modern_robotics_rs (contestant py_aik), rebuilt when its sources or the crate's change; a
# package that does not build leaves py_aik out (the report says "not run"), as in make bench.
$(AIK_VENV)/.python-rs: $(AIK_VENV)/.installed $(MR_PY_SOURCES)
	@if CARGO_BUILD_JOBS=$(JOBS) $(AIK_PY) -m pip install -q --disable-pip-version-check \
	  --force-reinstall --no-deps ./python; then touch $@; \
	else echo "bench-aik: ./python did not install; py_aik is left out"; \
	  $(AIK_PY) -m pip uninstall -q -y modern-robotics-rs || true; fi

# The C++ library and the C ABI, installed (the libraries, headers, pkg-config files); only
# the targets the installation needs are built (ALL would build the backend checks too).
aik-bench-install: deps-apt deps-rust
	cmake -S $(ROOT) -B $(AIK_CMAKE) -DCMAKE_BUILD_TYPE=Release -DMR_BUILD_TESTS=OFF \
	  -DMR_BUILD_CONFORMANCE=OFF -DMR_BUILD_BENCH=OFF > $(AIK_DIR)/cmake-configure.log
	cmake --build $(AIK_CMAKE) -j$(JOBS) --target modern_robotics_cpp modern_robotics_cpp_static \
	  modern_robotics_capi_cargo
	cmake --install $(AIK_CMAKE) --prefix $(AIK_PREFIX) > $(AIK_DIR)/cmake-install.log

aik-bench-build: aik-bench-deps aik-bench-install
	cargo build -j $(JOBS) --release --manifest-path bench/aik/rust/Cargo.toml --target-dir $(ROOT)/target
	@$(MAKE) --no-print-directory $(AIK_DIR)/bench_aik $(AIK_DIR)/bench_aik_capi

# A C program against the installed C ABI: its header and static library only, found
# through pkg-config, a plain C compiler at -O2 (the Rust side is the release build).
$(AIK_DIR)/bench_aik_capi: bench/aik/c/bench_aik_capi.c $(AIK_PREFIX)/lib/libmodern_robotics_capi.a
	cc -std=c99 -O2 -Wall -Wextra -Werror -pedantic $$($(AIK_PKG) --cflags modern_robotics_capi) \
	  bench/aik/c/bench_aik_capi.c $$($(AIK_PKG) --variable=libdir modern_robotics_capi)/libmodern_robotics_capi.a \
	  $$($(AIK_PKG) --static --libs-only-l modern_robotics_capi | sed 's/-lmodern_robotics_capi//') -o $@

# The C++ worker against the installed C++ library (static), as the C ABI's.
$(AIK_DIR)/bench_aik: bench/aik/cpp/bench_aik.cpp bench/ik/cpp/queries.hpp $(AIK_PREFIX)/lib/libmodern_robotics_cpp.a
	g++ -O2 -DNDEBUG -Wall -Wextra -Werror $$($(AIK_PKG) --cflags modern_robotics_cpp) \
	  bench/aik/cpp/bench_aik.cpp $$($(AIK_PKG) --variable=libdir modern_robotics_cpp)/libmodern_robotics_cpp.a \
	  $$($(AIK_PKG) --static --libs-only-l modern_robotics_cpp | sed 's/-lmodern_robotics_cpp//') -o $@

aik-bench-selftest: deps-venv
	$(PYTHON) -m pytest -q bench/aik/test_aik_bench.py

aik-bench-poses: deps-venv
	$(PYTHON) bench/aik/make_poses.py --out-dir $(AIK_DIR) --n $(AIK_POSES)

bench-aik: aik-bench-build aik-bench-selftest aik-bench-poses
	$(AIK_DRIVER) --out-dir $(AIK_DIR)
	$(PYTHON) bench/aik/aik_report.py --dir $(AIK_DIR) --out-dir $(AIK_OUT)

bench-aik-quick:
	$(MAKE) --no-print-directory bench-aik AIK_POSES=1000

aik-bench-profile: aik-bench-build
	@test -f $(AIK_DIR)/targets_UR5.txt || $(MAKE) --no-print-directory aik-bench-poses
	@command -v valgrind >/dev/null || { $(SUDO) apt-get update -qq; \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends valgrind; }
	$(PYTHON) bench/aik/profile.py --dir $(AIK_DIR) --out $(AIK_OUT)/aik-profile.md
