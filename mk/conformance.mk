# The conformance runners and the report (conformance/RUNNERS.md).
#
#   make conformance [FIXTURES=dir]  build every backend that exists, run every runner over
#                                    FIXTURES (default fixtures/), print the function x
#                                    backend table, write build/conformance/report.{json,md};
#                                    non-zero exit if any case failed
#   make test-conformance            the same over the committed fixtures/
#   make test-runners                self-test: the runners must fail on a perturbed expected
#                                    value (naming the case), a shape change, an unknown flag
#                                    and an unknown function, and pass on the unchanged copy;
#                                    plus the runners' lints and unit tests (cargo fmt/clippy/
#                                    test -p mr_conformance, ctest -L conformance)
#
# Backends: rust (target/release/mr_conformance, always), and the C++ runners configured
# by conformance/cpp/CMakeLists.txt in the shared CMake build (listed in
# build/cmake/conformance/cpp/backends.txt: cpp when modern_robotics::cpp exists, capi when
# modern_robotics::rust exists). A listed backend that produces no results fails the report.
# python (conformance/python/mr_conformance_python over the installed modern_robotics_rs)
# when mk/python.mk exists.

CONFORMANCE_OUT      := $(BUILD)/conformance
CONFORMANCE_RUST     := $(ROOT)/target/release/mr_conformance
CONFORMANCE_CPP_DIR  := $(BUILD)/cmake/conformance/cpp
# The C++ side is built by mk/cpp.mk's `cmake-build` when that file exists.
CONFORMANCE_CMAKE    := $(if $(wildcard $(ROOT)/mk/cpp.mk),cmake-build,)
CONFORMANCE_PYTHON   := $(if $(wildcard $(ROOT)/mk/python.mk),$(ROOT)/conformance/python/mr_conformance_python,)
CONFORMANCE_PY_BUILD := $(if $(CONFORMANCE_PYTHON),python-install,)
RUNNER_SELFTEST_FIXTURE ?= fixtures/FKinSpace.json

.PHONY: conformance test-conformance test-runners conformance-build
TEST_TARGETS += test-conformance test-runners

conformance-build: deps-rust $(CONFORMANCE_CMAKE) $(CONFORMANCE_PY_BUILD)
	cargo build --release --locked -j $(JOBS) -p mr_conformance

# $(1): fixture directory, $(2): output directory. Runs every runner (all of them, even
# after a failure, so the report shows every backend), then the report.
define mr_conformance_run
rm -f $(2)/rust.json $(2)/cpp.json $(2)/capi.json $(2)/python.json $(2)/report.json $(2)/report.md; \
mkdir -p $(2); status=0; expect=rust; results="$(2)/rust.json"; \
echo "--- rust: $(CONFORMANCE_RUST) $(1)"; \
$(CONFORMANCE_RUST) $(1) --json $(2)/rust.json --quiet || status=1; \
for b in $$(cat $(CONFORMANCE_CPP_DIR)/backends.txt 2>/dev/null); do \
  expect="$$expect,$$b"; results="$$results $(2)/$$b.json"; \
  echo "--- $$b: $(CONFORMANCE_CPP_DIR)/mr_conformance_$$b $(1)"; \
  $(CONFORMANCE_CPP_DIR)/mr_conformance_$$b $(1) --json $(2)/$$b.json --quiet || status=1; \
done; \
if [ -n "$(CONFORMANCE_PYTHON)" ]; then \
  expect="$$expect,python"; results="$$results $(2)/python.json"; \
  echo "--- python: $(CONFORMANCE_PYTHON) $(1)"; \
  $(CONFORMANCE_PYTHON) $(1) --json $(2)/python.json --quiet || status=1; \
fi; \
echo; python3 $(ROOT)/conformance/report.py --expect "$$expect" --out $(2) --fixtures $(1) \
  $$results || status=1; \
exit $$status
endef

conformance: conformance-build
	@$(call mr_conformance_run,$(FIXTURES),$(CONFORMANCE_OUT))

test-conformance: conformance-build
	@$(call mr_conformance_run,fixtures,$(CONFORMANCE_OUT))

# Mutates a copy of a fixture file: python3 -c "$$MR_MUTATE_PY" KIND SRC DST prints the id
# (as JSON) of the case it changed. KIND: value (first expected number + 1e-3), shape (one
# extra element in the first expected list of numbers), flag (an unknown flag), function
# (an unknown function name), none (unchanged copy).
define MR_MUTATE_PY
import json, sys
kind, src, dst = sys.argv[1:4]
doc = json.load(open(src))
def find(x, want):
    if want == "number" and isinstance(x, (int, float)) and not isinstance(x, bool):
        return ()
    if want == "list" and isinstance(x, list) and x and all(
            isinstance(y, (int, float)) and not isinstance(y, bool) for y in x):
        return ()
    items = x.items() if isinstance(x, dict) else enumerate(x) if isinstance(x, list) else []
    for k, y in items:
        p = find(y, want)
        if p is not None:
            return (k,) + p
    return None
want = "list" if kind == "shape" else "number"
case = next(c for c in doc["cases"] if "expected" in c and find(c["expected"], want) is not None)
path = find(case["expected"], want)
node = case["expected"]
for k in path[:-1]:
    node = node[k]
if kind == "value":
    node[path[-1]] += 1e-3
elif kind == "shape":
    node[path[-1]].append(0.0)
elif kind == "flag":
    case["flags"] = case.get("flags", []) + ["no_such_flag"]
elif kind == "function":
    doc["function"] = "NoSuchFunction"
json.dump(doc, open(dst, "w"), indent=1)
print(json.dumps(case["id"]))
endef
export MR_MUTATE_PY

test-runners: conformance-build
	@test -f $(RUNNER_SELFTEST_FIXTURE) || { echo "test-runners: $(RUNNER_SELFTEST_FIXTURE) missing"; exit 1; }
	@tmp=$$(mktemp -d /tmp/mr-test-runners.XXXXXX); trap 'rm -rf "$$tmp"' EXIT; \
	fn=$$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["function"])' $(RUNNER_SELFTEST_FIXTURE)); \
	runners="$(CONFORMANCE_RUST)"; \
	for b in $$(cat $(CONFORMANCE_CPP_DIR)/backends.txt 2>/dev/null); do \
	  runners="$$runners $(CONFORMANCE_CPP_DIR)/mr_conformance_$$b"; done; \
	runners="$$runners $(CONFORMANCE_PYTHON)"; \
	fail=0; mkdir -p "$$tmp/out"; \
	for kind in none value shape flag function; do \
	  mkdir -p "$$tmp/$$kind"; echo "ignored" > "$$tmp/$$kind/README.txt"; \
	  mkdir -p "$$tmp/$$kind/robots"; echo '{"not": "a fixture"}' > "$$tmp/$$kind/robots/x.json"; \
	  id=$$(python3 -c "$$MR_MUTATE_PY" $$kind $(RUNNER_SELFTEST_FIXTURE) "$$tmp/$$kind/$$fn.json"); \
	  case $$kind in \
	    value) want="$$fn case $$id "; ;; shape) want="shape mismatch"; ;; \
	    flag) want="unknown flag \"no_such_flag\""; ;; function) want="unknown function 'NoSuchFunction'"; ;; \
	    none) want=""; ;; esac; \
	  for r in $$runners; do \
	    name=$$(basename $$r); \
	    if $$r "$$tmp/$$kind" --json "$$tmp/out/$$kind-$$name.json" > "$$tmp/out/$$kind-$$name.log" 2>&1; then rc=0; else rc=$$?; fi; \
	    if [ $$kind = none ]; then \
	      if [ $$rc -eq 0 ]; then echo "ok   $$name passes the unchanged copy of $$fn.json"; \
	      else echo "FAIL $$name fails the unchanged copy (rc $$rc):"; cat "$$tmp/out/$$kind-$$name.log"; fail=1; fi; \
	    elif [ $$rc -ne 0 ] && grep -qF -- "$$want" "$$tmp/out/$$kind-$$name.log"; then \
	      echo "ok   $$name fails ($$kind, case $$id): $$(grep -F -- "$$want" "$$tmp/out/$$kind-$$name.log" | head -1 | cut -c1-160)"; \
	    else echo "FAIL $$name did not fail naming '$$want' ($$kind, rc $$rc):"; cat "$$tmp/out/$$kind-$$name.log"; fail=1; fi; \
	  done; \
	done; \
	exit $$fail
	cargo fmt -p mr_conformance -- --check
	cargo clippy -q --locked -j $(JOBS) -p mr_conformance --all-targets --no-deps -- -D warnings
	cargo test -q --locked -j $(JOBS) -p mr_conformance
	@if [ -n "$$(cat $(CONFORMANCE_CPP_DIR)/backends.txt 2>/dev/null)" ]; then \
	  ctest --test-dir $(BUILD)/cmake -L '^conformance$$' --output-on-failure; fi
	@echo "test-runners: every runner rejects a wrong value, a wrong shape, an unknown flag and an unknown function"
