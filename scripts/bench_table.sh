#!/usr/bin/env bash
# Regenerates the README's performance table: runs the criterion benchmarks `inference` and
# `closed_loop` and prints the median of each case as a Markdown table, with date and machine.
# Usage: bash scripts/bench_table.sh
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p target
cargo bench --locked --bench inference --bench closed_loop -- --noplot > target/bench_table.log 2>&1 \
  || { cat target/bench_table.log; exit 1; }
python3 - <<'PY'
import json, os, platform, datetime, subprocess
rows = [
    ("paper_controller/exact_f64", "paper controller, exact centroid, f64"),
    ("paper_controller/exact_f32", "paper controller, exact centroid, f32"),
    ("paper_controller/centroid101_f64", "paper controller, 101-point centroid (MATLAB), f64"),
    ("paper_controller/centroid101_f32", "paper controller, 101-point centroid (MATLAB), f32"),
    ("paper_controller/exact_q16", "paper controller, exact centroid, Q16.16 fixed point"),
    ("paper_controller/centroid101_q16", "paper controller, 101-point centroid, Q16.16 fixed point"),
    ("fuzzification_f64", "fuzzification of both inputs alone, f64"),
    ("sugeno_f64", "zero-order Sugeno with the paper's rules, f64"),
    ("size/exact_3_terms_9_rules", "exact centroid, 3 terms per input, 9 rules"),
    ("size/exact_5_terms_25_rules", "exact centroid, 5 terms per input, 25 rules"),
    ("size/exact_7_terms_49_rules", "exact centroid, 7 terms per input, 49 rules"),
    ("size/exact_9_terms_81_rules", "exact centroid, 9 terms per input, 81 rules"),
    ("closed_loop/step_f64", "one closed-loop control step (controller + 10 plant steps + noise), f64"),
]
cpu = "unknown CPU"
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip(); break
except OSError:
    pass
rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
print(f"Measured {datetime.date.today()} on {cpu} ({os.cpu_count()} cores), {rustc}:\n")
print("| benchmark | median | 95% CI |")
print("|---|---|---|")
fmt = lambda ns: f"{ns:.0f} ns" if ns < 1000 else (f"{ns/1000:.2f} µs" if ns < 1e6 else f"{ns/1e6:.2f} ms")
for name, label in rows:
    path = f"target/criterion/{name}/new/estimates.json"
    if not os.path.exists(path):
        continue
    est = json.load(open(path))["median"]
    lo, hi = est["confidence_interval"]["lower_bound"], est["confidence_interval"]["upper_bound"]
    print(f"| {label} | {fmt(est['point_estimate'])} | {fmt(lo)} – {fmt(hi)} |")
for line in open("target/bench_table.log"):
    if line.startswith("closed_loop/realtime_factor:"):
        print("\n" + line.split(":", 1)[1].strip().capitalize() + ".")
PY
