#!/usr/bin/env bash
# fuzzydrive against fuzzylite 6.0 on fuzzylite's own examples: which files each loads, whether
# `fuzzydrive eval` gives fuzzylite's outputs, and whether conversions round-trip.
#
#   bash scripts/fuzzylite_conformance.sh [DIR]
#
# DIR defaults to /usr/share/doc/fuzzylite/examples, which Debian's `fuzzylite` package
# installs (29 .fis, 31 .fll, 18 .fcl); the full set (72 .fis, 73 .fll, 39 .fcl) is the `examples/` folder of
# https://github.com/fuzzylite/fuzzylite. The files are GPL-licensed and stay outside this
# repository. The script installs `libfuzzylite-dev` and `fuzzylite` with apt-get if they are
# missing (needs root), and skips with a message if it cannot.
#
# For each .fis, .fll and .fcl file fuzzylite loads (and for this repository's own systems with
# fuzzylite's activation methods, scripts/fuzzylite/activation/*.fll):
# * `fuzzydrive check` must read it, or the reason is listed (by count);
# * outputs on 101 inputs spread over the input ranges (an R2 sequence), fuzzylite's integral
#   defuzzifiers at 100,000 samples and ours at 65,535 (the most a `u16` holds), must agree to
#   1e-4 of each output's range. Rows where fuzzylite gives NaN (no rule fired and
#   `default: nan`) are skipped: this library gives the documented no-fire value there;
# * FLL -> FLL, .fis -> FLL -> .fis and FCL -> FLL must evaluate bit for bit as the file does, and the
#   FLL text written twice must be the same.
# Where MATLAB and fuzzylite differ on a .fis file, .fis follows MATLAB: those files are listed
# as "differs", not failures (see the README's table). A file whose differences are fuzzylite
# 6.0's mean of maximum only must also agree when both tools read it with centroids in place of
# its means of maximum.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-/usr/share/doc/fuzzylite/examples}
if ! pkg-config --exists fuzzylite 2>/dev/null || [ ! -d /usr/share/doc/fuzzylite/examples ]; then
  if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
      libfuzzylite-dev fuzzylite g++ pkg-config >/dev/null; } 2>/dev/null; then
    echo "SKIPPED: fuzzylite 6.0 (libfuzzylite-dev) is not installed and apt-get cannot install it"
    exit 0
  fi
fi
[ -d "$dir" ] || { echo "SKIPPED: no directory $dir"; exit 0; }
work=target/fuzzylite
mkdir -p "$work"
g++ -O2 -std=c++11 scripts/fuzzylite/fl_eval.cpp -o "$work/fl_eval" $(pkg-config --cflags --libs fuzzylite)
cargo build --release --locked -q -p fuzzydrive-cli
python3 scripts/fuzzylite/compare.py "$dir" "$work/fl_eval" target/release/fuzzydrive "$work"
# fuzzylite's activation methods, on this repository's own systems (no example uses one).
echo "activation methods (scripts/fuzzylite/activation):"
NORMS=0 python3 scripts/fuzzylite/compare.py scripts/fuzzylite/activation "$work/fl_eval" target/release/fuzzydrive "$work" |
  grep -v '^\.f[ic][sl]: 0 files'
