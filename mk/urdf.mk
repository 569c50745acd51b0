# Robots from URDF (docs/SPEC.md, "Robots from URDF"): the Rust importer and the mr-urdf
# tool, the Pinocchio-oracle fixtures under fixtures/urdf/, and their runners.
#
#   make test-urdf        everything below (part of `make test`)
#     urdf-rust           fmt, clippy -D warnings, tests and docs of the importer and mr-urdf
#     urdf-conformance    every runner (rust, and cpp/capi when built) on fixtures/urdf/
#     urdf-tool-check     mr-urdf on each shipped URDF, through the Python reference,
#                         against Pinocchio at random states (1e-9); malformed files rejected
#     urdf-walk           every chain of every example-robot-data robot (conformance/urdf/
#                         walk.py, Pinocchio the oracle) through every runner
#     urdf-derivatives-check  regenerate the Pinocchio-oracle fixtures of the dynamics
#                         derivatives and the Jacobians' time derivatives
#                         (fixtures/*.pinocchio.json, conformance/urdf/derivatives.py) into
#                         build/ and compare them with the committed files (1e-12)
#   (the analytic IK fixtures' regeneration check, analytic-fixtures-check of mk/ik.mk, runs
#   in test-fixtures beside the pytest suite)
#   make urdf-fixtures    regenerate fixtures/urdf/ with Pinocchio (commit the result)
#   make urdf-derivatives regenerate fixtures/*.pinocchio.json (commit the result)
#   make urdf-bench       criterion: loading the Panda and UR5 URDFs
#
# The oracle's Python environment (Pinocchio, example-robot-data, the reference) lives in
# build/urdf-venv, pinned by conformance/urdf/requirements.txt.

# The C++ importer reads XML with tinyxml2, after expat has checked it (installed by
# `make deps` with the others).
APT_PACKAGES += libtinyxml2-dev libexpat1-dev

URDF_VENV    := $(BUILD)/urdf-venv
URDF_PYTHON  := $(URDF_VENV)/bin/python
URDF_REQS    := conformance/urdf/requirements.txt
URDF_TOOL    := $(ROOT)/target/release/mr-urdf
URDF_RUNNER  := $(ROOT)/target/release/mr_conformance
URDF_CPP_DIR := $(BUILD)/cmake/conformance/cpp

.PHONY: deps-urdf test-urdf urdf-rust urdf-conformance urdf-tool-check urdf-walk urdf-fixtures \
        urdf-bench urdf-derivatives urdf-derivatives-check
TEST_TARGETS += test-urdf

deps-urdf: $(URDF_VENV)/.installed

$(URDF_VENV)/.installed: $(URDF_REQS)
	@test -x $(URDF_PYTHON) || python3 -m venv $(URDF_VENV)
	$(URDF_PYTHON) -m pip install -q --disable-pip-version-check -r $(URDF_REQS)
	@touch $@

test-urdf: urdf-rust urdf-conformance urdf-tool-check urdf-walk urdf-derivatives-check
	@echo "test-urdf: importer, mr-urdf, the URDF fixtures and example-robot-data pass"

urdf-rust: deps-rust
	cargo fmt -p modern_robotics -p mr-urdf -- --check
	cargo clippy -j $(JOBS) -p modern_robotics -p mr-urdf --all-targets -- -D warnings
	cargo test -j $(JOBS) -p modern_robotics --test urdf
	cargo test -j $(JOBS) -p modern_robotics --doc robot
	cargo test -j $(JOBS) -p mr-urdf

urdf-conformance: deps-rust
	cargo build --release --locked -j $(JOBS) -p mr_conformance
	@status=0; $(URDF_RUNNER) fixtures/urdf || status=1; \
	for b in $$(cat $(URDF_CPP_DIR)/backends.txt 2>/dev/null); do \
	  echo "--- $$b"; $(URDF_CPP_DIR)/mr_conformance_$$b fixtures/urdf || status=1; \
	done; exit $$status

urdf-tool-check: deps-rust deps-urdf
	cargo build --release --locked -j $(JOBS) -p mr-urdf
	MR_URDF=$(URDF_TOOL) $(URDF_PYTHON) -m pytest -q -p no:cacheprovider conformance/urdf

# The walk's fixtures are written under build/ (they hold the package's documents) and run
# like `make conformance` runs fixtures/, every backend, with the report.
URDF_WALK := $(BUILD)/urdf-walk

urdf-walk: conformance-build deps-urdf
	$(URDF_PYTHON) conformance/urdf/walk.py --out $(URDF_WALK)
	@$(call mr_conformance_run,$(URDF_WALK),$(BUILD)/conformance-urdf-walk)

urdf-fixtures: deps-urdf
	$(URDF_PYTHON) conformance/urdf/generate.py --out fixtures/urdf

URDF_DERIV_REGEN := $(BUILD)/urdf-derivatives-regen

urdf-derivatives: deps-urdf
	$(URDF_PYTHON) conformance/urdf/derivatives.py --out fixtures

urdf-derivatives-check: deps-urdf
	@rm -rf $(URDF_DERIV_REGEN) && mkdir -p $(URDF_DERIV_REGEN)
	$(URDF_PYTHON) conformance/urdf/derivatives.py --out $(URDF_DERIV_REGEN)
	$(URDF_PYTHON) conformance/compare_fixtures.py --glob '*.pinocchio.json' fixtures \
	  $(URDF_DERIV_REGEN)

urdf-bench: deps-rust
	cargo bench -j $(JOBS) -p mr-urdf --bench load
