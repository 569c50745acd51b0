#!/usr/bin/env bash
# test-wheel.sh DIST_DIR ROOT — the wheel of DIST_DIR installed as a user installs it: a new
# venv, no Rust toolchain reachable (PATH without cargo's bin directory, RUSTUP_HOME and
# CARGO_HOME pointed at empty directories, so nothing can fall back to a source build), then
# the reference's docstring examples against the installed package, run from outside the
# source tree.
set -euo pipefail
dist=$1 root=$2
wheel=$(ls "$dist"/modern_robotics_rs-*.whl | head -1)
tmp=$(mktemp -d /tmp/mr-wheel.XXXXXX); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/empty-rustup" "$tmp/empty-cargo"
path=$(tr ':' '\n' <<< "$PATH" | grep -v -e '/\.cargo/bin' -e '^$' | paste -sd: -)
export PATH=$path RUSTUP_HOME=$tmp/empty-rustup CARGO_HOME=$tmp/empty-cargo
unset CARGO_TARGET_DIR CARGO_BUILD_JOBS
if command -v cargo >/dev/null || command -v rustc >/dev/null; then
  echo "test-wheel: cargo or rustc still on PATH ($(command -v cargo rustc))"; exit 1
fi
echo "test-wheel: $(basename "$wheel"), installed with no cargo/rustc on PATH"
python3 -m venv "$tmp/venv"
py=$tmp/venv/bin/python
"$py" -m pip install -q --disable-pip-version-check \
  -r "$root/conformance/requirements.txt" -r "$root/python/requirements-test.txt"
"$py" -m pip install -q --disable-pip-version-check --no-deps --only-binary=:all: "$wheel"
cd "$tmp"
"$py" -c "import modern_robotics_rs as m, sys; assert m.__file__.startswith(sys.prefix), m.__file__; print('imported', m.__file__)"
MPLBACKEND=Agg "$py" -m pytest -q -p no:cacheprovider "$root/python/tests/test_docstring_examples.py"
echo "test-wheel: the reference's docstring examples pass against the installed wheel"
