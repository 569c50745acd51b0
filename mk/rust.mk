# Rust crate `modern_robotics` (rust/): formatting, lints, tests (unit, integration,
# property, doc), and warning-free docs. Covers every module of the crate.

RUST_CRATE := modern_robotics

.PHONY: test-rust rust-doc rust-examples
TEST_TARGETS += test-rust

test-rust: deps-rust
	cargo fmt -p $(RUST_CRATE) -- --check
	cargo clippy -j $(JOBS) -p $(RUST_CRATE) --all-targets -- -D warnings
	cargo test -j $(JOBS) -p $(RUST_CRATE)
	cargo run --release -j $(JOBS) -q -p $(RUST_CRATE) --example ilqr_ur5
	@mkdir -p $(BUILD)
	cargo run --release -j $(JOBS) -q -p $(RUST_CRATE) --example all_ik_ur5 > $(BUILD)/all_ik_ur5.txt
	examples/downstream-cpp/check_output.sh $(BUILD)/all_ik_ur5.txt examples/all-ik/expected.txt
	RUSTDOCFLAGS="-D warnings" cargo doc -j $(JOBS) -p $(RUST_CRATE) --no-deps

# The crate's documentation, at target/doc/modern_robotics/index.html.
rust-doc: deps-rust
	RUSTDOCFLAGS="-D warnings" cargo doc -j $(JOBS) -p $(RUST_CRATE) --no-deps

# Run the examples in rust/examples/.
rust-examples: deps-rust
	cargo run -j $(JOBS) -q -p $(RUST_CRATE) --example seed
	cargo run -j $(JOBS) -q -p $(RUST_CRATE) --example ur5_ik
	cargo run --release -j $(JOBS) -q -p $(RUST_CRATE) --example ilqr_ur5
	cargo run --release -j $(JOBS) -q -p $(RUST_CRATE) --example all_ik_ur5
