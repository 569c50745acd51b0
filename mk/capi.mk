# The C ABI over the Rust crate (capi/): the pinned cbindgen, the committed header, the C
# and C++-layer tests under AddressSanitizer+UBSan and valgrind, the exported symbols, and
# the two downstream checks against the installed package.
#
#   make capi-header          regenerate capi/include/modern_robotics.h (commit the result)
#   make test-capi            everything below (part of `make test`)
#     capi-clippy             cargo clippy -p modern_robotics_capi --all-targets --no-deps -D warnings
#     capi-rust-test          cargo test -p modern_robotics_capi (the panic boundary, messages)
#     capi-header-check       the committed header equals a fresh cbindgen run
#     capi-header-compile     the header compiles as C99 and C++17 (-Wall -Wextra -Werror -pedantic)
#     capi-test-asan          capi/tests/*.c (+ the C++ layer test) with -fsanitize=address,undefined
#     capi-test-valgrind      the same programs, unsanitized, under valgrind memcheck
#     capi-symbols            all 62 mr_ functions of capi/tests/functions.txt (the 47 of
#                             the reference, the 5 derivatives, the 10 of the analytic IK)
#                             exported by the .so and declared in the header
#     capi-downstream-c       examples/downstream-c built outside the tree via pkg-config
#     capi-downstream-cpp     examples/downstream-cpp with -DMR_BACKEND=rust: same output as =cpp

CBINDGEN_VERSION := 0.29.2
MR_TOOLS_DIR     := $(BUILD)/tools
CBINDGEN         := $(MR_TOOLS_DIR)/bin/cbindgen
CAPI_DIR         := $(ROOT)/capi
CAPI_HEADER      := $(CAPI_DIR)/include/modern_robotics.h
CAPI_LIB_DIR     := $(ROOT)/target/release
CAPI_STATIC      := $(CAPI_LIB_DIR)/libmodern_robotics_capi.a
CAPI_SHARED      := $(CAPI_LIB_DIR)/libmodern_robotics_capi.so
CAPI_TEST_BUILD  := $(BUILD)/capi-tests
CAPI_C_TESTS     := $(basename $(notdir $(wildcard $(CAPI_DIR)/tests/test_*.c)))
CAPI_CFLAGS      := -std=c99 -Wall -Wextra -Werror -pedantic -pthread -g -I$(CAPI_DIR)/include
CAPI_CXXFLAGS    := -std=c++17 -Wall -Wextra -Werror -pedantic -pthread -g \
                    -I$(CAPI_DIR)/cpp/include -I$(ROOT)/cpp/include -I$(CAPI_DIR)/include
CAPI_SYS_LIBS    := -lpthread -ldl -lm
CAPI_SAN         := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
CAPI_FUNCTIONS   := $(CAPI_DIR)/tests/functions.txt
CMAKE_BUILD_DIR  ?= $(BUILD)/cmake
MR_INSTALL_PREFIX ?= $(BUILD)/install

.PHONY: capi-rust-test capi-test-programs capi-tools capi-build capi-header capi-header-check capi-header-compile capi-clippy \
        capi-test-asan capi-test-valgrind capi-symbols capi-downstream-c capi-downstream-cpp \
        test-capi
TEST_TARGETS += test-capi

# cbindgen, pinned, into build/tools (skipped when that version is already there).
capi-tools: deps-rust
	@if [ -x $(CBINDGEN) ] && [ "$$($(CBINDGEN) --version)" = "cbindgen $(CBINDGEN_VERSION)" ]; then \
	  echo "cbindgen $(CBINDGEN_VERSION) present in $(MR_TOOLS_DIR)"; \
	else \
	  cargo install cbindgen --version =$(CBINDGEN_VERSION) --locked --root $(MR_TOOLS_DIR) -j $(JOBS); \
	fi

capi-build: deps-rust
	cargo build --release --locked -p modern_robotics_capi

capi-header: capi-tools
	$(CBINDGEN) -q --config $(CAPI_DIR)/cbindgen.toml --crate modern_robotics_capi \
	  --output $(CAPI_HEADER) $(CAPI_DIR)

capi-header-check: capi-tools
	@tmp=$$(mktemp /tmp/modern_robotics.h.XXXXXX); trap 'rm -f "$$tmp"' EXIT; \
	$(CBINDGEN) -q --config $(CAPI_DIR)/cbindgen.toml --crate modern_robotics_capi \
	  --output "$$tmp" $(CAPI_DIR); \
	if ! diff -u $(CAPI_HEADER) "$$tmp"; then \
	  echo "capi/include/modern_robotics.h is stale: run 'make capi-header' and commit it"; exit 1; \
	fi; \
	echo "capi-header-check: capi/include/modern_robotics.h is fresh"

capi-header-compile: deps-apt
	@mkdir -p $(CAPI_TEST_BUILD)
	@printf '#include "modern_robotics.h"\n#include "modern_robotics.h"\nint main(void) { double t[16] = {0}; return (int)mr_trans_inv(t, t) + (mr_status_str(MR_STATUS_OK) == 0); }\n' \
	  > $(CAPI_TEST_BUILD)/header_only.c
	gcc -std=c99 -Wall -Wextra -Werror -pedantic -I$(CAPI_DIR)/include -c \
	  $(CAPI_TEST_BUILD)/header_only.c -o $(CAPI_TEST_BUILD)/header_only_c.o
	g++ -x c++ -std=c++17 -Wall -Wextra -Werror -pedantic -I$(CAPI_DIR)/include -c \
	  $(CAPI_TEST_BUILD)/header_only.c -o $(CAPI_TEST_BUILD)/header_only_cxx.o
	@echo "capi-header-compile: modern_robotics.h compiles as C99 and C++17"

capi-clippy: deps-rust
	cargo clippy -p modern_robotics_capi --all-targets --locked --no-deps -- -D warnings

capi-rust-test: deps-rust
	cargo test -p modern_robotics_capi --locked

# Test programs: <name>-asan (sanitized) and <name> (plain, for valgrind), all linking the
# static library; the C++ layer test (test_cpp_layer.cpp) too.
capi-test-programs: capi-build
	@mkdir -p $(CAPI_TEST_BUILD)
	@set -e; for t in $(CAPI_C_TESTS); do \
	  gcc $(CAPI_CFLAGS) $(CAPI_SAN) $(CAPI_DIR)/tests/$$t.c $(CAPI_STATIC) $(CAPI_SYS_LIBS) -o $(CAPI_TEST_BUILD)/$$t-asan; \
	  gcc $(CAPI_CFLAGS) -O1 $(CAPI_DIR)/tests/$$t.c $(CAPI_STATIC) $(CAPI_SYS_LIBS) -o $(CAPI_TEST_BUILD)/$$t; \
	done
	g++ $(CAPI_CXXFLAGS) $(CAPI_SAN) $(CAPI_DIR)/tests/test_cpp_layer.cpp $(CAPI_STATIC) -larmadillo $(CAPI_SYS_LIBS) \
	  -o $(CAPI_TEST_BUILD)/test_cpp_layer-asan
	g++ $(CAPI_CXXFLAGS) -O1 $(CAPI_DIR)/tests/test_cpp_layer.cpp $(CAPI_STATIC) -larmadillo $(CAPI_SYS_LIBS) \
	  -o $(CAPI_TEST_BUILD)/test_cpp_layer

capi-test-asan: capi-test-programs
	@set -e; for t in $(CAPI_C_TESTS) test_cpp_layer; do \
	  RUST_BACKTRACE=0 ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:allocator_may_return_null=1 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 $(CAPI_TEST_BUILD)/$$t-asan; \
	done
	@echo "capi-test-asan: all tests pass under AddressSanitizer + UBSan"

capi-test-valgrind: capi-test-programs
	@set -e; for t in $(CAPI_C_TESTS) test_cpp_layer; do \
	  RUST_BACKTRACE=0 valgrind -q --error-exitcode=1 --leak-check=full \
	    --errors-for-leak-kinds=definite,indirect $(CAPI_TEST_BUILD)/$$t; \
	done
	@echo "capi-test-valgrind: all tests pass under valgrind memcheck"

# Every function of capi/tests/functions.txt (the 47 reference functions, then the five
# derivatives: InverseDynamicsDerivatives … JacobianBodyDot, then the ten of the analytic
# IK: mr_subproblem1 … mr_analytic_ik_solve; the fuzzer's codes are the first 52 lines) and the three
# boundary functions are exported by the shared library and declared in the header, and
# every exported mr_* symbol is declared in the header.
capi-symbols: capi-build
	@set -e; missing=0; \
	exported=$$(nm -D --defined-only $(CAPI_SHARED) | awk '$$2 == "T" {print $$3}' | grep '^mr_' | sort); \
	declared=$$(grep -oE '^(enum mr_status |const char \*|size_t |void )mr_[a-z0-9_]+\(' $(CAPI_HEADER) \
	  | grep -oE 'mr_[a-z0-9_]+' | sort -u); \
	n=0; while read -r f; do \
	  [ -n "$$f" ] || continue; n=$$((n + 1)); \
	  grep -qx "$$f" <<< "$$exported" || { echo "not exported: $$f"; missing=1; }; \
	  grep -qx "$$f" <<< "$$declared" || { echo "not declared: $$f"; missing=1; }; \
	done < $(CAPI_FUNCTIONS); \
	[ "$$n" = 62 ] || { echo "functions.txt lists $$n functions, not 62"; missing=1; }; \
	for f in $$exported; do \
	  grep -qx "$$f" <<< "$$declared" || { echo "exported but not declared in the header: $$f"; missing=1; }; \
	done; \
	for f in mr_status_str mr_last_error mr_last_error_message; do \
	  grep -qx "$$f" <<< "$$exported" || { echo "not exported: $$f"; missing=1; }; \
	done; \
	[ "$$missing" = 0 ]; \
	echo "capi-symbols: all 62 mr_ functions exported by libmodern_robotics_capi.so and declared in modern_robotics.h"

# A C program outside the tree, built against the installed package through pkg-config.
capi-downstream-c: cpp-install
	@set -e; tmp=$$(mktemp -d /tmp/mr-downstream-c.XXXXXX); trap 'rm -rf "$$tmp"' EXIT; \
	cp $(ROOT)/examples/downstream-c/main.c $(ROOT)/examples/downstream-c/Makefile "$$tmp"/; \
	export PKG_CONFIG_PATH=$(MR_INSTALL_PREFIX)/lib/pkgconfig; \
	echo "pkg-config modern_robotics_capi: $$(pkg-config --cflags --libs modern_robotics_capi)"; \
	$(MAKE) --no-print-directory -C "$$tmp" app app-static; \
	deps=$$(ldd "$$tmp/app"); \
	case "$$deps" in *"libmodern_robotics_capi.so => $(MR_INSTALL_PREFIX)/"*) ;; \
	  *) echo "app does not load the installed libmodern_robotics_capi.so"; echo "$$deps"; exit 1;; esac; \
	"$$tmp/app" > "$$tmp/out-shared.txt"; "$$tmp/app-static" > "$$tmp/out-static.txt"; \
	cat "$$tmp/out-shared.txt"; \
	diff -u $(ROOT)/examples/downstream-c/expected.txt "$$tmp/out-shared.txt"; \
	diff -u $(ROOT)/examples/downstream-c/expected.txt "$$tmp/out-static.txt"; \
	echo "capi-downstream-c: the installed C library links via pkg-config (shared and static) and prints the reference's numbers"

# The C++ example (examples/downstream-cpp) against modern_robotics::rust and ::cpp.
capi-downstream-cpp: cpp-install
	@set -e; tmp=$$(mktemp -d /tmp/mr-downstream-cpp-rust.XXXXXX); trap 'rm -rf "$$tmp"' EXIT; \
	cp $(ROOT)/examples/downstream-cpp/CMakeLists.txt $(ROOT)/examples/downstream-cpp/main.cpp "$$tmp"/; \
	for b in cpp rust; do \
	  cmake -S "$$tmp" -B "$$tmp/build-$$b" -DCMAKE_BUILD_TYPE=Release \
	    -DCMAKE_PREFIX_PATH=$(MR_INSTALL_PREFIX) -DMR_BACKEND=$$b > "$$tmp/configure-$$b.log"; \
	  cmake --build "$$tmp/build-$$b" -j$(JOBS) > "$$tmp/build-$$b.log"; \
	  "$$tmp/build-$$b/app" > "$$tmp/out-$$b.txt"; \
	done; \
	cat "$$tmp/out-rust.txt"; \
	diff -u "$$tmp/out-cpp.txt" "$$tmp/out-rust.txt"; \
	$(ROOT)/examples/downstream-cpp/check_output.sh "$$tmp/out-rust.txt" \
	  $(ROOT)/examples/downstream-cpp/expected.txt; \
	echo "capi-downstream-cpp: examples/downstream-cpp prints the same with -DMR_BACKEND=rust as with -DMR_BACKEND=cpp (the reference's numbers)"

test-capi: capi-clippy capi-rust-test capi-header-check capi-header-compile capi-test-asan capi-test-valgrind \
           capi-symbols capi-downstream-c capi-downstream-cpp
	@echo "test-capi: all passed"
