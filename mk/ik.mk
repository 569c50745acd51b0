# Robust inverse kinematics (rust/src/ik_robust.rs, cpp/src/ik_robust.cpp, capi/src/ik.rs).
#
#   make test-ik          the solver's Rust tests (fixed-seed smoke of the properties, the
#                         no-allocation check) and the IK property fixtures through the Rust
#                         runner (part of `make test`; the C and C++ surfaces run the same
#                         fixtures in `make conformance` and their tests in test-capi)
#   make ik-fixtures      regenerate fixtures/ik/IKSolver.json (conformance/ik/generate_ik.py)
#   make bench-ik         TRAC-IK's protocol on the UR5 and the Panda (10,000 queries each):
#                         Rust, C++, C ABI, IKinSpace, KDL NR_JL, RTB ik_LM; writes
#                         build/bench/ik.json, ik.md, ik.svg. Not part of `make test`.

IK_BENCH_DIR  := $(BUILD)/bench/ik
IK_BENCH_OUT  := $(BUILD)/bench
IK_QUERIES    ?= 10000
IK_CPU        ?= 1
IK_RTB_VENV   := $(IK_BENCH_DIR)/venv
IK_KDL_PKG    := liborocos-kdl-dev

.PHONY: test-ik ik-fixtures bench-ik ik-bench-build ik-bench-deps
TEST_TARGETS += test-ik

test-ik: deps-rust
	cargo test -j $(JOBS) --release --locked -p modern_robotics --test ik_robust --test ik_robust_alloc
	cargo test -j $(JOBS) --release --locked -p modern_robotics --lib ik_robust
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
	@mkdir -p $(IK_BENCH_DIR)
	g++ -std=c++17 -O3 -DNDEBUG -Wall -Wextra -Werror -I$(ROOT)/cpp/include -I$(ROOT)/capi/include \
	  -I/usr/include/eigen3 bench/ik/cpp/bench_ik.cpp cpp/src/ik_robust.cpp \
	  $(ROOT)/target/release/libmodern_robotics_capi.a -lorocos-kdl -larmadillo -lpthread -ldl -lm \
	  -o $(IK_BENCH_DIR)/bench_ik

bench-ik: ik-bench-build
	$(PYTHON) bench/ik/make_targets.py --out-dir $(IK_BENCH_DIR) --n $(IK_QUERIES)
	@set -e; for r in UR5 Panda; do \
	  echo "=== $$r ==="; \
	  taskset -c $(IK_CPU) $(ROOT)/target/release/mr_bench_ik $(IK_BENCH_DIR)/targets_$$r.txt $(IK_BENCH_DIR)/$$r; \
	  taskset -c $(IK_CPU) $(IK_BENCH_DIR)/bench_ik $(IK_BENCH_DIR)/targets_$$r.txt $(IK_BENCH_DIR)/$$r; \
	  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 taskset -c $(IK_CPU) $(IK_RTB_VENV)/bin/python \
	    bench/ik/bench_rtb.py $(IK_BENCH_DIR)/targets_$$r.txt $(IK_BENCH_DIR)/$$r; \
	done
	$(PYTHON) bench/ik/report.py --dir $(IK_BENCH_DIR) --out-dir $(IK_BENCH_OUT)
