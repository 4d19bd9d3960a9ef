#!/usr/bin/env bash
# The README's test command: every test of the workspace, on a fresh machine with only the
# Rust toolchain. Run from anywhere: `bash scripts/test.sh`.
set -euo pipefail
cd "$(dirname "$0")/.."
# Every dependency in the lock file, so that the scratch crates the tests build offline
# (generated controllers with each math backend) find theirs.
cargo fetch --locked
cargo test --workspace --locked
cargo test -p fuzzy-core --no-default-features --features micromath --locked
cargo test -p fuzzy-core --no-default-features --locked
