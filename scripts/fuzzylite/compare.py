"""The comparison of scripts/fuzzylite_conformance.sh: python3 compare.py DIR FL_EVAL FUZZYDRIVE WORK."""
import collections, math, os, re, subprocess, sys

root, fl_eval, ours, work = sys.argv[1:5]
ROWS, TOL = 101, 1e-4
# The .fis files whose MATLAB outputs tests/matlab_conformance.rs checks (../shared).
MATLAB = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "conformance", "matlab")
MATLAB_CHECKED = set(os.listdir(MATLAB)) if os.path.isdir(MATLAB) else set()


def run(args, stdin=None, env=None):
    return subprocess.run(
        args, input=stdin, capture_output=True, text=True, env=dict(os.environ, **(env or {}))
    )


def rows_for(ranges):
    """ROWS input rows spread over the input ranges (an R2-like sequence, bounds included)."""
    alphas = [math.fmod(math.sqrt(p), 1.0) for p in (2, 3, 5, 7, 11, 13, 17, 19, 23, 29)]
    out = []
    for i in range(ROWS):
        row = []
        for j, (lo, hi) in enumerate(ranges):
            u = 0.0 if i == 0 else 1.0 if i == 1 else math.fmod(0.5 + i * alphas[j % 10], 1.0)
            row.append(lo + u * (hi - lo))
        out.append(row)
    return out


def values(text):
    return [[float(x) for x in line.split()] for line in text.strip().splitlines()]


def our_eval(path, stdin):
    r = run([ours, "eval", path, "--points", "65535"], stdin)
    if r.returncode != 0 and "Sugeno" in r.stderr:
        r = run([ours, "eval", path], stdin)
    return r


def tsukamoto_fixed(path):
    """The outputs of a Tsukamoto system that use SShape, ZShape or Concave terms, whose
    inverses fuzzylite 6.0 gets wrong (fuzzylite 7 corrected them; fuzzydrive inverts exactly)."""
    text = open(path, encoding="utf-8", errors="replace").read()
    if path.endswith(".fcl"):
        blocks = re.split(r"^\s*DEFUZZIFY\b", text, flags=re.M)[1:]
        shape = r"TERM\s*\S+\s*:=\s*(SShape|ZShape|Concave)\b"
        return {i for i, b in enumerate(blocks) if re.search(r"METHOD\s*:\s*COGS\b", b) and re.search(shape, b)}
    if path.endswith(".fll"):
        blocks = re.split(r"^OutputVariable:", text.split("RuleBlock")[0], flags=re.M)[1:]
        shape = r"term:\s*\S+\s+(SShape|ZShape|Concave)\b"
        return {i for i, b in enumerate(blocks) if "WeightedAverage" in b and re.search(shape, b)}
    if not re.search(r"Type\s*=\s*'(sugeno|tsukamoto)'", text):
        return set()
    blocks = re.split(r"^\[Output\d+\]", text.split("[Rules]")[0], flags=re.M)[1:]
    return {i for i, b in enumerate(blocks) if re.search(r"'(smf|zmf|concavemf)'", b)}


def mom_outputs(path):
    """The outputs defuzzified by the mean of maximum. Where the maximum is reached on two
    separate stretches, fuzzylite 6.0 takes the middle of the first; MATLAB (and fuzzylite 7,
    `MeanOfMaximum.cpp`) the mean of every maximal sample, as fuzzydrive does."""
    text = open(path, encoding="utf-8", errors="replace").read()
    if path.endswith(".fcl"):
        blocks = re.split(r"^\s*DEFUZZIFY\b", text, flags=re.M)[1:]
        return {i for i, b in enumerate(blocks) if re.search(r"METHOD\s*:\s*MM\b", b)}
    if path.endswith(".fll"):
        blocks = re.split(r"^OutputVariable:", text.split("RuleBlock")[0], flags=re.M)[1:]
        return {i for i, b in enumerate(blocks) if re.search(r"defuzzifier:\s*MeanOfMaximum", b)}
    if not re.search(r"DefuzzMethod\s*=\s*'mom'", text):
        return set()
    return set(range(len(re.findall(r"^\[Output\d+\]", text, flags=re.M))))


def centroid_variant(path, work):
    """The file with its mean-of-maximum defuzzifiers replaced by centroids, written in WORK:
    where fuzzylite 6.0's mean of maximum differs, this checks everything else (the rules, the
    terms, the aggregation) row by row."""
    text = open(path, encoding="utf-8", errors="replace").read()
    if path.endswith(".fcl"):
        text = re.sub(r"METHOD\s*:\s*MM\b", "METHOD : COG", text)
    elif path.endswith(".fll"):
        text = re.sub(r"defuzzifier:\s*MeanOfMaximum", "defuzzifier: Centroid", text)
    else:
        text = re.sub(r"DefuzzMethod\s*=\s*'mom'", "DefuzzMethod='centroid'", text)
    out = os.path.join(work, "centroid." + re.sub(r"[^A-Za-z0-9.]", "_", os.path.relpath(path, root)))
    with open(out, "w", encoding="utf-8") as f:
        f.write(text)
    return out


def hybrid_weighted(path):
    """A `Type='hybrid'` .fis file's outputs with crisp terms (constant, linear): fuzzydrive
    takes their weighted average, as fuzzylite does for the same system in FLL; fuzzylite's .fis
    importer gives every output the system's DefuzzMethod, so it takes the centroid of their
    constants, a set of height w over the whole range: the range's midpoint."""
    if not path.endswith(".fis"):
        return set()
    text = open(path, encoding="utf-8", errors="replace").read()
    if not re.search(r"Type\s*=\s*'hybrid'", text):
        return set()
    blocks = re.split(r"^\[Output\d+\]", text.split("[Rules]")[0], flags=re.M)[1:]
    return {i for i, b in enumerate(blocks) if re.search(r"'(constant|linear)'", b)}


counts = collections.Counter()
reasons = collections.Counter()
worst = []
files = sorted(
    os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs if f.endswith((".fis", ".fll", ".fcl"))
)
for path in files:
    ext = path[-3:]
    rel = os.path.relpath(path, root)
    counts[ext, "files"] += 1
    r = run([fl_eval, path, "ranges"])
    if r.returncode != 0:
        counts[ext, "fuzzylite cannot load"] += 1
        print(f"fuzzylite cannot load: {rel}")
        continue
    counts[ext, "fuzzylite loads"] += 1
    check = run([ours, "check", path])
    if check.returncode != 0:
        lines = [l for l in check.stderr.strip().splitlines() if ": warning: " not in l]
        reason = re.sub(r"^fuzzydrive: [^:]+:[0-9]+: ", "", (lines or ["?"])[0])
        reasons[ext, reason] += 1
        print(f"not read: {rel}: {reason}")
        continue
    counts[ext, "read"] += 1
    spec = [l.split() for l in r.stdout.splitlines()]
    ins = [(float(a), float(b)) for k, a, b in spec if k == "in"]
    outs = [(float(a), float(b)) for k, a, b in spec if k == "out"]
    stdin = "".join(" ".join(repr(x) for x in row) + "\n" for row in rows_for(ins))
    theirs = values(run([fl_eval, path, "100000"], stdin).stdout)
    mine_r = our_eval(path, stdin)
    if mine_r.returncode != 0:
        print(f"eval fails: {rel}: {mine_r.stderr.strip()}")
        counts[ext, "eval fails"] += 1
        continue
    mine = values(mine_r.stdout)

    def error(theirs, skip=()):
        return error_of(theirs, mine, skip)

    def error_of(theirs, mine, skip=()):
        err, skipped = 0.0, 0
        for t_row, m_row in zip(theirs, mine):
            for o, ((lo, hi), t, m) in enumerate(zip(outs, t_row, m_row)):
                if o in skip:
                    continue
                if math.isnan(t):
                    skipped += 1
                    continue
                err = max(err, abs(t - m) / ((hi - lo) or 1.0))
        return err, skipped

    err, skipped = error(theirs)
    worst.append((err, rel, skipped))
    # The same MATLAB example (also under original/): its MATLAB outputs are checked.
    tail = "__".join(rel.split("/")[-2:])
    matlab = ext == "fis" and any(n.endswith(tail) for n in MATLAB_CHECKED)
    if err <= TOL:
        counts[ext, "agree"] += 1
    elif error(values(run([fl_eval, path, "100000"], stdin, {"FL_MACHEPS": "1e-300"}).stdout))[0] <= TOL:
        # fuzzylite does not fire a rule whose activation is below its tolerance, 1e-6.
        counts[ext, "threshold"] += 1
        print(f"differs by fuzzylite's 1e-6 firing threshold only: {rel}: {err:.2e} of the range")
    elif matlab:
        counts[ext, "differs (follows MATLAB)"] += 1
        print(f"differs, follows MATLAB (checked against MATLAB's outputs): {rel}: {err:.2e}")
    elif (fixed := tsukamoto_fixed(path)) and error(theirs, fixed)[0] <= TOL:
        # The other outputs agree; these invert exactly (tests/tsukamoto.rs), as fuzzylite 7.
        counts[ext, "tsukamoto 7"] += 1
        print(
            f"differs on outputs {sorted(fixed)} only, Tsukamoto inverses of SShape, ZShape, "
            f"Concave (fuzzylite 6.0's are not inverses; this follows fuzzylite 7): {rel}: {err:.2e}"
        )
    elif (
        (mom := mom_outputs(path))
        and error(theirs, mom)[0] <= TOL
        and (variant := centroid_variant(path, work))
        and (mine_c := our_eval(variant, stdin)).returncode == 0
        and error_of(values(run([fl_eval, variant, "100000"], stdin).stdout), values(mine_c.stdout))[0] <= TOL
    ):
        # (Checked: with centroids in place of the means of maximum, both agree.)
        counts[ext, "mom"] += 1
        print(
            f"differs on outputs {sorted(mom)} only, mean of maximum on separate maximal "
            f"stretches (fuzzylite 6.0: the middle of the first; MATLAB, fuzzylite 7 and "
            f"fuzzydrive: the mean of all; with centroids instead, both agree): {rel}: {err:.2e}"
        )
    elif (
        (weighted := hybrid_weighted(path))
        and error(theirs, weighted)[0] <= TOL
        and all(
            math.isnan(row[o]) or abs(row[o] - (outs[o][0] + outs[o][1]) / 2) <= 1e-9 * (outs[o][1] - outs[o][0] or 1)
            for row in theirs
            for o in weighted
        )
    ):
        counts[ext, "hybrid fis"] += 1
        print(
            f"differs on outputs {sorted(weighted)} only, a hybrid .fis file's Takagi-Sugeno outputs "
            f"(fuzzylite's .fis importer defuzzifies them by the centroid, always the range's midpoint; "
            f"fuzzydrive by the weighted average, as fuzzylite does in FLL): {rel}: {err:.2e}"
        )
    else:
        counts[ext, "disagree"] += 1
        print(f"disagree: {rel}: max error {err:.2e} of the range ({skipped} NaN outputs skipped)")
    # Round trips: FLL -> FLL (twice the same text), .fis -> FLL -> .fis, FCL -> FLL -> FLL;
    # each result in the file's own format (FCL: in FLL, whose semantics FCL has) evaluates as
    # the file. (A .fis file's FLL need not: FLL fires rules as fuzzylite does, only from
    # strength 1e-6 up, .fis as MATLAB does.)
    base = os.path.join(work, re.sub(r"[^A-Za-z0-9.]", "_", rel))
    steps = [(path, base + ".1.fll"), (base + ".1.fll", base + ".2.fll")]
    if ext == "fis":
        steps.append((base + ".2.fll", base + ".3.fis"))
    ok = True
    for src, dst in steps:
        c = run([ours, "convert", src, dst])
        if c.returncode != 0:
            print(f"convert fails: {rel}: {c.stderr.strip()}")
            ok = False
            break
        same = dst.endswith("." + ext) or (ext == "fcl" and dst.endswith(".fll"))
        if same and our_eval(dst, stdin).stdout != mine_r.stdout:
            print(f"round trip changes the outputs: {rel} -> {os.path.basename(dst)}")
            ok = False
    if ok and open(base + ".1.fll").read() != open(base + ".2.fll").read():
        print(f"FLL text not a fixed point: {rel}")
        ok = False
    counts[ext, "round trip"] += ok

# Every conjunction and disjunction fuzzydrive has, on a small engine of this script's own
# (the examples use few of them): FLL text, both engines, the same 11 inputs.
NORMS = """Engine: norms
InputVariable: x
  range: 0 1
  term: lo Ramp 1 0
  term: hi Ramp 0 1
InputVariable: y
  range: 0 1
  term: lo Triangle 0 0 1
  term: hi Gaussian 1 0.4
OutputVariable: z
  range: 0 1
  aggregation: {agg}
  defuzzifier: Centroid 200
  default: nan
  term: a Triangle 0 0.25 0.5
  term: b Triangle 0.3 0.6 0.9
  term: c Ramp 0.6 1
RuleBlock:
  conjunction: {con}
  disjunction: {dis}
  implication: {imp}
  rule: if x is lo and y is lo then z is a
  rule: if x is hi or y is hi then z is c
  rule: if x is not lo and y is hi then z is b with 0.7
  rule: if x is lo or y is not hi then z is b with 0.4
"""
# (NORMS=0: only the files.)
if os.environ.get("NORMS", "1") != "0":
    T_NORMS = "Minimum AlgebraicProduct EinsteinProduct HamacherProduct BoundedDifference DrasticProduct NilpotentMinimum".split()
    S_NORMS = "Maximum AlgebraicSum BoundedSum EinsteinSum HamacherSum DrasticSum NilpotentMaximum NormalizedSum".split()
    rows = "".join(f"{i / 10} {(i * 7) % 11 / 10}\n" for i in range(11))
    norm_worst, norm_bad, norm_n = 0.0, [], 0
    os.makedirs(os.path.join(work, "norms"), exist_ok=True)
    # Every conjunction with every disjunction (two implication/aggregation pairs), then every
    # implication with every aggregation (fuzzylite's UnboundedSum is MATLAB's `sum`).
    combos = [
        (con, dis, imp, agg)
        for con in T_NORMS
        for dis in S_NORMS
        for imp, agg in (("Minimum", "Maximum"), ("AlgebraicProduct", "AlgebraicSum"))
    ] + [
        ("AlgebraicProduct", "AlgebraicSum", imp, agg)
        for imp in T_NORMS
        for agg in S_NORMS + ["UnboundedSum"]
    ]
    for con, dis, imp, agg in combos:
        path = os.path.join(work, "norms", f"{con}_{dis}_{imp}_{agg}.fll")
        with open(path, "w") as f:
            f.write(NORMS.format(con=con, dis=dis, imp=imp, agg=agg))
        theirs = values(run([fl_eval, path, "100000"], rows).stdout)
        r = our_eval(path, rows)
        norm_n += 1
        if r.returncode != 0:
            norm_bad.append(f"{con}/{dis}/{imp}/{agg}: {r.stderr.strip()}")
            continue
        e = max(abs(t - m) for tr, mr in zip(theirs, values(r.stdout)) for t, m in zip(tr, mr) if not math.isnan(t))
        norm_worst = max(norm_worst, e)
        if e > TOL:
            norm_bad.append(f"{con}/{dis}/{imp}/{agg}: {e:.2e}")
    for b in norm_bad:
        print(f"norms disagree: {b}")
    counts["norms", "disagree"] = len(norm_bad)

    print()
    print(
        f"norms: {len(T_NORMS)} conjunctions x {len(S_NORMS)} disjunctions x 2 implication/aggregation "
        f"pairs + {len(T_NORMS)} implications x {len(S_NORMS) + 1} aggregations = {norm_n} engines; "
        f"{norm_n - len(norm_bad)} agree with fuzzylite (largest difference "
        f"{norm_worst:.1e} of the range)"
    )
for ext in ("fis", "fll", "fcl"):
    c = {k[1]: v for k, v in counts.items() if k[0] == ext}
    print(
        f".{ext}: {c.get('files', 0)} files, fuzzylite loads {c.get('fuzzylite loads', 0)}, "
        f"fuzzydrive reads {c.get('read', 0)}; of those, outputs agree to {TOL:g} of the range "
        f"on {c.get('agree', 0)}, differ only by fuzzylite's 1e-6 firing threshold on "
        f"{c.get('threshold', 0)}, follow MATLAB where fuzzylite differs on "
        f"{c.get('differs (follows MATLAB)', 0)}, follow fuzzylite 7's Tsukamoto inverses on "
        f"{c.get('tsukamoto 7', 0)}, follow MATLAB's and fuzzylite 7's mean of maximum on "
        f"{c.get('mom', 0)}, weigh a hybrid .fis file's Takagi-Sugeno outputs on "
        f"{c.get('hybrid fis', 0)}, disagree on {c.get('disagree', 0)}; "
        f"round trips exact on {c.get('round trip', 0)}"
    )
    for (e, reason), n in sorted(reasons.items(), key=lambda kv: -kv[1]):
        if e == ext:
            print(f"  {n:3d} not read: {reason}")
worst.sort(reverse=True)
print("largest differences (fraction of the output range):")
for err, rel, skipped in worst[:8]:
    print(f"  {err:.2e}  {rel}" + (f"  ({skipped} NaN outputs skipped)" if skipped else ""))
bad = sum(v for k, v in counts.items() if k[1] in ("disagree", "eval fails"))
sys.exit(1 if bad else 0)
