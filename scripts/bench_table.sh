#!/usr/bin/env bash
# Regenerates the README's inference-time table: runs the criterion benchmark of the paper's
# controller and prints the median of each case as a Markdown table, with date and machine.
# Usage: bash scripts/bench_table.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --bench inference --locked -- --noplot >/dev/null 2>&1 || cargo bench --bench inference --locked -- --noplot
python3 - <<'PY'
import json, os, platform, datetime, subprocess
root = "target/criterion/paper_controller"
rows = [("exact_f64", "exact centroid", "f64"), ("exact_f32", "exact centroid", "f32"),
        ("centroid101_f64", "101-point centroid (MATLAB)", "f64"),
        ("centroid101_f32", "101-point centroid (MATLAB)", "f32")]
cpu = "unknown CPU"
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip(); break
except OSError:
    pass
rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
print(f"Measured {datetime.date.today()} on {cpu} ({os.cpu_count()} cores), {rustc}:\n")
print("| defuzzifier | type | median per inference (both wheels) | 95% CI |")
print("|---|---|---|---|")
for name, label, ty in rows:
    est = json.load(open(f"{root}/{name}/new/estimates.json"))["median"]
    lo, hi = est["confidence_interval"]["lower_bound"], est["confidence_interval"]["upper_bound"]
    fmt = lambda ns: f"{ns:.0f} ns" if ns < 1000 else f"{ns/1000:.2f} µs"
    print(f"| {label} | {ty} | {fmt(est['point_estimate'])} | {fmt(lo)} – {fmt(hi)} |")
PY
