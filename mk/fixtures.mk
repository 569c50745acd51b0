# The fixture suite: generator, schema, regeneration check (conformance/README.md).
#
#   make fixtures        regenerate fixtures/*.json from the pinned Python reference
#   make test-fixtures   regenerate into build/fixtures-regen, compare every value with the
#                        committed files (1e-12), then run the pytest suite (schema, totals,
#                        every case not flagged reference_defect/beyond_reference recomputed
#                        through the reference, every flagged case checked independently)
#
# The generator is the package conformance/gen (python -m conformance.gen, run from the
# repository root); each file's generator_sha256 covers every module of it.

FIXTURES_REGEN := $(BUILD)/fixtures-regen

.PHONY: fixtures test-fixtures fixtures-regen-check fixtures-pytest
TEST_TARGETS += test-fixtures

fixtures: deps-venv
	$(PYTHON) -m conformance.gen --out fixtures

fixtures-regen-check: deps-venv
	@rm -rf $(FIXTURES_REGEN) && mkdir -p $(FIXTURES_REGEN)
	$(PYTHON) -m conformance.gen --quiet --out $(FIXTURES_REGEN)
	$(PYTHON) conformance/compare_fixtures.py fixtures $(FIXTURES_REGEN)

fixtures-pytest: deps-venv
	$(PYTHON) -m pytest -q -p no:cacheprovider conformance/tests

test-fixtures: deps-venv
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory fixtures-regen-check && \
	$(MAKE) --no-print-directory fixtures-pytest && \
	echo "test-fixtures: passed in $$(( $$(date +%s) - start )) s"
