#!/usr/bin/env bash
# The README's firmware quick start, tried as a new user would, from anywhere:
# `bash scripts/quickstart.sh`. Installs what it needs (the thumbv7em target, QEMU), then
#
#  1. builds examples/quickstart in release for thumbv7em-none-eabihf (Cortex-M4F);
#  2. runs it under QEMU (mps2-an386, `-icount shift=10`): the stand-in board sweeps the line
#     sensor past both ends and then reads NaN; the run must end with `result PASS` (the robot
#     turns towards the line, and both motors stop on the NaN reading) and exit 0;
#  3. prints the flash and static RAM of the binary (llvm-size) and the instructions per
#     control step the board counted;
#  4. checks the binary links no math library (every shape is piecewise linear, with the
#     default features), no panic path and no `core::fmt`.
#
# Exits non-zero on the first failure. About 30 s from cold on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/../examples/quickstart"
target=thumbv7em-none-eabihf
rustup target add "$target" >/dev/null
if ! command -v qemu-system-arm >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends qemu-system-arm >/dev/null
fi
if command -v llvm-nm >/dev/null && command -v llvm-size >/dev/null; then
  nm=llvm-nm size=llvm-size
else
  command -v arm-none-eabi-nm >/dev/null || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends binutils-arm-none-eabi >/dev/null
  }
  nm=arm-none-eabi-nm size=arm-none-eabi-size
fi
fail() { echo "quickstart.sh: $*" >&2; exit 1; }

cargo build --release --locked -q
elf="target/$target/release/quickstart"
log=$(mktemp)
timeout 120 cargo run --release --locked -q >"$log" || { cat "$log"; fail "the run under QEMU failed"; }
grep -q '^result PASS$' "$log" || { cat "$log"; fail "no 'result PASS'"; }
steps=$(grep '^instructions per control step' "$log") || { cat "$log"; fail "no instruction count"; }

read -r text data bss _ < <("$size" "$elf" | tail -1)
symbols=$("$nm" -C "$elf")
if grep -iE 'libm|expf|sqrtf|powf' <<<"$symbols"; then fail "a math library is linked"; fi
if grep -E 'rust_begin_unwind|core::panicking' <<<"$symbols"; then fail "a panic path is linked"; fi
if grep -E 'core::fmt' <<<"$symbols"; then fail "core::fmt is linked"; fi

echo "quick start (Cortex-M4F, QEMU mps2-an386): result PASS"
echo "  flash $((text + data)) B, static RAM $((data + bss)) B (llvm-size: whole binary, stand-in board included)"
echo "  $steps"
echo "  no math library, no panic path, no core::fmt linked"
