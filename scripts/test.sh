#!/usr/bin/env bash
# The README's test command: every test of the workspace, on a fresh machine with only the
# Rust toolchain. Run from anywhere: `bash scripts/test.sh`.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --locked
cargo test -p fuzzy-core --no-default-features --features micromath --locked
cargo test -p fuzzy-core --no-default-features --locked
