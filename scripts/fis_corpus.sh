#!/usr/bin/env bash
# How much of a corpus of `.fis` files `fuzzydrive check` reads, and why the rest fails.
#
#   bash scripts/fis_corpus.sh DIR          # every *.fis under DIR
#
# The README's figure is for fuzzylite's own examples folder (72 .fis files written by MATLAB,
# Octave's fuzzy-logic-toolkit and fuzzylite): `git clone https://github.com/fuzzylite/fuzzylite`
# and pass its `examples/`. The corpus is not in this repository (GPL-licensed files) and CI has
# no network, so CI does not run this; the parser tests carry a hand-written case of each
# construct the corpus showed.
set -euo pipefail
dir=${1:?usage: scripts/fis_corpus.sh DIR}
cd "$(dirname "$0")/.."
cargo build --release --locked -q -p fuzzydrive-cli
bin=target/release/fuzzydrive
total=0 ok=0 warned=0
failures=$(mktemp)
trap 'rm -f "$failures"' EXIT
while IFS= read -r -d '' f; do
  total=$((total + 1))
  if err=$("$bin" check "$f" 2>&1 >/dev/null); then
    ok=$((ok + 1))
    if grep -q 'warning:' <<<"$err"; then
      warned=$((warned + 1))
      echo "warning: $err"
    fi
  else
    # "fuzzydrive: FILE:LINE: message" -> "message"
    echo "$err" | head -n 1 | sed -E 's/^fuzzydrive: [^:]+:[0-9]+: //' >>"$failures"
    echo "fails: ${f#"$dir"/}: $(head -n 1 <<<"$err" | sed -E 's/^fuzzydrive: [^:]+://')"
  fi
done < <(find "$dir" -name '*.fis' -print0 | sort -z)
echo
echo "failures by reason:"
sort "$failures" | uniq -c | sort -rn
echo
echo "fis_corpus.sh: $ok of $total .fis files read ($warned with a warning)"
