#!/usr/bin/env bash
# Where a firmware measurement's instructions go, by function (issue 17): builds the `cost`
# binary for one measurement (`FUZZYDRIVE_COST`, as `scripts/firmware_cost.sh` does), runs it
# under QEMU with an execution log, and prints a flat profile of the measured function's call
# tree (instructions per call, by function; `scripts/firmware_profile.py`).
#
#   bash scripts/firmware_profile.sh                                  # the all-Q16 control step, M0
#   bash scripts/firmware_profile.sh step_f32 control_step thumbv7em-none-eabihf
#   bash scripts/firmware_profile.sh q16_exact infer_q16
# (`control_step`: the measured build links one instance of it.)
#
# The log is large (about 2 GB for the control step: out/firmware/profile.log, deleted after).
# Instruction counts from the log, not SysTick: within 1 % of `firmware_cost.sh`'s (11,105
# against 11,135 for the control step), which also count the measurement window's own call.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
measurement=${1:-step_fixed}
function=${2:-control_step}
target=${3:-thumbv6m-none-eabi}
out="$root/out/firmware"
mkdir -p "$out"
rustup target add "$target" >/dev/null
command -v qemu-system-arm >/dev/null || {
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends qemu-system-arm >/dev/null
}
nm=$(command -v llvm-nm || command -v arm-none-eabi-nm) || {
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends binutils-arm-none-eabi >/dev/null
  nm=arm-none-eabi-nm
}
case $target in
  thumbv6m-none-eabi) board="-cpu cortex-m0 -machine microbit" ;;
  *) board="-cpu cortex-m4 -machine mps2-an386" ;;
esac
cd examples/firmware
FUZZYDRIVE_COST=$measurement cargo build --locked -q --release --target "$target" --bin cost
elf="target/$target/release/cost"
"$nm" -n "$elf" >"$out/profile.syms"
trap 'rm -f "$out/profile.log"' EXIT
# shellcheck disable=SC2086
timeout 1200 qemu-system-arm $board -nographic -semihosting-config enable=on,target=native \
  -icount shift=10 -d in_asm,exec,nochain -D "$out/profile.log" -kernel "$elf" | grep '^cost '
python3 "$root/scripts/firmware_profile.py" "$out/profile.syms" "$out/profile.log" "$function"
