#!/usr/bin/env bash
# The board firmwares (issue 18), from anywhere: `bash scripts/boards.sh [BOARD...]`
# (default: every examples/board-*). No hardware here: each is built and checked, not run.
# Installs what it needs (the thumb targets, LLVM's binutils or arm-none-eabi binutils), then
# per board:
#
#  1. builds it in release for its target (`.cargo/config.toml` of its folder) from its lock
#     file, and checks it with clippy (`-D warnings`);
#  2. checks from the linked binary that the control step cannot panic: no function that
#     `control_step` can reach (`scripts/stack.awk -v reach=1` on the disassembly) is a panic
#     function or the panic handler (the HAL's set-up code may panic; it runs before the loop
#     and a panic resets the board into a stopped state); on the Cortex-M0+ (all Q16.16), that
#     none is a floating-point routine;
#  3. prints flash (.boot2 + .vector_table + .text + .rodata + .data), static RAM (.data +
#     .bss + .uninit) and the stack bound of the control step (`scripts/stack.awk`; on the
#     RP2040 without the boot ROM's float routines), for the READMEs.
#
# Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
boards=("$@")
if [ ${#boards[@]} -eq 0 ]; then
  for d in examples/board-*/; do boards+=("$(basename "$d")"); done
fi

rustup target add thumbv6m-none-eabi thumbv7em-none-eabihf >/dev/null
rustup component add clippy >/dev/null 2>&1 || true
if command -v llvm-size >/dev/null && command -v llvm-objdump >/dev/null; then
  size=llvm-size objdump=llvm-objdump
else
  command -v arm-none-eabi-objdump >/dev/null || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends binutils-arm-none-eabi >/dev/null
  }
  size=arm-none-eabi-size objdump=arm-none-eabi-objdump
fi

fail() {
  echo "boards.sh: FAILED: $*" >&2
  exit 1
}

for b in "${boards[@]}"; do
  dir="$root/examples/$b"
  [ -d "$dir" ] || fail "no board $b (examples/$b)"
  cd "$dir"
  target=$(sed -n 's/^target *= *"\(.*\)"/\1/p' .cargo/config.toml)
  start=$SECONDS
  cargo build --release --locked -q
  cargo clippy --release --locked -q -- -D warnings
  elf="target/$target/release/fuzzydrive-$b"
  [ -f "$elf" ] || fail "$b: no binary $elf"
  "$objdump" -d --no-show-raw-insn "$elf" >"target/$b.dis"
  # rp2040-hal routes the soft-float and memory intrinsics to the boot ROM, through a table
  # read at run time: calls that leave the binary.
  external=""
  [ "$target" = thumbv6m-none-eabi ] && external='^(__aeabi_|__clzsi2$|_ZN10rp2040_hal5float)'
  reached=$(awk -v root=control_step -v reach=1 -v external="$external" \
    -f "$root/scripts/stack.awk" "target/$b.dis") ||
    fail "$b: the control step's call graph could not be read"
  if grep -E 'panicking|rust_begin_unwind|panic_handler' <<<"$reached"; then
    fail "$b: the control step can reach the panic machinery (above)"
  fi
  # The Cortex-M0+ board runs the whole loop in Q16.16: its control step reaches no
  # floating-point routine (soft float, or the boot ROM's).
  if [ "$target" = thumbv6m-none-eabi ] &&
    grep -E '__aeabi_[fd]|__(add|sub|mul|div|eq|ne|lt|le|gt|ge)[sd]f[23]|__unord[sd]f2|__float|__fix|__extend|__trunc|rp2040_hal5float' <<<"$reached"; then
    fail "$b: the control step reaches floating point (above)"
  fi
  stack=$(awk -v root=control_step -v external="$external" -f "$root/scripts/stack.awk" \
    "target/$b.dis" | cut -d' ' -f1)
  read -r flash ram < <("$size" -A "$elf" | awk '
    $1 == ".boot2" || $1 == ".vector_table" || $1 == ".text" || $1 == ".rodata" { f += $2 }
    $1 == ".data" { f += $2; r += $2 }
    $1 == ".bss" || $1 == ".uninit" { r += $2 }
    END { print f, r }')
  echo "  $b ($target): built and clippy-clean in $((SECONDS - start)) s; control_step reaches $(wc -l <<<"$reached") functions, none can panic; flash $flash B, static RAM $ram B, control-step stack bound $stack B"
done
echo "boards.sh: all checks passed"
