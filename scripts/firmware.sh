#!/usr/bin/env bash
# The device check of issue 6 (see examples/firmware/README.md), from anywhere:
# `bash scripts/firmware.sh`. Installs what it needs (thumb targets, QEMU), then:
#
#  1. builds the firmware for thumbv7em-none-eabihf (Cortex-M4F) and thumbv6m-none-eabi (Cortex-M0);
#  2. runs the paper's case B under QEMU: f32 controller on mps2-an386, Q16 on microbit, and the
#     other two pairings (Q16 on the M4F, f32 in soft float on the M0), and AGILE (Q16 on the
#     M0, f32 on the M4F); each must exit 0 (goal reached, motors at 0 % duty);
#  3. runs the same mission on the host (`examples/device_trajectory.rs`) and compares: every
#     pairing bit for bit (the README's "bit-identical in every pairing"), and every trace's
#     summary against the README's figures (goal reached at 36.46 s, 0.0497 m from it; AGILE
#     at 25.73 s, 0.0261 m; the fuzzy tracker on the figure-eight, Q16 and f32, a steady RMS
#     error of 6.89 mm);
#  4. checks the control step is panic-free: `panic_free` runs case B through the navigator,
#     controller and motor adapter (and, with the feature track, the figure-eight through the
#     fuzzy tracker), and its linked binary has no panic handler and no `core::panicking`
#     function; no binary links an allocator.
#
# Exits non-zero on the first failure. Traces go to out/firmware/.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
out="$root/out/firmware"
mkdir -p "$out"
targets=(thumbv7em-none-eabihf thumbv6m-none-eabi)

rustup target add "${targets[@]}" >/dev/null
if ! command -v qemu-system-arm >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends qemu-system-arm >/dev/null
fi
if command -v llvm-nm >/dev/null && command -v llvm-objdump >/dev/null; then
  nm=llvm-nm objdump=llvm-objdump
else
  command -v arm-none-eabi-nm >/dev/null || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends binutils-arm-none-eabi >/dev/null
  }
  nm=arm-none-eabi-nm objdump=arm-none-eabi-objdump
fi

fail() {
  echo "firmware.sh: FAILED: $*" >&2
  exit 1
}

cd "$root/examples/firmware"
for t in "${targets[@]}"; do
  cargo build --release --locked --target "$t" --bins
done

# run TARGET LOG [FEATURES...]: the closed loop under QEMU (the runner of .cargo/config.toml).
run() {
  local target=$1 log=$2
  shift 2
  local start=$SECONDS
  if ! timeout 600 cargo run --release --locked -q --target "$target" "$@" >"$log"; then
    tail -n 5 "$log" >&2 || true
    fail "the firmware on $target $* did not reach the goal (trace: $log)"
  fi
  echo "  $target ${*:-(default controller)}: $(grep '^summary' "$log" | cut -d' ' -f2-3), QEMU run $((SECONDS - start)) s"
}
echo "==> case B under QEMU"
run thumbv7em-none-eabihf "$out/m4f-f32.log"
run thumbv6m-none-eabi "$out/m0-q16.log"
run thumbv7em-none-eabihf "$out/m4f-q16.log" --features q16
run thumbv6m-none-eabi "$out/m0-f32.log" --features f32
# AGILE, the recommended go-to-goal controller: Q16 on the M0, f32 on the M4F.
run thumbv6m-none-eabi "$out/m0-agile-q16.log" --features agile
run thumbv7em-none-eabihf "$out/m4f-agile-f32.log" --features agile
# The fuzzy tracker on the figure-eight under case B's noise: Q16 on the M0, f32 on the M4F.
run thumbv6m-none-eabi "$out/m0-track-q16.log" --features track
run thumbv7em-none-eabihf "$out/m4f-track-f32.log" --features track
# Everything in Q16.16 (navigator, plant, noise, controller): no floating point, both cores.
run thumbv6m-none-eabi "$out/m0-fixed.log" --features fixed
run thumbv7em-none-eabihf "$out/m4f-fixed.log" --features fixed

echo "==> panic-freedom of the control step"
# The feature runs above rebuilt the default binaries' dependencies only; rebuild the default set.
for t in "${targets[@]}"; do
  cargo build --release --locked --target "$t" --bins
  elf="target/$t/release/panic_free"
  symbols=$("$nm" -C "$elf")
  grep -q 'control_step' <<<"$symbols" || fail "$t: control_step is not in $elf"
  if grep -E 'rust_begin_unwind|core::panicking' <<<"$symbols"; then
    fail "$t: the control loop can panic: $elf links the panic machinery (above)"
  fi
  timeout 600 cargo run --release --locked -q --target "$t" --bin panic_free ||
    fail "$t: panic_free did not reach the goal"

  for bin in target/"$t"/release/{fuzzydrive-firmware,cost,panic_free,footprint}; do
    if "$nm" -C "$bin" | grep -E '__rust_alloc|__rg_alloc|__rust_no_alloc'; then
      fail "$bin links an allocator"
    fi
  done
  # A controller whose shapes are all piecewise linear links no math library, whatever its
  # math backend (footprint_pwl uses the default, libm).
  if "$nm" -C "target/$t/release/footprint_pwl" | grep -iE 'libm|expf|powf'; then
    fail "$t: footprint_pwl links the math library (above) though every shape is piecewise linear"
  fi
  # The same with AGILE's controllers (last: it replaces the default panic_free binary).
  cargo build --release --locked -q --target "$t" --bin panic_free --features agile
  if "$nm" -C "$elf" | grep -E 'rust_begin_unwind|core::panicking'; then
    fail "$t: AGILE's control loop can panic: $elf links the panic machinery (above)"
  fi
  # And the fuzzy tracker's control step (the feature track; it replaces the binary again).
  cargo build --release --locked -q --target "$t" --bin panic_free --features track
  symbols=$("$nm" -C "$elf")
  grep -q 'track_step' <<<"$symbols" || fail "$t: track_step is not in $elf"
  if grep -E 'rust_begin_unwind|core::panicking' <<<"$symbols"; then
    fail "$t: the tracking loop can panic: $elf links the panic machinery (above)"
  fi
  timeout 600 cargo run --release --locked -q --target "$t" --bin panic_free --features track ||
    fail "$t: panic_free --features track did not track the figure-eight"
  # The control step with everything in Q16: no panic, and no floating point at all (no
  # soft-float routine on the M0, no FPU instruction on the M4F).
  cargo build --release --locked -q --target "$t" --bin panic_free --features fixed
  symbols=$("$nm" -C "$elf")
  grep -q 'control_step' <<<"$symbols" || fail "$t: control_step is not in $elf (fixed)"
  if grep -E 'rust_begin_unwind|core::panicking' <<<"$symbols"; then
    fail "$t: the all-Q16 control loop can panic: $elf links the panic machinery (above)"
  fi
  if grep -E '__aeabi_[fd]|__(add|sub|mul|div|eq|ne|lt|le|gt|ge)[sd]f[23]|__unord[sd]f2|__float|__fix|__extend|__trunc' <<<"$symbols"; then
    fail "$t: the all-Q16 build links a floating-point routine (above)"
  fi
  vfp=$("$objdump" -d --no-show-raw-insn "$elf" | grep -cE $'\tv(add|sub|mul|div|cvt|cmp|sqrt|abs|neg|fma|fms|mla|mls|ldr|str|ldm|stm|push|pop|mov|mrs|msr)' || true)
  [ "$vfp" -eq 0 ] || fail "$t: the all-Q16 build has $vfp FPU instructions"
  timeout 600 cargo run --release --locked -q --target "$t" --bin panic_free --features fixed ||
    fail "$t: panic_free --features fixed did not reach the goal"
  echo "  $t: panic_free (the paper's controllers, AGILE's and the fuzzy tracker's, and the all-Q16 loop) links control_step and track_step and no panic handler, no core::panicking; the all-Q16 loop no floating point; no allocator in any binary; no math library for a piecewise-linear controller"
done

echo "==> host against device"
cd "$root"
cargo build --release --locked --example device_trajectory -q
host=target/release/examples/device_trajectory
"$host" --controller q16 >"$out/host-q16.log"
"$host" --controller f32 >"$out/host-f32.log"
"$host" --controller agile-q16 >"$out/host-agile-q16.log"
"$host" --controller agile-f32 >"$out/host-agile-f32.log"
"$host" --controller track-q16 >"$out/host-track-q16.log"
"$host" --controller track-f32 >"$out/host-track-f32.log"
"$host" --controller fixed >"$out/host-fixed.log"
status=0
for pair in m0-q16:q16 m4f-q16:q16 m4f-f32:f32 m0-f32:f32 m0-agile-q16:agile-q16 m4f-agile-f32:agile-f32 m0-track-q16:track-q16 m4f-track-f32:track-f32 m0-fixed:fixed m4f-fixed:fixed; do
  log=${pair%%:*}
  "$host" --controller "${pair##*:}" --compare "$out/$log.log" || status=1
done
if [ "$status" -ne 0 ]; then
  fail "a device trajectory differs from the host's (diff -u $out/host-q16.log $out/m0-q16.log)"
fi
# arrival TIME_S FINAL_M LOG...: every trace's summary reports the goal reached at TIME_S (the
# trace's shortest round-trip text) and a final distance of FINAL_M (4 decimals), as the
# READMEs quote them.
arrival() {
  local want_t=$1 want_d=$2 log summary arrival final
  shift 2
  for log in "$@"; do
    summary=$(grep '^summary' "$out/$log.log") || fail "$log: no summary line"
    # (A Q16 value prints as `Q16(x)`.)
    arrival=$(sed -n 's/.* time_to_goal_s=\(Q16(\)\{0,1\}\([^ )]*\).*/\2/p' <<<"$summary")
    final=$(sed -n 's/.* final_error_m=\(Q16(\)\{0,1\}\([^ )]*\).*/\2/p' <<<"$summary")
    [ "$arrival" = "$want_t" ] || fail "$log: goal reached at ${arrival:-?} s, the READMEs say $want_t s"
    [ "$(printf '%.4f' "$final")" = "$want_d" ] ||
      fail "$log: final distance ${final:-?} m, the READMEs say $want_d m"
  done
  echo "  $*: goal reached at $want_t s, $want_d m from it"
}
# The paper's controller in all four pairings and on the host ("0.050 m" in the root README);
# AGILE's (examples/firmware/README.md), host and device, f32 and Q16.
arrival 36.46 0.0497 host-q16 host-f32 m0-q16 m4f-q16 m4f-f32 m0-f32
arrival 25.73 0.0261 host-agile-q16 host-agile-f32 m0-agile-q16 m4f-agile-f32
# Everything in Q16.16 (examples/firmware/README.md).
arrival 35.62042236328125 0.0429 host-fixed m0-fixed m4f-fixed
# tracking STEADY_MM LOG...: every trace's summary reports a steady RMS error of STEADY_MM
# (2 decimals, in mm), as the READMEs quote it.
tracking() {
  local want=$1 log summary steady
  shift
  for log in "$@"; do
    summary=$(grep '^summary' "$out/$log.log") || fail "$log: no summary line"
    steady=$(sed -n 's/.* rms_error_steady_m=\([^ ]*\).*/\1/p' <<<"$summary")
    [ "$(awk -v x="$steady" 'BEGIN { printf "%.2f", x * 1000 }')" = "$want" ] ||
      fail "$log: steady RMS error ${steady:-?} m, the READMEs say $want mm"
  done
  echo "  $*: figure-eight tracked with a steady RMS error of $want mm"
}
tracking 6.89 host-track-q16 host-track-f32 m0-track-q16 m4f-track-f32
echo "firmware.sh: all checks passed"
