#!/usr/bin/env bash
# Mutation testing (issue 19, part 2) with cargo-mutants: each mutant (an operator swapped, a
# function body replaced by a default, a condition negated, ...) is built and the package's own
# tests (unit, integration and doc tests) run against it; a mutant they do not notice is
# "missed". Long: about 10 s per mutant on 2 cores; not in CI.
#
#   bash scripts/mutants.sh                         # diffdrive: kinematics, limits, motor, goal, encoder
#   bash scripts/mutants.sh fuzzy-core fuzzy-core/src/fixed/arith.rs
#   JOBS=2 bash scripts/mutants.sh ...              # parallel builds (default 1)
#   ITERATE=1 bash scripts/mutants.sh               # only what the last run missed
#   FEATURES=fixed TESTS=--lib bash scripts/mutants.sh fuzzy-core fuzzy-core/src/fixed/arith.rs
#                                                   # a feature's module, the unit tests only
#   TESTS="--test faults -- --skip slow" ...          # after `--`: the test harness's arguments
#   RE='mf.rs:(2[0-9][0-9]):' bash scripts/mutants.sh ... # only mutants whose name matches
#
# Prints caught / missed / unviable / timeout and the missed mutants; the full report is in
# target/mutants/PACKAGE/mutants.out (OUT_SUFFIX=-NAME keeps runs apart).
set -euo pipefail
cd "$(dirname "$0")/.."
pkg=${1:-diffdrive}
shift || true
files=("$@")
if [ ${#files[@]} -eq 0 ] && [ "$pkg" = diffdrive ]; then
  files=(diffdrive/src/kinematics.rs diffdrive/src/limits.rs diffdrive/src/motor.rs
    diffdrive/src/goal.rs diffdrive/src/encoder.rs)
fi
command -v cargo-mutants >/dev/null 2>&1 || cargo install cargo-mutants --locked --quiet
args=()
for f in "${files[@]}"; do args+=(--file "$f"); done
[ -n "${FEATURES:-}" ] && args+=(--features "$FEATURES")
[ -n "${RE:-}" ] && args+=(--re "$RE")
tests=()
[ -n "${TESTS:-}" ] && read -r -a tests <<<"$TESTS"
# The targets in TESTS (up to a `--`, after which come the test harness's arguments) are
# also what each mutant's build step builds: without them it would build every test,
# example and bench of the package (for `fuzzydrive`, most of the time of a mutant).
targets=() harness=()
for i in "${!tests[@]}"; do
  if [ "${tests[i]}" = -- ]; then
    harness=("${tests[@]:i}")
    break
  fi
  targets+=(--cargo-arg="${tests[i]}")
done
out="target/mutants/$pkg${OUT_SUFFIX:-}"
mkdir -p "$out"
start=$SECONDS
# cargo-mutants exits 2 when some mutant is missed and 3 when some timed out: results, not
# failures here.
# Test helpers (`tests::…`) are not mutated. ITERATE=1 retests only what the last run in
# the same output folder did not catch (after sharpening tests).
extra=()
[ "${ITERATE:-0}" = 1 ] && extra+=(--iterate)
status=0
cargo mutants -p "$pkg" ${args[@]+"${args[@]}"} --jobs "${JOBS:-1}" \
  --no-shuffle --exclude-re 'tests::' ${extra[@]+"${extra[@]}"} --output "$out" \
  ${targets[@]+"${targets[@]}"} ${harness[@]+-- "${harness[@]}"} >"$out/log.txt" 2>&1 || status=$?
case $status in
  0 | 2 | 3) ;;
  *)
    tail -20 "$out/log.txt"
    exit 1
    ;;
esac
m="$out/mutants.out"
count() { [ -f "$m/$1.txt" ] && wc -l <"$m/$1.txt" || echo 0; }
caught=$(count caught) missed=$(count missed) unviable=$(count unviable) timeout=$(count timeout)
viable=$((caught + missed + timeout))
echo "$pkg ${files[*]:-(all files)}: $caught caught, $missed missed, $timeout timeout, $unviable unviable; $((viable > 0 ? (caught + timeout) * 1000 / viable : 0))‰ of viable mutants caught (a timeout counts as caught); $((SECONDS - start)) s"
if [ "$missed" -gt 0 ]; then
  echo "missed:"
  sed 's/^/  /' "$m/missed.txt"
fi
