# The C++ library mr (cpp/): the shared CMake build, its tests, the sanitizer run and the
# downstream-package check.
#
#   make cmake-build          configure + build build/cmake (Release), the shared CMake build
#   make test-cpp             the Catch2 tests (ctest label "cpp") in build/cmake
#   make test-cpp-asan        the same tests built with ASan + UBSan in build/cmake-asan
#   make test-cpp-api         both backends define the one API: builds and runs
#                             mr_api_check_cpp and mr_api_check_rust (one generated translation
#                             unit taking the address of every declared function and Model
#                             member, linked against each backend)
#   make test-cpp-layer       the C++ tests written against the public API only
#                             (cpp/tests/test_edges_both_backends.cpp) through the Rust backend
#   make test-cpp-downstream  install build/cmake to build/install, then build and run
#                             examples/downstream-cpp (copied outside the source tree)
#                             against it — modern_robotics::cpp, ::cpp_static and the
#                             pkg-config file — and compare its output with the reference's
#                             numbers

CMAKE_BUILD_DIR   := $(BUILD)/cmake
CMAKE_ASAN_DIR    := $(BUILD)/cmake-asan
MR_INSTALL_PREFIX := $(BUILD)/install
DOWNSTREAM_SRC    := $(ROOT)/examples/downstream-cpp

.PHONY: cmake-build test-cpp test-cpp-asan test-cpp-api test-cpp-layer test-cpp-downstream cpp-install
TEST_TARGETS += test-cpp test-cpp-asan test-cpp-api test-cpp-layer test-cpp-downstream

cmake-build: deps-apt
	cmake -S $(ROOT) -B $(CMAKE_BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(CMAKE_BUILD_DIR) -j$(JOBS)

test-cpp: cmake-build
	ctest --test-dir $(CMAKE_BUILD_DIR) -L cpp --output-on-failure

test-cpp-asan: deps-apt
	cmake -S $(ROOT) -B $(CMAKE_ASAN_DIR) -DCMAKE_BUILD_TYPE=Debug \
	  -DMR_SANITIZE=address,undefined -DMR_BUILD_CAPI=OFF -DMR_BUILD_CONFORMANCE=OFF \
	  -DMR_BUILD_BENCH=OFF
	cmake --build $(CMAKE_ASAN_DIR) -j$(JOBS) --target mr_cpp_tests mr_api_check_cpp
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:allocator_may_return_null=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --test-dir $(CMAKE_ASAN_DIR) -L cpp --output-on-failure

test-cpp-api: cmake-build
	$(CMAKE_BUILD_DIR)/mr_api_check_cpp
	$(CMAKE_BUILD_DIR)/mr_api_check_rust

test-cpp-layer: cmake-build
	$(CMAKE_BUILD_DIR)/mr_cpp_layer_tests

cpp-install: cmake-build
	cmake --install $(CMAKE_BUILD_DIR) --prefix $(MR_INSTALL_PREFIX)

test-cpp-downstream: cpp-install
	@tmp=$$(mktemp -d /tmp/mr-downstream-cpp.XXXXXX); trap 'rm -rf "$$tmp"' EXIT; \
	cp $(DOWNSTREAM_SRC)/CMakeLists.txt $(DOWNSTREAM_SRC)/main.cpp "$$tmp"/; \
	echo "downstream project copied to $$tmp"; \
	for backend in cpp cpp_static; do \
	  echo "--- find_package(modern_robotics), modern_robotics::$$backend"; \
	  cmake -S "$$tmp" -B "$$tmp/build-$$backend" -DCMAKE_BUILD_TYPE=Release \
	    -DCMAKE_PREFIX_PATH=$(MR_INSTALL_PREFIX) -DMR_BACKEND=$$backend >/dev/null; \
	  cmake --build "$$tmp/build-$$backend" -j$(JOBS) >/dev/null; \
	  "$$tmp/build-$$backend/app" | tee "$$tmp/output-$$backend.txt"; \
	  $(DOWNSTREAM_SRC)/check_output.sh "$$tmp/output-$$backend.txt" $(DOWNSTREAM_SRC)/expected.txt; \
	done; \
	echo "--- pkg-config modern_robotics_cpp"; \
	pcdir=$$(dirname $$(find $(MR_INSTALL_PREFIX) -name modern_robotics_cpp.pc | head -1)); \
	libdir=$$(PKG_CONFIG_PATH=$$pcdir pkg-config --variable=libdir modern_robotics_cpp); \
	$(CXX) -O2 -o "$$tmp/app-pc" "$$tmp/main.cpp" \
	  $$(PKG_CONFIG_PATH=$$pcdir pkg-config --cflags --libs modern_robotics_cpp) -Wl,-rpath,$$libdir; \
	"$$tmp/app-pc" > "$$tmp/output-pc.txt"; \
	$(DOWNSTREAM_SRC)/check_output.sh "$$tmp/output-pc.txt" $(DOWNSTREAM_SRC)/expected.txt; \
	echo "test-cpp-downstream: output matches the reference (examples/downstream-cpp/expected.txt)"
