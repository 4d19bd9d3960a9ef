#!/usr/bin/env bash
# Peer comparison, in one run on one machine: fuzzylite 6.0 (Debian's libfuzzylite-dev) at
# centroid resolutions 101 and 1000, scikit-fuzzy (if it installs) at 101 and 1001 points, and
# our criterion benchmark of the same controller (conformance/exact/seed.fis) over the same
# 1024 fixed inputs. Prints a Markdown table: ns per inference, ratio to ours, and max error
# against the exact reference grid. Usage: bash benches/peers/run.sh  (needs root for apt-get)
set -euo pipefail
cd "$(dirname "$0")/../.."
shared="../shared/conformance/exact"
[ -f "$shared/seed.fis" ] || { echo "SKIPPED: $shared is absent"; exit 0; }
work="target/peers"
mkdir -p "$work"

if ! pkg-config --exists fuzzylite 2>/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libfuzzylite-dev g++ pkg-config >/dev/null
fi
g++ -O2 -std=c++11 benches/peers/fuzzylite_bench.cpp -o "$work/fuzzylite_bench" $(pkg-config --cflags --libs fuzzylite)

echo "running fuzzylite..." >&2
"$work/fuzzylite_bench" "$shared/seed.fis" "$shared/reference_grid.csv" 101 1000 > "$work/results.txt"

if python3 -c "import skfuzzy, numpy, scipy, networkx, packaging" 2>/dev/null \
   || python3 -m pip install -q scikit-fuzzy numpy scipy networkx packaging >/dev/null 2>&1; then
  echo "running scikit-fuzzy (about a minute)..." >&2
  python3 benches/peers/skfuzzy_bench.py "$shared/reference_grid.csv" 101 1001 >> "$work/results.txt" || true
else
  echo "scikit-fuzzy did not install; left out" >&2
fi

echo "running fuzzydrive (criterion)..." >&2
cargo bench --bench peers --locked -- --noplot >/dev/null
# Our error against the grid, from the conformance test (exact centroid, f64).
err=$(cargo test --release --locked --test exact_reference exact_centroid_f64 -- --nocapture 2>/dev/null \
      | sed -n 's/.*max abs error \([^ ]*\) .*/\1/p' | head -1)

python3 - "$work/results.txt" "${err:-nan}" <<'PY'
import datetime, json, os, subprocess, sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
ours = json.load(open("target/criterion/seed_controller/exact/new/estimates.json"))["median"]["point_estimate"]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
print(f"Measured {datetime.date.today()} on {cpu} ({os.cpu_count()} cores), {rustc}, same inputs for all:\n")
print("| engine | defuzzifier | ns per inference (both outputs) | ours is faster by | max abs error vs exact grid |")
print("|---|---|---|---|---|")
print(f"| fuzzydrive (f64) | exact centroid | {ours:.0f} | — | {sys.argv[2]} |")
for name, res, ns, err in rows:
    ns = float(ns)
    label = {"fuzzylite": "fuzzylite 6.0", "skfuzzy": "scikit-fuzzy"}.get(name, name)
    print(f"| {label} | centroid, {res} samples | {ns:,.0f} | {ns / ours:,.0f}× | {float(err):.1e} |")
PY
