#!/usr/bin/env bash
# Peer comparison, in one run on one machine, interleaved: fuzzylite 6.0 (Debian's
# libfuzzylite-dev) at centroid resolutions 101 and 1000 and our engines (benches/runtime.rs:
# the `const`-style engine and the run-time `Fis` that `fuzzydrive` builds from a file) take
# turns, ROUNDS times, on the same models and the same inputs; each ratio is the median of the
# per-round ratios. Models: the controller of conformance/exact/seed.fis (as our writer writes
# it) and full rule grids of 9 to 625 rules. scikit-fuzzy (if it installs from PyPI) runs once
# on the seed controller. Prints two Markdown tables.
# With NO_ASLR=1 every timed process (fuzzylite's and ours alike) runs with address-space
# randomisation off (`setarch -R`): here the same binary's speed depends on where the loader
# puts things, by up to 2x between processes (README, "Performance"); without randomisation
# every process gets the same layout.
# Usage: [NO_ASLR=1] bash benches/peers/run.sh [ROUNDS]   (default 5; needs root for apt-get)
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds="${1:-5}"
shared="../shared/conformance/exact"
[ -f "$shared/seed.fis" ] || { echo "SKIPPED: $shared is absent"; exit 0; }
work="target/peers"
rm -rf "$work"
mkdir -p "$work"

if ! pkg-config --exists fuzzylite 2>/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libfuzzylite-dev g++ pkg-config >/dev/null
fi
g++ -O2 -std=c++11 benches/peers/fuzzylite_bench.cpp -o "$work/fuzzylite_bench" $(pkg-config --cflags --libs fuzzylite)

echo "building our side..." >&2
cargo bench --locked --bench runtime -- --write-models "$work/models" >/dev/null 2>"$work/build.log" \
  || { cat "$work/build.log"; exit 1; }
models="seed grid_9 grid_49 grid_125 grid_343 grid_625"
layout=()
if [ "${NO_ASLR:-0}" = 1 ]; then
  command -v setarch >/dev/null || { echo "NO_ASLR=1 needs setarch (util-linux)"; exit 1; }
  layout=(setarch -R)
fi

for r in $(seq "$rounds"); do
  echo "round $r of $rounds..." >&2
  for m in $models; do
    grid=()
    [ "$m" = seed ] && grid=(--grid "$shared/reference_grid.csv")
    "${layout[@]}" "$work/fuzzylite_bench" "${grid[@]}" "$work/models/$m.fis" "$work/models/$m.inputs" 101 1000 \
      | sed "s/^/$r /" >> "$work/fuzzylite.txt"
  done
  "${layout[@]}" cargo bench --locked --bench runtime -- --rounds 3 --json 2>"$work/bench.log" \
    | sed "s/^/$r /" >> "$work/ours.txt" || { cat "$work/bench.log"; exit 1; }
done

if python3 -c "import skfuzzy, numpy, scipy, networkx, packaging" 2>/dev/null \
   || python3 -m pip install -q scikit-fuzzy numpy scipy networkx packaging >/dev/null 2>&1; then
  echo "running scikit-fuzzy (about a minute)..." >&2
  python3 benches/peers/skfuzzy_bench.py "$shared/reference_grid.csv" "$work/models/seed.inputs" 101 1001 \
    > "$work/skfuzzy.txt" || true
else
  echo "scikit-fuzzy did not install; left out" >&2
  : > "$work/skfuzzy.txt"
fi

# Our error against the grid, from the conformance test (exact centroid, f64).
err=$(cargo test --release --locked --test exact_reference exact_centroid_f64 -- --nocapture 2>/dev/null \
      | sed -n 's/.*max abs error \([^ ]*\) .*/\1/p' | head -1)

python3 - "$work" "${err:-nan}" "${NO_ASLR:-0}" <<'PY'
import collections, datetime, json, os, statistics, subprocess, sys
work, our_err, no_aslr = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
fl = collections.defaultdict(dict)       # (model, res) -> {round: ns}
fl_err = {}
for line in open(f"{work}/fuzzylite.txt"):
    r, _, model, res, ns, err = line.split()
    fl[(model, int(res))][int(r)] = float(ns)
    fl_err[(model, int(res))] = float(err)
ours = collections.defaultdict(dict)     # (model, engine, defuzz) -> {round: ns}
rules = {}
for line in open(f"{work}/ours.txt"):
    r, j = line.split(" ", 1)
    j = json.loads(j)
    ours[(j["model"], j["engine"], j["defuzz"])][int(r)] = j["ns"]
    rules[j["model"]] = j["rules"]

def med(d):
    return statistics.median(d.values())

def ratio(num, den):
    """Median over the rounds of num/den (both measured in the same round)."""
    rs = [num[r] / den[r] for r in num if r in den]
    return statistics.median(rs) if rs else float("nan")

cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
n_rounds = len({r for d in fl.values() for r in d})
print(f"Measured {datetime.date.today()} on {cpu} ({os.cpu_count()} cores), {rustc}, same inputs for all, "
      f"{n_rounds} interleaved rounds" + (", address-space randomisation off" if no_aslr else "") + ":\n")
print("| engine | defuzzifier | ns per inference (both outputs) | fuzzylite at 101 samples / ours | at 1000 / ours | max abs error vs exact grid |")
print("|---|---|---|---|---|---|")
labels = {"typed": "fuzzydrive, `const` item (f64)", "standard": "fuzzydrive, `.fis` read at run time (f64)"}
for engine in ("typed", "standard"):
    for defuzz, label in (("exact", "exact centroid"), ("101", "centroid, 101 points"), ("1000", "centroid, 1000 points")):
        o = ours[("seed", engine, defuzz)]
        err = our_err if defuzz == "exact" else "—"
        print(f"| {labels[engine]} | {label} | {med(o):,.0f} | {ratio(fl[('seed', 101)], o):,.1f}× | "
              f"{ratio(fl[('seed', 1000)], o):,.0f}× | {err} |")
for res in (101, 1000):
    print(f"| fuzzylite 6.0 | centroid, {res} samples | {med(fl[('seed', res)]):,.0f} | | | {fl_err[('seed', res)]:.1e} |")
for line in open(f"{work}/skfuzzy.txt"):
    _, res, ns, err = line.split()
    print(f"| scikit-fuzzy | centroid, {res} samples | {float(ns):,.0f} | | | {float(err):.1e} |")

print("\nBy size (full rule grids; ours with the exact centroid, the typed engine held in a variable, "
      "the run-time engine in the tool's standard tier up to 256 rules, in its large tier beyond):\n")
print("| rules | fuzzylite, 101 samples | fuzzylite, 1000 | ours, typed | ours, run time | typed vs fuzzylite 101 / 1000 | run time vs fuzzylite 101 / 1000 |")
print("|---|---|---|---|---|---|---|")
for model in ("grid_9", "grid_49", "grid_125", "grid_343", "grid_625"):
    t = ours[(model, "typed", "exact")]
    rt = ours[(model, "standard", "exact")] or ours[(model, "large", "exact")]
    f1, f2 = fl[(model, 101)], fl[(model, 1000)]
    print(f"| {rules[model]} | {med(f1):,.0f} ns | {med(f2):,.0f} ns | {med(t):,.0f} ns | {med(rt):,.0f} ns | "
          f"{ratio(f1, t):,.0f}× / {ratio(f2, t):,.0f}× | {ratio(f1, rt):,.0f}× / {ratio(f2, rt):,.0f}× |")
PY
