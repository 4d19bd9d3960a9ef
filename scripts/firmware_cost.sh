#!/usr/bin/env bash
# Cost of the paper's controller on the emulated Cortex-M boards (issue 6), as a markdown table:
# `bash scripts/firmware_cost.sh` (about 3 minutes from cold; installs the thumb targets and QEMU).
#
# * Instructions per inference: the `cost` binary under QEMU with `-icount shift=10`, counted with
#   SysTick and calibrated against a delay loop (method in examples/firmware/src/bin/cost.rs and
#   ../shared/EMBEDDED.md); 1024 inputs spread over the input space. Instruction counts, not
#   cycles. One build per measurement (`FUZZYDRIVE_COST`), and one with all of them.
# * Flash and static RAM of the controller: section sizes of `footprint` (one inference, on
#   opaque inputs) minus `footprint_baseline` (the same program without it).
# * Heap: whether any firmware binary links an allocator.
#
# Both for the measured `release` profile (opt-level 3, fat LTO) and, for comparison, the
# `size` profile (opt-level "z"). Exits non-zero only if a measurement fails, not when a target
# is missed: the table says which targets are met.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
out="$root/out/firmware"
mkdir -p "$out"

rustup target add thumbv6m-none-eabi thumbv7em-none-eabihf >/dev/null
if ! command -v qemu-system-arm >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends qemu-system-arm >/dev/null
fi
if command -v llvm-size >/dev/null && command -v llvm-nm >/dev/null && command -v llvm-objdump >/dev/null; then
  size=llvm-size nm=llvm-nm objdump=llvm-objdump
else
  command -v arm-none-eabi-objdump >/dev/null || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends binutils-arm-none-eabi >/dev/null
  }
  size=arm-none-eabi-size nm=arm-none-eabi-nm objdump=arm-none-eabi-objdump
fi

cd "$root/examples/firmware"
m4f=thumbv7em-none-eabihf
m0=thumbv6m-none-eabi
qemu_args() {
  case $1 in
    "$m4f") echo "-cpu cortex-m4 -machine mps2-an386" ;;
    "$m0") echo "-cpu cortex-m0 -machine microbit" ;;
  esac
}

# run_cost TARGET PROFILE LOG [MEASUREMENT]: build the `cost` binary for one measurement
# (FUZZYDRIVE_COST; none: all seven in one program) and run it with instruction counting,
# appending its output to LOG.
run_cost() {
  local target=$1 profile=$2 log=$3
  FUZZYDRIVE_COST=${4:-} cargo build --locked -q --profile "$profile" --target "$target" --bin cost
  local part
  part=$(mktemp)
  # shellcheck disable=SC2046
  if ! timeout 600 qemu-system-arm $(qemu_args "$target") -nographic \
    -semihosting-config enable=on,target=native -icount shift=10 \
    -kernel "target/$target/$profile/cost" >"$part" || ! grep -q '^result PASS' "$part"; then
    cat "$part" >&2
    echo "firmware_cost.sh: the measurement ${4:-(all)} failed on $target ($profile)" >&2
    exit 1
  fi
  cat "$part" >>"$log"
  rm -f "$part"
}

# cost TARGET PROFILE MEASUREMENTS...: each measurement in its own build (its controller has one
# call site, as in a firmware that flashes one controller), then all of them in one program
# (the engines' code shared by several call sites: the `shared_` lines); one log.
cost() {
  local target=$1 profile=$2
  shift 2
  local log="$out/cost-$target-$profile.log"
  : >"$log"
  for m in "$@"; do
    run_cost "$target" "$profile" "$log" "$m"
  done
  run_cost "$target" "$profile" "$log"
}

# field LOG NAME KEY: the value of KEY on the `cost name=NAME` line.
field() {
  awk -v n="name=$2" -v k="$3" '$1 == "cost" && $2 == n {
    for (i = 3; i <= NF; i++) { split($i, kv, "="); if (kv[1] == k) print kv[2] } }' "$1"
}

# Sum of the sizes of the named sections of an ELF.
sections() {
  local elf=$1
  shift
  "$size" -A "$elf" | awk -v want=" $* " 'index(want, " " $1 " ") { s += $2 } END { print s + 0 }'
}

# stack ELF FUNCTION: worst-case stack depth of the call tree under FUNCTION (a substring of
# its mangled name), from the linked binary's code (scripts/stack.awk): "N B", or why not.
stack() {
  local depth
  depth=$("$objdump" -d --no-show-raw-insn "$1" | awk -v root="$2" -f "$root/scripts/stack.awk" 2>/dev/null | cut -d' ' -f1) || true
  case $depth in
    [0-9]*) echo "$depth B" ;;
    *) echo "not bounded (scripts/stack.awk says why)" ;;
  esac
}

# footprint TARGET PROFILE [FEATURES...]: "flash ram stack" of the controller, in bytes.
footprint() {
  local target=$1 profile=$2
  shift 2
  cargo build --locked -q --profile "$profile" --target "$target" \
    --bin footprint --bin footprint_baseline "$@"
  local dir="target/$target/$profile"
  local flash=$(($(sections "$dir/footprint" .text .rodata) - $(sections "$dir/footprint_baseline" .text .rodata)))
  local ram=$(($(sections "$dir/footprint" .data .bss) - $(sections "$dir/footprint_baseline" .data .bss)))
  # The inference function's mangled name: `infer_f32`/`infer_q16`, or `infer_agile_…`.
  # (Not `root`: stack() reads the repository's `$root`.)
  local function=9footprint9infer_
  case "$*" in *agile*) function=9footprint15infer_agile_ ;; esac
  echo "$flash $ram $(stack "$dir/footprint" "$function")"
}

all="f32_exact q16_exact q16_101 step_f32 step_q16 step_fixed agile_f32 agile_q16"
# shellcheck disable=SC2086
cost "$m4f" release $all
# shellcheck disable=SC2086
cost "$m0" release $all
cost "$m4f" size f32_exact
cost "$m0" size q16_exact
read -r flash_m4f_f32 ram_m4f_f32 stack_m4f_f32 < <(footprint "$m4f" release --features f32)
read -r flash_m4f_q16 ram_m4f_q16 stack_m4f_q16 < <(footprint "$m4f" release --features q16)
read -r flash_m0_q16 ram_m0_q16 stack_m0_q16 < <(footprint "$m0" release --features q16)
read -r flash_m0_f32 ram_m0_f32 stack_m0_f32 < <(footprint "$m0" release --features f32)
read -r flash_m4f_agile ram_m4f_agile stack_m4f_agile < <(footprint "$m4f" release --features f32,agile)
read -r flash_m0_agile ram_m0_agile stack_m0_agile < <(footprint "$m0" release --features q16,agile)
read -r zflash_m4f zram_m4f zstack_m4f < <(footprint "$m4f" size --features f32)
# A larger piecewise-linear controller with the default math backend and with NoMath.
pwl_flash() {
  cargo build --locked -q --release --target "$m4f" --bin footprint_pwl --bin footprint_baseline "$@"
  local dir="target/$m4f/release"
  echo $(($(sections "$dir/footprint_pwl" .text .rodata) - $(sections "$dir/footprint_baseline" .text .rodata)))
}
pwl_nomath=$(pwl_flash --features nomath)
pwl_default=$(pwl_flash)
pwl_math=$("$nm" -C "target/$m4f/release/footprint_pwl" | grep -ciE 'libm|expf|powf' || true)
read -r zflash_m0 zram_m0 zstack_m0 < <(footprint "$m0" size --features q16)

cargo build --locked -q --release --target "$m4f" --bins
cargo build --locked -q --release --target "$m0" --bins
step_stack_m4f=$(stack "target/$m4f/release/panic_free" 10panic_free12control_step)
step_stack_m0=$(stack "target/$m0/release/panic_free" 10panic_free12control_step)
heap="none: no allocator symbol in any binary"
for t in "$m4f" "$m0"; do
  for b in fuzzydrive-firmware cost panic_free footprint; do
    if "$nm" "target/$t/release/$b" | grep -qE '__rust_alloc|__rg_alloc|__rust_no_alloc'; then
      heap="**an allocator is linked** (target/$t/release/$b)"
    fi
  done
done

kib() { awk -v b="$1" 'BEGIN { printf "%.1f KiB", b / 1024 }'; }
yes_no() { awk -v x="$1" -v lim="$2" 'BEGIN { print (x <= lim) ? "yes" : "**no**" }'; }
# row LOG NAME: "mean | min – max" of one measurement.
row() {
  echo "$(field "$1" "$2" mean) | $(field "$1" "$2" min) – $(field "$1" "$2" max)"
}
r4="$out/cost-$m4f-release.log"
r0="$out/cost-$m0-release.log"
z4="$out/cost-$m4f-size.log"
z0="$out/cost-$m0-size.log"
tpi4=$(sed -n 's/^calibration ticks_per_instruction=\([0-9.]*\).*/\1/p' "$r4" | head -1)
tpi0=$(sed -n 's/^calibration ticks_per_instruction=\([0-9.]*\).*/\1/p' "$r0" | head -1)

cat <<EOF
Measured $(date -u +%Y-%m-%d) with $(rustc --version | cut -d' ' -f1-2), $(qemu-system-arm --version | head -1 | sed 's/ (.*//'), by \`bash scripts/firmware_cost.sh\`.

**Instructions per inference** of the paper's controller (both wheels), QEMU \`-icount shift=10\`
with SysTick (calibrated: $tpi4 ticks per instruction on mps2-an386, $tpi0 on microbit), over 1024
inputs spread over the input space; release profile (opt-level 3, fat LTO). Each measurement is
its own build, with the controller at one call site as in a firmware that flashes one
controller: the optimiser folds the \`const\` configuration into the code. "Shared" is the
same measurement in a program that uses several engines, whose code then runs on the
configuration as data.

| core (QEMU board) | controller | mean | min – max | shared, mean | target | met |
|---|---|---|---|---|---|---|
| Cortex-M4F (mps2-an386) | f32, exact centroid | $(row "$r4" f32_exact) | $(field "$r4" shared_f32_exact mean) | ≤ 1,500 | $(yes_no "$(field "$r4" f32_exact mean)" 1500) |
| Cortex-M0 (microbit) | Q16.16, exact centroid | $(row "$r0" q16_exact) | $(field "$r0" shared_q16_exact mean) | ≤ 5,000 | $(yes_no "$(field "$r0" q16_exact mean)" 5000) |
| Cortex-M4F (mps2-an386) | Q16.16, exact centroid | $(row "$r4" q16_exact) | $(field "$r4" shared_q16_exact mean) | | |
| Cortex-M0 (microbit) | f32 (soft float), exact centroid | $(row "$r0" f32_exact) | $(field "$r0" shared_f32_exact mean) | | |
| Cortex-M4F (mps2-an386) | Q16.16, 101-point centroid | $(row "$r4" q16_101) | $(field "$r4" shared_q16_101 mean) | | |
| Cortex-M0 (microbit) | Q16.16, 101-point centroid | $(row "$r0" q16_101) | $(field "$r0" shared_q16_101 mean) | | |
| Cortex-M4F (mps2-an386) | whole control step, f32 | $(row "$r4" step_f32) | $(field "$r4" shared_step_f32 mean) | | |
| Cortex-M0 (microbit) | whole control step, Q16.16 controller, \`f32\` navigator | $(row "$r0" step_q16) | $(field "$r0" shared_step_q16 mean) | | |
| Cortex-M0 (microbit) | whole control step, all Q16.16 (navigator too) | $(row "$r0" step_fixed) | $(field "$r0" shared_step_fixed mean) | ≤ 8,000 | $(yes_no "$(field "$r0" step_fixed mean)" 8000) |
| Cortex-M4F (mps2-an386) | whole control step, all Q16.16 | $(row "$r4" step_fixed) | $(field "$r4" shared_step_fixed mean) | | |
| Cortex-M4F (mps2-an386) | AGILE, f32, exact centroid | $(row "$r4" agile_f32) | $(field "$r4" shared_agile_f32 mean) | | |
| Cortex-M0 (microbit) | AGILE, Q16.16, exact centroid | $(row "$r0" agile_q16) | $(field "$r0" shared_agile_q16 mean) | | |

The control step is what the robot runs every 10 ms: pose estimate (complementary filter with
the kinematics), goal errors, arrival latch, the controller, saturation and the motor adapter,
over the first 1024 steps of case B. "All Q16.16": the navigator too (\`ROBOT_Q16\`: CORDIC
\`sin\`/\`cos\`/\`atan2\`, no floating point), fed by the Q16 simulation.

**Flash and RAM of the controller** (\`footprint\` − \`footprint_baseline\`: one inference on
opaque inputs, in the controller's number type as the cost is measured, with its share of the
runtime library and its \`const\` configuration, against the same program without it):

| core | controller | flash (.text + .rodata) | static RAM (.data + .bss) | stack, worst case | target | met |
|---|---|---|---|---|---|---|
| Cortex-M4F | f32, exact centroid | $(kib "$flash_m4f_f32") ($flash_m4f_f32 B) | $ram_m4f_f32 B | $stack_m4f_f32 | ≤ 8 KiB flash, ≤ 1 KiB RAM | $(yes_no "$flash_m4f_f32" 8192) / $(yes_no "$ram_m4f_f32" 1024) |
| Cortex-M0 | Q16.16, exact centroid | $(kib "$flash_m0_q16") ($flash_m0_q16 B) | $ram_m0_q16 B | $stack_m0_q16 | ≤ 8 KiB flash, ≤ 1 KiB RAM | $(yes_no "$flash_m0_q16" 8192) / $(yes_no "$ram_m0_q16" 1024) |
| Cortex-M4F | Q16.16, exact centroid | $(kib "$flash_m4f_q16") | $ram_m4f_q16 B | $stack_m4f_q16 | | |
| Cortex-M0 | f32 (soft float), exact centroid | $(kib "$flash_m0_f32") | $ram_m0_f32 B | $stack_m0_f32 | | |
| Cortex-M4F | AGILE, f32, exact centroid | $(kib "$flash_m4f_agile") ($flash_m4f_agile B) | $ram_m4f_agile B | $stack_m4f_agile | | |
| Cortex-M0 | AGILE, Q16.16, exact centroid | $(kib "$flash_m0_agile") ($flash_m0_agile B) | $ram_m0_agile B | $stack_m0_agile | | |

A larger piecewise-linear controller (\`line_follower\` in the firmware crate: 3 inputs with 5,
3 and 2 terms, 2 outputs, 30 rules, exact centroid, \`f32\`, Cortex-M4F): $pwl_default B of
flash with the default math backend, $pwl_nomath B with \`NoMath\`; $pwl_math math-library
symbols linked with the default backend. An engine whose shapes are all piecewise linear
evaluates them without its backend.

Stack: the deepest call path under the inference function in the linked binary
(\`scripts/stack.awk\`: each function's prologue, \`push\` and \`sub sp\`, plus its deepest
callee; there is no recursion, and a call through a register goes to a function whose address
the caller loads), not counting the 32 bytes the core pushes on an exception. The whole control
step (\`control_step\` of \`panic_free\`, with the pose estimate's \`sin\`/\`cos\`; the
deeper of its two instances, \`f32\` and Q16, which \`panic_free\` both links):
$step_stack_m4f on the Cortex-M4F, $step_stack_m0 on the Cortex-M0. That step reaches the
engine through a reference, so its code also links the general sweep of the exact centroid,
which the paper's (chained) outputs never run; the bound counts its frame.

Heap: $heap (the firmware has no global allocator and does not link \`alloc\`).

**Optimised for size instead** (profile \`size\`, opt-level "z"; for comparison):

| core | controller | instructions per inference, mean | min – max | flash | static RAM | stack |
|---|---|---|---|---|---|---|
| Cortex-M4F | f32, exact centroid | $(row "$z4" f32_exact) | $(kib "$zflash_m4f") | $zram_m4f B | $zstack_m4f |
| Cortex-M0 | Q16.16, exact centroid | $(row "$z0" q16_exact) | $(kib "$zflash_m0") | $zram_m0 B | $zstack_m0 |
EOF
