# Fuzzing (fuzz/, fuzz/README.md): libFuzzer targets built with Debian's clang 14.
#
#   make fuzz                each target for FUZZ_SECONDS seconds (default 60), starting from
#                            the seeds made from the fixtures; a crash stops the run and is
#                            left in build/fuzz/artifacts/ (copy it into fuzz/regressions/
#                            once understood)
#   make test-fuzz-smoke     part of `make test`: every file of fuzz/regressions/ replayed,
#                            then FUZZ_SMOKE_RUNS executions per target from the seeds with
#                            -seed=1 (a few seconds each)
#   make fuzz-diff-report    the differential target in report mode for FUZZ_SECONDS: every
#                            class of difference between the two backends is printed once,
#                            with an input, and the run goes on (MR_FUZZ_DIFF_REPORT)
#
# Targets: fuzz_capi (coverage-guided, the C ABI under ASan+UBSan, the Rust static library
# built with the sanitizer-coverage passes in its own target dir) and fuzz_diff (the C++
# library, built by the project's CMake with the same sanitizers, against the C ABI).
#
# FUZZ_DIFF_EXCLUDE: textbook names (comma-separated) whose outputs fuzz_diff does not
# compare in `make test-fuzz-smoke` and `make fuzz`. Empty by default: every function is
# compared (the last known difference, ScrewTrajectory at s = 0 for a subnormal rotation
# angle, is fixed). Set it to leave a function out while a difference is investigated.

FUZZ_CC           ?= clang-14
FUZZ_CXX          ?= clang++-14
FUZZ_APT_PACKAGES := clang-14 libclang-rt-14-dev libfuzzer-14-dev
FUZZ_DIR          := $(BUILD)/fuzz
FUZZ_SRC          := $(ROOT)/fuzz
FUZZ_TRIPLE       := x86_64-unknown-linux-gnu
FUZZ_CARGO_DIR    := $(FUZZ_DIR)/cargo
FUZZ_CAPI_LIB     := $(FUZZ_CARGO_DIR)/$(FUZZ_TRIPLE)/release/libmodern_robotics_capi.a
FUZZ_CPP_DIR      := $(FUZZ_DIR)/cpp
FUZZ_CPP_LIB      := $(FUZZ_CPP_DIR)/cpp/libmodern_robotics_cpp.a
FUZZ_SEEDS        := $(FUZZ_DIR)/seeds
FUZZ_ROBOT_SEEDS  := $(FUZZ_DIR)/robot-seeds
FUZZ_SAN          := -fsanitize=address,undefined -fno-sanitize-recover=undefined
FUZZ_CXXFLAGS     := -std=c++17 -O1 -g -Wall -Wextra -Werror -I$(ROOT)/capi/include \
                     -I$(ROOT)/cpp/include
FUZZ_LIBS         := -larmadillo -lpthread -ldl -lm
# The C++ importer's XML libraries (tinyxml2 builds the tree; expat checks the document).
FUZZ_URDF_LIBS    := -ltinyxml2 -lexpat
# The Rust side: sanitizer coverage (inline 8-bit counters, PC table, compare tracing) so
# libFuzzer is guided by Rust's branches, plus overflow checks and debug assertions so a
# wrapped size or a broken internal invariant becomes a panic (which the target reports).
# With an explicit --target, RUSTFLAGS skip build scripts and proc macros (not linked with
# libFuzzer).
FUZZ_RUSTFLAGS    := -C passes=sancov-module -C llvm-args=-sanitizer-coverage-level=3 \
                     -C llvm-args=-sanitizer-coverage-inline-8bit-counters \
                     -C llvm-args=-sanitizer-coverage-pc-table \
                     -C llvm-args=-sanitizer-coverage-trace-compares \
                     -C overflow-checks=on -C debug-assertions=on -C debuginfo=1
FUZZ_ENV          := ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1:abort_on_error=0 \
                     UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 RUST_BACKTRACE=0
FUZZ_SECONDS      ?= 60
FUZZ_SMOKE_RUNS   ?= 4000
FUZZ_MAX_LEN      ?= 65536
FUZZ_DIFF_EXCLUDE ?=

.PHONY: fuzz-deps fuzz-build fuzz-seeds fuzz test-fuzz-smoke fuzz-diff-report
TEST_TARGETS += test-fuzz-smoke

fuzz-deps: deps-apt
	@missing=""; for p in $(FUZZ_APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq; \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(FUZZ_CAPI_LIB): fuzz-deps deps-rust FORCE_FUZZ
	CARGO_TARGET_DIR=$(FUZZ_CARGO_DIR) RUSTFLAGS="$(FUZZ_RUSTFLAGS)" \
	  cargo build --release --locked -p modern_robotics_capi --target $(FUZZ_TRIPLE) -j $(JOBS)

$(FUZZ_CPP_LIB): fuzz-deps FORCE_FUZZ
	CC=$(FUZZ_CC) CXX=$(FUZZ_CXX) cmake -S $(ROOT) -B $(FUZZ_CPP_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DMR_BUILD_TESTS=OFF -DMR_BUILD_CAPI=OFF -DMR_BUILD_CONFORMANCE=OFF -DMR_BUILD_BENCH=OFF \
	  "-DCMAKE_CXX_FLAGS=$(FUZZ_SAN) -fsanitize=fuzzer-no-link" > $(FUZZ_DIR)/cpp-configure.log
	cmake --build $(FUZZ_CPP_DIR) -j$(JOBS) --target modern_robotics_cpp_static

.PHONY: FORCE_FUZZ
FORCE_FUZZ:

fuzz-build: $(FUZZ_CAPI_LIB) $(FUZZ_CPP_LIB)
	@mkdir -p $(FUZZ_DIR)
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer -DMR_FUZZ_DIFF=0 \
	  $(FUZZ_SRC)/mr_fuzz.cpp $(FUZZ_CAPI_LIB) $(FUZZ_LIBS) -o $(FUZZ_DIR)/fuzz_capi
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer -DMR_FUZZ_DIFF=1 \
	  $(FUZZ_SRC)/mr_fuzz.cpp $(FUZZ_CPP_LIB) $(FUZZ_CAPI_LIB) $(FUZZ_LIBS) -o $(FUZZ_DIR)/fuzz_diff
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer -DMR_FUZZ_DIFF=0 \
	  $(FUZZ_SRC)/robot_fuzz.cpp $(FUZZ_CAPI_LIB) $(FUZZ_LIBS) -o $(FUZZ_DIR)/fuzz_robot
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer -DMR_FUZZ_DIFF=1 \
	  $(FUZZ_SRC)/robot_fuzz.cpp $(FUZZ_CPP_LIB) $(FUZZ_CAPI_LIB) $(FUZZ_LIBS) $(FUZZ_URDF_LIBS) \
	  -o $(FUZZ_DIR)/fuzz_robot_diff

fuzz-seeds:
	@rm -rf $(FUZZ_SEEDS)
	python3 $(FUZZ_SRC)/make_seeds.py $(ROOT)/$(FIXTURES) $(FUZZ_SEEDS)
	@rm -rf $(FUZZ_ROBOT_SEEDS)
	python3 $(FUZZ_SRC)/make_robot_seeds.py $(ROOT)/$(FIXTURES) $(FUZZ_ROBOT_SEEDS)

# One target: replay its regression inputs, then fuzz ($(1) = target, $(2) = extra flags,
# $(3) = its seed directory).
define fuzz_run
	@set -e; t=$(1); reg=$(FUZZ_SRC)/regressions/$${t#fuzz_}; \
	mkdir -p $(FUZZ_DIR)/corpus/$$t $(FUZZ_DIR)/artifacts; \
	if ls $$reg/* >/dev/null 2>&1; then \
	  echo "$$t: replaying $$(ls $$reg | wc -l) regression inputs from fuzz/regressions/$${t#fuzz_}"; \
	  $(FUZZ_ENV) MR_FUZZ_DIFF_EXCLUDE="$(FUZZ_DIFF_EXCLUDE)" $(FUZZ_DIR)/$$t $$reg/* > $(FUZZ_DIR)/$$t-replay.log 2>&1 \
	    || { tail -n 40 $(FUZZ_DIR)/$$t-replay.log; exit 1; }; \
	fi; \
	echo "$$t: fuzzing ($(2))"; \
	$(FUZZ_ENV) MR_FUZZ_DIFF_EXCLUDE="$(FUZZ_DIFF_EXCLUDE)" $(FUZZ_DIR)/$$t $(2) -max_len=$(FUZZ_MAX_LEN) \
	  -artifact_prefix=$(FUZZ_DIR)/artifacts/$$t- -print_final_stats=1 \
	  $(FUZZ_DIR)/corpus/$$t $(3) > $(FUZZ_DIR)/$$t.log 2>&1 \
	  || { tail -n 60 $(FUZZ_DIR)/$$t.log; echo "$$t: FAILED (log: $(FUZZ_DIR)/$$t.log)"; exit 1; }; \
	grep -E '^#[0-9]+.*(DONE|pulse|INITED)' $(FUZZ_DIR)/$$t.log | tail -n 1; \
	grep -E 'stat::number_of_executed_units' $(FUZZ_DIR)/$$t.log
endef

fuzz: fuzz-build fuzz-seeds
	$(call fuzz_run,fuzz_capi,-max_total_time=$(FUZZ_SECONDS) -timeout=25,$(FUZZ_SEEDS))
	$(call fuzz_run,fuzz_diff,-max_total_time=$(FUZZ_SECONDS) -timeout=25,$(FUZZ_SEEDS))
	$(call fuzz_run,fuzz_robot,-max_total_time=$(FUZZ_SECONDS) -timeout=25,$(FUZZ_ROBOT_SEEDS))
	$(call fuzz_run,fuzz_robot_diff,-max_total_time=$(FUZZ_SECONDS) -timeout=25,$(FUZZ_ROBOT_SEEDS))
	@echo "fuzz: every target ran $(FUZZ_SECONDS) s without a finding"

test-fuzz-smoke: fuzz-build fuzz-seeds
	@rm -rf $(FUZZ_DIR)/corpus
	$(call fuzz_run,fuzz_capi,-seed=1 -runs=$(FUZZ_SMOKE_RUNS) -timeout=25,$(FUZZ_SEEDS))
	$(call fuzz_run,fuzz_diff,-seed=1 -runs=$(FUZZ_SMOKE_RUNS) -timeout=25,$(FUZZ_SEEDS))
	$(call fuzz_run,fuzz_robot,-seed=1 -runs=$(FUZZ_SMOKE_RUNS) -timeout=25,$(FUZZ_ROBOT_SEEDS))
	$(call fuzz_run,fuzz_robot_diff,-seed=1 -runs=$(FUZZ_SMOKE_RUNS) -timeout=25,$(FUZZ_ROBOT_SEEDS))
	@echo "test-fuzz-smoke: regressions replayed and $(FUZZ_SMOKE_RUNS) runs per target (seed 1) without a finding"

fuzz-diff-report: fuzz-build fuzz-seeds
	@mkdir -p $(FUZZ_DIR)/corpus/fuzz_diff
	-$(FUZZ_ENV) MR_FUZZ_DIFF_REPORT=1 MR_FUZZ_DIFF_EXCLUDE= $(FUZZ_DIR)/fuzz_diff \
	  -max_total_time=$(FUZZ_SECONDS) -timeout=25 -max_len=$(FUZZ_MAX_LEN) -print_final_stats=1 \
	  $(FUZZ_DIR)/corpus/fuzz_diff $(FUZZ_SEEDS) 2>&1 | tee $(FUZZ_DIR)/fuzz_diff-report.log | grep -A1 '^DIFFERENCE'
	@echo "fuzz-diff-report: $$(grep -c '^DIFFERENCE' $(FUZZ_DIR)/fuzz_diff-report.log) difference classes (log: $(FUZZ_DIR)/fuzz_diff-report.log)"
