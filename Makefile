# modern-robotics — top-level entry points.
#
#   make conformance   build every backend, run every fixture through each, print the report
#   make test          every test of every surface (what CI runs)
#   make bench         the side-by-side benchmarks
#   make dist          the release artefacts in build/dist (wheel, crates, binary tarball)
#   make docs          the documentation site, build/docs/index.html
#
# Each target installs what it needs (Debian packages, the Python venv, cargo deps, the
# pinned cbindgen) and is safe to run again. Per-surface rules live in mk/*.mk.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := help

export PATH := $(HOME)/.cargo/bin:$(PATH)
export CARGO_TERM_COLOR := never

ROOT     := $(abspath .)
BUILD    := $(ROOT)/build
VENV     := $(ROOT)/.venv
PYTHON   := $(VENV)/bin/python
FIXTURES ?= fixtures
JOBS     ?= 2

# Filled in by the mk/*.mk files.
TEST_TARGETS :=

include mk/deps.mk
-include mk/rust.mk
-include mk/cpp.mk
-include mk/capi.mk
-include mk/fixtures.mk
-include mk/conformance.mk
-include mk/bench.mk
-include mk/fuzz.mk
-include mk/urdf.mk
-include mk/python.mk
-include mk/ik.mk
-include mk/dist.mk
-include mk/docs.mk

.PHONY: help test
help:
	@echo "make conformance [FIXTURES=dir]  build every backend and print the conformance report"
	@echo "make test                        run every test of every surface"
	@echo "make bench                       run the benchmarks side by side"
	@echo "make dist                        the wheel, the crates and the binary tarball in build/dist"
	@echo "make docs                        the documentation site, build/docs/index.html"

test: deps
	@t0=$$(date +%s); for t in $(TEST_TARGETS); do echo "=== $$t ==="; s=$$(date +%s); \
	  $(MAKE) --no-print-directory $$t || exit 1; \
	  echo "=== $$t: $$(( $$(date +%s) - s )) s ==="; done; \
	  echo "make test: all passed in $$(( $$(date +%s) - t0 )) s ($(TEST_TARGETS))"
