# The fixture suite: generator, schema, regeneration check (conformance/README.md).
#
#   make fixtures        regenerate fixtures/*.json from the pinned Python reference
#   make test-fixtures   regenerate into build/fixtures-regen, compare every value with the
#                        committed files (1e-12); regenerate again with this machine's own
#                        arithmetic in the generator's process (its native OpenBLAS kernel,
#                        numpy SIMD and libm: what the pin of conformance/gen/kernels.py
#                        replaces) and compare that too; then run the pytest suite (schema,
#                        totals, every case not flagged reference_defect/beyond_reference
#                        recomputed through the reference, every flagged case checked
#                        independently), and beside it the analytic-IK fixtures' regeneration
#                        check (mk/ik.mk: analytic-fixtures-check)
#
# The generator is the package conformance/gen (python -m conformance.gen, run from the
# repository root); each file's generator_sha256 covers every module of it.

FIXTURES_REGEN := $(BUILD)/fixtures-regen
# The generator's own process with the machine's arithmetic instead of the pinned one (an
# empty value means "the default": autodetected kernel, every SIMD target, libm's choice).
NATIVE_ARITH   := OPENBLAS_CORETYPE= NPY_DISABLE_CPU_FEATURES= GLIBC_TUNABLES=
# Off x86-64 the canonical kernel does not exist: reference_output is compared by shape.
# The *.pinocchio.json files are conformance/urdf/derivatives.py's (mk/urdf.mk checks them).
COMPARE_OPTS   := $(if $(filter x86_64,$(shell uname -m)),,--loose-records) \
                  --exclude '*.pinocchio.json'

.PHONY: fixtures test-fixtures fixtures-regen-check fixtures-regen-pinned fixtures-regen-native \
        fixtures-pytest
TEST_TARGETS += test-fixtures

fixtures: deps-venv
	$(PYTHON) -m conformance.gen --out fixtures

# The two regenerations are independent single-threaded processes: on two cores they run
# side by side (test-fixtures).
fixtures-regen-check: deps-venv
	@$(MAKE) --no-print-directory -j2 -O fixtures-regen-pinned fixtures-regen-native

fixtures-regen-pinned: deps-venv
	@rm -rf $(FIXTURES_REGEN) && mkdir -p $(FIXTURES_REGEN)
	$(PYTHON) -m conformance.gen --quiet --out $(FIXTURES_REGEN)
	$(PYTHON) conformance/compare_fixtures.py $(COMPARE_OPTS) fixtures $(FIXTURES_REGEN)

fixtures-regen-native: deps-venv
	@rm -rf $(FIXTURES_REGEN)-native && mkdir -p $(FIXTURES_REGEN)-native
	$(NATIVE_ARITH) $(PYTHON) -m conformance.gen --quiet --out $(FIXTURES_REGEN)-native
	$(PYTHON) conformance/compare_fixtures.py $(COMPARE_OPTS) fixtures $(FIXTURES_REGEN)-native

fixtures-pytest: deps-venv
	$(PYTHON) -m pytest -q -p no:cacheprovider conformance/tests

test-fixtures: deps-venv
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory fixtures-regen-check && \
	$(MAKE) --no-print-directory -j2 -O fixtures-pytest analytic-fixtures-check && \
	echo "test-fixtures: passed in $$(( $$(date +%s) - start )) s"
