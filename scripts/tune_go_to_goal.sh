#!/usr/bin/env bash
# The closed-loop tuning runs of the README ("Tuning: closed loop"), into docs/figures/tuning/:
# the paper's controller (all sets), AGILE from its hand design (input sets: the shipped
# AGILE; also all sets, strong partitions, and CMA-ES), and the classical laws' gains; each
# DE (unless named), 2000 evaluations, seed 1, on the default battery, then judged on the
# evaluation battery at 1 x and 3 x noise. About 40 minutes on 2 cores. `bash
# scripts/tune_go_to_goal.sh [OUT]`.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/figures/tuning}
mkdir -p "$out"
cargo build --release --locked -p fuzzydrive-tune --example tune_go_to_goal -q
run=target/release/examples/tune_go_to_goal
hand=docs/figures/tuning/agile_start.fis
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$run" --controller paper --out "$out" >/dev/null
"$run" --controller agile --start "$hand" --free angle_error,distance --out "$out" >/dev/null
"$run" --controller agile --start "$hand" --out "$tmp/all" >/dev/null
cp "$tmp/all/agile.json" "$out/agile-all-sets.json"
"$run" --controller agile --start "$hand" --free angle_error,distance \
  --partition angle_error,distance --out "$tmp/partition" >/dev/null
cp "$tmp/partition/agile.json" "$out/agile-partition.json"
"$run" --controller agile --start "$hand" --free angle_error,distance --optimizer cmaes \
  --out "$tmp/cmaes" >/dev/null
cp "$tmp/cmaes/agile.json" "$out/agile-cmaes.json"
"$run" --controller move-to-point --out "$out" >/dev/null
"$run" --controller move-to-pose --out "$out" >/dev/null
echo "tune_go_to_goal.sh: wrote $out"
