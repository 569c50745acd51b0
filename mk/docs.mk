# The documentation site, build/docs/index.html.
#
#   make docs        everything below, then the landing page (tools/docs/build_site.py)
#     docs-rust      rustdoc of modern_robotics, modern_robotics_capi and mr-urdf
#                    (cargo doc --no-deps, warnings denied) -> build/docs/rust/
#     docs-c         Doxygen of the C header capi/include/modern_robotics.h -> build/docs/c/
#     docs-cpp       Doxygen of the C++ headers cpp/include/modern_robotics/ (one API for
#                    both backends) -> build/docs/cpp/; both runs share docs/doxygen/Doxyfile
#                    (WARN_IF_UNDOCUMENTED, WARN_AS_ERROR: an undocumented public item fails)
#                    and read every header of those places, whatever functions they declare
#     docs-python    pdoc of the installed modern_robotics_rs (the wheel of `make dist` in
#                    build/docs-venv; its docstrings and .pyi stubs) -> build/docs/python/
#     docs-img       the pictures (tools/docs/plots.py, matplotlib Agg): SimulateControl,
#                    the UR5 trajectories, the IK benchmark from build/bench/ik.json (an
#                    image saying "run make bench-ik" when it has not run: timing it here
#                    would take minutes and need an idle machine), and build/bench/compare.svg
#                    of `make bench` when present -> build/docs/img/
#                    The guide and SPEC (python-markdown), the READMEs and examples.html
#   make docs-screenshot  build/docs/landing.png: the landing page as headless chromium draws it
#   make docs-readme-img  copy the three PNGs to docs/img/ (committed; README.md shows them)
#   make test-docs   `make docs`, then the browser test (tools/docs/check_site.py): Debian's
#                    chromium through chromedriver and Selenium opens the landing page and
#                    the pages it links directly (depth 1: each API reference's front page,
#                    the guides, examples; not every rustdoc page), and fails on a broken
#                    local link, an image that did not load or a console error. Part of
#                    `make test`: 45 s measured when target/doc and the wheel are fresh (the
#                    crawl itself 30 s, 18 pages, ~180 links, on a loaded 2-core machine);
#                    a full crawl of every rustdoc and Doxygen page would take minutes.
#
# Doxygen, chromium and chromium-driver are Debian packages (APT_PACKAGES, `make deps`);
# pdoc, python-markdown, matplotlib and Selenium are pinned in docs/requirements.txt.

APT_PACKAGES += doxygen chromium chromium-driver

DOCS_DIR      := $(BUILD)/docs
DOCS_VENV     := $(BUILD)/docs-venv
DOCS_PY       := $(DOCS_VENV)/bin/python
DOCS_REQS     := docs/requirements.txt
DOCS_CRATES   := modern_robotics modern_robotics_capi mr-urdf
DOCS_VERSION  := $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -1)
DOCS_DOXYFILE := docs/doxygen/Doxyfile
# Doxygen's inputs: every header of these places (and the page documenting the file or
# namespace they live in); nothing lists functions.
DOCS_C_INPUT   := $(ROOT)/capi/include/modern_robotics.h $(ROOT)/docs/doxygen/c-api.dox
DOCS_CPP_INPUT := $(ROOT)/cpp/include/modern_robotics $(ROOT)/docs/doxygen/cpp-api.dox

.PHONY: docs deps-docs docs-rust docs-c docs-cpp docs-python docs-img docs-site \
        docs-readme-img docs-screenshot test-docs
TEST_TARGETS += test-docs

deps-docs: deps-apt $(DOCS_VENV)/.installed

$(DOCS_VENV)/.installed: $(DOCS_REQS)
	@test -x $(DOCS_PY) || python3 -m venv $(DOCS_VENV)
	$(DOCS_PY) -m pip install -q --disable-pip-version-check -r $(DOCS_REQS)
	@touch $@

# modern_robotics_rs from the wheel of `make dist`, reinstalled when the wheel is rebuilt.
$(DOCS_VENV)/.wheel: $(DIST_WHEEL_STAMP) $(DOCS_VENV)/.installed
	$(DOCS_PY) -m pip install -q --disable-pip-version-check --no-deps --force-reinstall \
	  $$(ls $(DIST_DIR)/modern_robotics_rs-*.whl | head -1)
	@touch $@

docs: docs-rust docs-c docs-cpp docs-python docs-img
	@$(MAKE) --no-print-directory docs-site

docs-rust: deps-rust
	RUSTDOCFLAGS="-D warnings" cargo doc -q -j $(JOBS) --locked --no-deps $(addprefix -p ,$(DOCS_CRATES))
	@rm -rf $(DOCS_DIR)/rust; mkdir -p $(DOCS_DIR)
	cp -r $(ROOT)/target/doc $(DOCS_DIR)/rust

# $(1): output directory, $(2): title, $(3): brief, $(4): inputs, $(5): path stripped, $(6): C?
define mr_doxygen
	@rm -rf $(1); mkdir -p $(1)
	MR_DOXY_NAME="$(2)" MR_DOXY_BRIEF="$(3)" MR_DOXY_INPUT="$(4)" MR_DOXY_STRIP="$(5)" \
	  MR_DOXY_OUT="$(1)" MR_DOXY_VERSION=$(DOCS_VERSION) MR_DOXY_LANG_C=$(6) \
	  doxygen $(DOCS_DOXYFILE) || { cat $(1)/warnings.log; exit 1; }
	@if [ -s $(1)/warnings.log ]; then cat $(1)/warnings.log; exit 1; fi
	@echo "doxygen: $(1)/html/index.html, no warning"
endef

docs-c: deps-apt
	$(call mr_doxygen,$(DOCS_DIR)/c,modern_robotics C ABI,The C interface to the Rust crate,$(DOCS_C_INPUT),$(ROOT)/capi/include,YES)

docs-cpp: deps-apt
	$(call mr_doxygen,$(DOCS_DIR)/cpp,modern_robotics C++ API,namespace mr: one API for the C++ and Rust backends,$(DOCS_CPP_INPUT),$(ROOT)/cpp/include,NO)

# Run from build/docs, not the tree, so that pdoc imports the installed package.
docs-python: deps-docs $(DOCS_VENV)/.wheel
	@rm -rf $(DOCS_DIR)/python; mkdir -p $(DOCS_DIR)
	cd $(DOCS_DIR) && $(DOCS_PY) -m pdoc --docformat google --no-search -o $(DOCS_DIR)/python modern_robotics_rs
	@test -f $(DOCS_DIR)/python/modern_robotics_rs.html

docs-img: deps-docs $(DOCS_VENV)/.wheel
	@rm -rf $(DOCS_DIR)/img; mkdir -p $(DOCS_DIR)/img
	cd $(DOCS_DIR) && MPLBACKEND=Agg $(DOCS_PY) $(ROOT)/tools/docs/plots.py --out-dir $(DOCS_DIR)/img \
	  --bench-dir $(BUILD)/bench
	@if [ -f $(BUILD)/bench/compare.svg ]; then cp $(BUILD)/bench/compare.svg $(DOCS_DIR)/img/; \
	  echo "docs-img: build/bench/compare.svg included"; \
	else echo "docs-img: no build/bench/compare.svg (make bench): left out"; fi

docs-site: deps-docs
	$(DOCS_PY) tools/docs/build_site.py --out $(DOCS_DIR) --version $(DOCS_VERSION)

docs-readme-img: docs-img
	@mkdir -p docs/img
	cp $(DOCS_DIR)/img/simulate_control.png $(DOCS_DIR)/img/ur5_trajectory.png \
	  $(DOCS_DIR)/img/ik_bench.png docs/img/

test-docs: docs
	$(DOCS_PY) tools/docs/check_site.py $(DOCS_DIR) --depth 1

docs-screenshot: deps-apt
	@test -f $(DOCS_DIR)/index.html || { echo "no $(DOCS_DIR)/index.html: run make docs"; exit 1; }
	chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1280,2400 \
	  --screenshot=$(DOCS_DIR)/landing.png file://$(DOCS_DIR)/index.html 2>/dev/null
	@echo "docs-screenshot: $(DOCS_DIR)/landing.png"
