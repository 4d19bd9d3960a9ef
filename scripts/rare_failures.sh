#!/usr/bin/env bash
# Rare failures: many seeds of the paper's case B per controller and noise level, each run
# judged as the Monte Carlo example judges it (within 0.1 m of the goal, staying there at rest
# for 1 s, within 120 s), with the failure count and a 95 % upper confidence bound on the
# failure rate (Clopper-Pearson; with no failure, 1 − 0.05^(1/n) ≈ 3/n).
#
#   bash scripts/rare_failures.sh [RUNS] [CONTROLLER...]    # default: 100000 runs; fuzzy point pose agile
#   NOISE="1 3" bash scripts/rare_failures.sh 100000 fuzzy
#
# Failed seeds are listed (the first 20 per case): each is a regression test to write.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-100000}
shift || true
controllers=("$@")
[ ${#controllers[@]} -gt 0 ] || controllers=(fuzzy point pose agile)
read -r -a noise <<<"${NOISE:-1 3}"
cargo build --release --locked -q --example monte_carlo
out=target/rare_failures
mkdir -p "$out"
printf '| controller | noise | runs | failures | of which navigator faults | 95 %% upper bound on the failure rate | failed seeds (first 20) | wall s |\n|---|---|---|---|---|---|---|---|\n'
for c in "${controllers[@]}"; do
  for k in "${noise[@]}"; do
    json=$(target/release/examples/monte_carlo --runs "$runs" --controller "$c" \
      --noise-scale "$k" --out "$out/$c-$k" | tail -1)
    python3 - "$json" <<'PY'
import json, sys
from math import exp, lgamma, log
r = json.loads(sys.argv[1])
n, fails = r["runs"], r["runs"] - r["reached"]
# Clopper-Pearson upper bound: the p with P(X <= fails | n, p) = 0.05 (bisection), the
# binomial terms in logarithms so that large n and counts do not overflow.
def cdf(p):
    if fails == n:
        return 1.0
    ln = lambda i: lgamma(n + 1) - lgamma(i + 1) - lgamma(n - i + 1) + i * log(p) + (n - i) * log(1 - p)
    return sum(exp(ln(i)) for i in range(fails + 1))
lo, hi = max(fails / n, 1e-300), 1.0 - 1e-16
for _ in range(100):
    mid = (lo + hi) / 2
    lo, hi = (mid, hi) if cdf(mid) > 0.05 else (lo, mid)
print(f"| {r['controller']} | {r['noise_scale']}× | {n} | {fails} | {r['faults']} | {hi:.2e} | {r['failed_seeds'] or '—'} | {r['wall_time_s']:.0f} |")
PY
  done
done
