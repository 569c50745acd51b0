# Release artefacts, in build/dist/.
#
#   make dist        everything below
#     dist-wheel     the abi3 wheel of modern_robotics_rs (maturin, pinned as in
#                    python/pyproject.toml), linked by zig from PyPI for the
#                    manylinux2014 / manylinux_2_17 tag; built in build/dist-target (a zig-linked
#                    build in target/ would make the next `pip install ./python` recompile
#                    everything, and back). MR_DIST_ZIG=0: the host linker; maturin then tags
#                    the wheel with the newest manylinux policy this glibc satisfies
#     dist-crates    `cargo publish --dry-run` of modern_robotics, modern_robotics_capi and
#                    mr-urdf together (cargo packs and verifies the three, resolving the path
#                    dependencies to their versions), the .crate files copied to build/dist
#     dist-binary    the C ABI and the C++ library as installed by cpp-install (headers,
#                    static and shared libraries, CMake package, pkg-config files),
#                    modern-robotics-<version>-linux-<arch>.tar.gz; relocatable: the CMake
#                    package finds itself from its own path, the .pc files use ${pcfiledir}
#   make test-dist   part of `make test`: 2.4 minutes measured with the wheel already built
#                    (a 2-core machine under a load of 10; most of it the wheel test's venv and
#                    the three CMake builds); building the wheel from a cold build/dist-target
#                    adds about 2 CPU-minutes. Reuses build/cmake and build/install (cpp-install)
#                    and the wheel of build/dist when its sources have not changed:
#     (a) the wheel into a new venv with no cargo or rustc reachable (PATH without
#         ~/.cargo/bin, RUSTUP_HOME and CARGO_HOME empty directories), the reference's
#         docstring examples (python/tests/test_docstring_examples.py) from outside the tree
#     (b) the binary tarball unpacked in a temporary directory: examples/downstream-c by
#         pkg-config (shared and static) and by one plain `cc $(pkg-config --cflags --libs)`,
#         examples/downstream-cpp by CMake against modern_robotics::cpp, ::cpp_static and
#         ::rust and by pkg-config modern_robotics_cpp, every output compared with the
#         reference's numbers
#     (c) `cargo package --no-verify` of the three crates with no metadata warning

DIST_DIR        := $(BUILD)/dist
DIST_VENV       := $(BUILD)/dist-venv
DIST_REQS       := python/requirements-dist.txt
DIST_TARGET     := $(BUILD)/dist-target
DIST_VERSION    := $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -1)
DIST_BIN_NAME   := modern-robotics-$(DIST_VERSION)-linux-$(shell uname -m)
DIST_TARBALL    := $(DIST_DIR)/$(DIST_BIN_NAME).tar.gz
DIST_CRATES     := modern_robotics modern_robotics_capi mr-urdf
DIST_WHEEL_SRC  := $(MR_PY_SOURCES)
DIST_WHEEL_STAMP := $(DIST_DIR)/.wheel
MR_DIST_ZIG     ?= 1
DIST_ZIG_FLAGS  := $(if $(filter 1,$(MR_DIST_ZIG)),--zig --compatibility manylinux2014)

.PHONY: dist dist-wheel dist-crates dist-binary deps-dist test-dist
TEST_TARGETS += test-dist

deps-dist: $(DIST_VENV)/.installed

$(DIST_VENV)/.installed: $(DIST_REQS) python/pyproject.toml
	@pin=$$(grep -o 'maturin==[0-9.]*' python/pyproject.toml); grep -qx "$$pin" $(DIST_REQS) || \
	  { echo "$(DIST_REQS) does not pin $$pin as python/pyproject.toml does"; exit 1; }
	@test -x $(DIST_VENV)/bin/python || python3 -m venv $(DIST_VENV)
	$(DIST_VENV)/bin/python -m pip install -q --disable-pip-version-check -r $(DIST_REQS)
	@touch $@

dist: dist-wheel dist-crates dist-binary
	@ls -l $(DIST_DIR)

dist-wheel: $(DIST_WHEEL_STAMP)

# maturin finds zig as `python -m ziglang` of the first python on PATH: the dist venv's.
$(DIST_WHEEL_STAMP): $(DIST_WHEEL_SRC) $(DIST_VENV)/.installed
	@mkdir -p $(DIST_DIR)
	rm -f $(DIST_DIR)/modern_robotics_rs-*.whl
	PATH=$(DIST_VENV)/bin:$$PATH CARGO_TARGET_DIR=$(DIST_TARGET) CARGO_BUILD_JOBS=$(JOBS) \
	  $(DIST_VENV)/bin/maturin build --release --locked -m python/Cargo.toml --out $(DIST_DIR) \
	  $(DIST_ZIG_FLAGS)
	@echo "dist-wheel: $$(cd $(DIST_DIR) && ls modern_robotics_rs-*.whl)"
	@touch $@

dist-crates: deps-rust
	@mkdir -p $(DIST_DIR)
	@grep -q 'example.invalid' Cargo.toml && echo "dist-crates: note: the workspace's repository is still the placeholder in Cargo.toml" || true
	cargo publish --dry-run --locked --allow-dirty -j $(JOBS) $(addprefix -p ,$(DIST_CRATES))
	cp $(foreach c,$(DIST_CRATES),$(ROOT)/target/package/$(c)-$(DIST_VERSION).crate) $(DIST_DIR)/

dist-binary: cpp-install
	@set -e; mkdir -p $(DIST_DIR); stage=$(DIST_DIR)/stage/$(DIST_BIN_NAME); rm -rf $(DIST_DIR)/stage; \
	mkdir -p "$$stage"; cp -a $(MR_INSTALL_PREFIX)/. "$$stage"/; \
	cp tools/dist/binary-README.md "$$stage"/README.md; \
	if grep -rlI -- "$(MR_INSTALL_PREFIX)" "$$stage"; then \
	  echo "dist-binary: the files above name the install prefix: not relocatable"; exit 1; fi; \
	tar -C $(DIST_DIR)/stage --owner=0 --group=0 --numeric-owner -czf $(DIST_TARBALL) $(DIST_BIN_NAME); \
	rm -rf $(DIST_DIR)/stage; echo "dist-binary: $(DIST_TARBALL)"

test-dist: dist-wheel dist-binary deps-rust
	tools/dist/test-wheel.sh $(DIST_DIR) $(ROOT)
	tools/dist/test-binary.sh $(DIST_TARBALL) $(ROOT) $(JOBS)
	@out=$$(cargo package --no-verify --locked --allow-dirty $(addprefix -p ,$(DIST_CRATES)) 2>&1) \
	  || { echo "$$out"; exit 1; }; \
	if grep -i 'warning' <<< "$$out"; then echo "test-dist: cargo package warns (above)"; exit 1; fi; \
	echo "test-dist: cargo package of $(DIST_CRATES): complete metadata, no warning"
	@echo "test-dist: all passed"
