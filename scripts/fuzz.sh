#!/usr/bin/env bash
# A fuzzing campaign over every target in fuzz/ (libFuzzer through cargo-fuzz, on the nightly
# toolchain), then a table of executions and time per target.
#
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      # default: 600 s, every target
#   FUZZ_CMIN=1 bash scripts/fuzz.sh 600                       # then minimise each corpus
#
# Each target starts from its committed corpus (fuzz/corpus/TARGET, what libFuzzer found) and
# its hand-written seeds (fuzz/seeds/TARGET; eval_fis and cli_eval also read the readers'), and
# adds what it finds to its corpus. A crash stops the script with
# libFuzzer's report and leaves the input in fuzz/artifacts/TARGET. Installs cargo-fuzz if it
# is missing. Without a nightly toolchain it replays the corpus and seeds on stable instead
# (`cd fuzz && cargo test --release --no-default-features`, which is what CI runs).
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(parse_fis parse_fll parse_fcl eval_fis q16 cli_eval closed_loop tune_data)
if ! cargo +nightly --version >/dev/null 2>&1; then
  echo "no nightly toolchain (cargo-fuzz needs one): replaying the corpus and seeds on stable instead"
  exec cargo test --release --locked --no-default-features
fi
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --locked --quiet
# FUZZ_BUILD: extra build flags (CI's smoke run uses --dev: quicker to build, slower to run).
read -r -a build <<<"${FUZZ_BUILD:-}"
cargo +nightly fuzz build ${build[@]+"${build[@]}"} >/dev/null 2>&1 || cargo +nightly fuzz build ${build[@]+"${build[@]}"}
summary=()
total=0
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  # Read-only seeds: this repository's own (fuzz/seeds). Not ../shared's conformance files:
  # what libFuzzer derives from them would land in the committed corpus.
  extra=("seeds/$t")
  case $t in
    eval_fis | cli_eval) extra+=(seeds/parse_fis seeds/parse_fll seeds/parse_fcl corpus/parse_fis corpus/parse_fll) ;;
  esac
  dirs=()
  for d in "${extra[@]}"; do if [ -d "$d" ]; then dirs+=("$d"); fi; done
  log=$(mktemp)
  trap 'rm -f "$log"' EXIT
  if ! cargo +nightly fuzz run ${build[@]+"${build[@]}"} "$t" "corpus/$t" ${dirs[@]+"${dirs[@]}"} -- \
      -max_total_time="$secs" -print_final_stats=1 >"$log" 2>&1; then
    tail -40 "$log"
    echo "CRASH in $t (input in fuzz/artifacts/$t)"
    exit 1
  fi
  runs=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  took=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\2/p' "$log" | tail -1)
  cov=$(sed -n 's/^stat::.*//; s/.*cov: \([0-9]*\).*/\1/p' "$log" | tail -1)
  rm -f "$log"
  runs=${runs:-0}
  total=$((total + runs))
  summary+=("$(printf '%-10s %12s runs in %5s s, %6s edges' "$t" "$runs" "$took" "$cov")")
  # As it goes, so that a crash in a later target does not lose the figures of the earlier.
  echo "${summary[-1]}"
  if [ "${FUZZ_CMIN:-0}" = 1 ]; then
    cargo +nightly fuzz cmin ${build[@]+"${build[@]}"} "$t" "corpus/$t" >/dev/null 2>&1
  fi
done
echo "total: $total executions, no crash:"
printf '%s\n' "${summary[@]}"
