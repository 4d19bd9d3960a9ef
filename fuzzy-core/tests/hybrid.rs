//! Hybrid systems (feature `hybrid`): Mamdani and Takagi-Sugeno outputs in one system, as
//! fuzzylite's `hybrid/tipper` has them. Each output and each rule's strength is what the
//! system of its kind alone gives; FLL and `.fis` read and write them; the errors.
#![cfg(feature = "hybrid")]
#![expect(clippy::float_cmp, reason = "the same engine gives the same bits")]

use fuzzy_core::fis::{Fis, FisEngine, FisErrorKind, Format};
use fuzzy_core::{Engine, NoFire, Status};

type F = Fis<f64, 2, 3, 3, 8>;

/// A tip from service and food: `mTip` by Mamdani inference, `tsTip` by Takagi-Sugeno, each in
/// a rule block of its own (their implications differ: the Takagi-Sugeno block has none), and
/// a second Mamdani output `mood` whose rules come after the Takagi-Sugeno block (one of them
/// concludes both Mamdani outputs).
const HYBRID: &str = "Engine: tips
InputVariable: service
  range: 0 10
  term: poor Trapezoid 0 0 2.5 5
  term: good Triangle 2.5 5 7.5
  term: excellent Trapezoid 5 7.5 10 10
InputVariable: food
  range: 0 10
  term: rancid Trapezoid 0 0 2.5 7.5
  term: delicious Trapezoid 2.5 7.5 10 10
OutputVariable: mTip
  range: 0 30
  aggregation: Maximum
  defuzzifier: Centroid 300
  default: nan
  term: cheap Triangle 0 5 10
  term: average Triangle 10 15 20
  term: generous Triangle 20 25 30
OutputVariable: tsTip
  range: 0 30
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0
  lock-previous: true
  term: cheap Constant 5
  term: average Linear 1 0.5 5
  term: generous Constant 25
OutputVariable: mood
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 300
  default: nan
  term: sad Triangle 0 0 1
  term: happy Triangle 0 1 1
RuleBlock: mamdani
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: Minimum
  rule: if service is poor or food is rancid then mTip is cheap
  rule: if service is good then mTip is average
  rule: if service is excellent or food is delicious then mTip is generous with 0.5
RuleBlock: takagiSugeno
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: none
  rule: if service is poor or food is rancid then tsTip is cheap
  rule: if service is good then tsTip is average
  rule: if service is excellent and food is delicious then tsTip is generous with 0.5
RuleBlock: mood
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: Minimum
  rule: if food is rancid then mood is sad
  rule: if food is delicious then mood is happy and mTip is generous with 0.25
";

/// The system with only the outputs of one kind (`keep`) and their rules: fuzzylite's
/// Mamdani or Takagi-Sugeno engine of the same parts.
fn part(keep: &[&str]) -> String {
    let mut out = String::new();
    let mut skip = false;
    for line in HYBRID.lines() {
        let t = line.trim();
        if let Some(name) = t.strip_prefix("OutputVariable: ") {
            skip = !keep.contains(&name);
        } else if t.starts_with("RuleBlock") {
            skip = false;
        }
        let rule_of_other =
            t.starts_with("rule:") && !keep.iter().any(|k| t.contains(&format!("then {k} is")));
        if !skip && !rule_of_other {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// `f`'s text in `format`.
fn text_as<const NO: usize, const NR: usize>(f: &Fis<f64, 2, NO, 3, NR>, format: Format) -> String {
    let mut text = String::new();
    f.write_as(format, &mut text).unwrap();
    text
}

fn grid() -> Vec<[f64; 2]> {
    let mut v = Vec::new();
    for i in 0..=10 {
        for j in 0..=10 {
            v.push([f64::from(i), f64::from(j) * 0.97]);
        }
    }
    v
}

#[test]
fn each_output_is_its_kinds_engines() {
    let h = F::parse_fll(HYBRID).unwrap();
    let FisEngine::Hybrid(hy) = &h.engine else {
        panic!("not hybrid: {h:?}")
    };
    assert_eq!(hy.weighted(), &[false, true, false]);
    assert_eq!(h.n_outputs(), 3);
    assert_eq!(h.n_rules(), 8);
    let m = F::parse_fll(&part(&["mTip", "mood"])).unwrap();
    let s = Fis::<f64, 2, 1, 3, 3>::parse_fll(&part(&["tsTip"])).unwrap();
    assert!(m.is_mamdani() && !s.is_mamdani());
    let mut state = h.state();
    for x in grid() {
        let (ih, im, is) = (h.infer(&x), m.infer(&x), s.infer(&x));
        assert_eq!(
            ih.outputs,
            [im.outputs[0], is.outputs[0], im.outputs[1]],
            "at {x:?}"
        );
        assert_eq!(
            ih.status,
            [im.status[0], is.status[0], im.status[1]],
            "at {x:?}"
        );
        // Rules in the file's order: three Mamdani, three Takagi-Sugeno, two Mamdani.
        let want = [
            im.strengths[0],
            im.strengths[1],
            im.strengths[2],
            is.strengths[0],
            is.strengths[1],
            is.strengths[2],
            im.strengths[3],
            im.strengths[4],
        ];
        assert_eq!(ih.strengths, want, "at {x:?}");
        assert_eq!(h.eval(&x), ih.outputs);
        assert_eq!(h.step(&mut state, &x).outputs, ih.outputs);
    }
}

/// `lock-previous` on the Takagi-Sugeno output: where no rule fires for it (never, in this
/// system's ranges, so outside them), it keeps its last value, while the Mamdani outputs keep
/// theirs (the engines hold their states apart).
#[test]
fn a_held_output_keeps_its_value() {
    let h =
        F::parse_fll(&HYBRID.replace("range: 0 10", "range: 0 10\n  lock-range: false")).unwrap();
    let mut state = h.state();
    let before = h.step(&mut state, &[4.0, 6.0]);
    assert_eq!(before.status, [Status::Fired; 3]);
    // Beyond every term: nothing fires.
    let after = h.step(&mut state, &[f64::NAN, f64::NAN]);
    assert_eq!(after.status, [Status::NoRuleFired; 3]);
    assert_eq!(after.outputs[1], before.outputs[1], "tsTip held");
    assert_eq!(after.outputs[0], 15.0, "mTip: the midpoint (default nan)");
    assert_eq!(after.outputs[2], 0.5, "mood: the midpoint");
    let FisEngine::Hybrid(hy) = &h.engine else {
        panic!()
    };
    assert_eq!(hy.sugeno().no_fire()[1], NoFire::Hold);
}

#[test]
fn fll_and_fis_round_trips() {
    let h = F::parse_fll(HYBRID).unwrap();
    // FLL: the same engine, and the same text again; one block per run of one kind.
    let text = h.fll().to_string();
    assert_eq!(text.matches("RuleBlock:").count(), 3, "{text}");
    assert!(text.contains("implication: none"), "{text}");
    let back = F::parse_fll(&text).unwrap();
    assert_eq!(back, h, "{text}");
    assert_eq!(back.fll().to_string(), text);
    // `.fis`: fuzzylite's `Type='hybrid'`, read back as the same system with MATLAB's
    // semantics (no firing floor, 101 points: compare with the FLL system made so).
    let fis = text_as(&h, Format::Fis);
    assert!(fis.contains("Type='hybrid'"), "{fis}");
    let from_fis = F::parse(&fis).unwrap_or_else(|e| panic!("{e}\n{fis}"));
    assert_eq!(text_as(&from_fis, Format::Fis), fis);
    let same = h
        .with_firing_floor(None)
        .unwrap()
        .with_defuzz(fuzzy_core::Defuzz::MATLAB)
        .unwrap();
    for x in grid() {
        let (a, b) = (from_fis.eval(&x), same.eval(&x));
        // (`.fis` has no no-fire values: only where every output fired.)
        if same.infer(&x).status == [Status::Fired; 3] {
            assert_eq!(a, b, "at {x:?}");
        }
    }
    // The exact centroid for the Mamdani outputs.
    let exact = h.with_defuzz(fuzzy_core::Defuzz::ExactCentroid).unwrap();
    let (a, b) = (exact.eval(&[4.0, 6.0]), h.eval(&[4.0, 6.0]));
    assert!((a[0] - b[0]).abs() < 1e-3 && a[1] == b[1], "{a:?} {b:?}");
}

#[test]
fn what_a_hybrid_system_cannot_be() {
    // A rule concluding outputs of both kinds, on its line.
    let both = HYBRID.replace(
        "then tsTip is cheap\n",
        "then tsTip is cheap and mTip is cheap\n",
    );
    let e = F::parse_fll(&both).unwrap_err();
    assert_eq!(e.line, 46, "{e}");
    assert!(
        matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("Mamdani and Takagi-Sugeno")),
        "{e}"
    );
    // The Mamdani blocks must agree on their implication.
    let other = HYBRID.replacen(
        "  implication: Minimum\n  rule: if food",
        "  implication: AlgebraicProduct\n  rule: if food",
        1,
    );
    let e = F::parse_fll(&other).unwrap_err();
    assert!(
        matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("operators")),
        "{e}"
    );
    // `.fis`: an output with shape and crisp terms.
    let fis = text_as(&F::parse_fll(HYBRID).unwrap(), Format::Fis);
    let mixed = fis.replacen("'constant',[25]", "'trimf',[20 25 30]", 1);
    let e = F::parse(&mixed).unwrap_err();
    assert!(
        matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("shape and crisp")),
        "{e}"
    );
}

/// A Takagi-Sugeno output of an empty range (`[c c]`, whose one use is its no-fire value c)
/// in a hybrid system: its placeholder in the Mamdani engine still checks, the exact centroid
/// included.
#[test]
fn an_empty_weighted_range() {
    let text = HYBRID.replacen(
        "  range: 0 30\n  aggregation: none",
        "  range: 7 7\n  aggregation: none",
        1,
    );
    let h = F::parse_fll(&text).unwrap();
    assert_eq!(h.output(1).unwrap().1, (7.0, 7.0));
    let exact = h.with_defuzz(fuzzy_core::Defuzz::ExactCentroid).unwrap();
    assert_eq!(exact.eval(&[4.0, 6.0])[1], h.eval(&[4.0, 6.0])[1]);
    // A range that does not start at 0: the placeholder's triangle is inside it.
    let text = HYBRID.replacen(
        "  range: 0 30\n  aggregation: none",
        "  range: 2 30\n  aggregation: none",
        1,
    );
    F::parse_fll(&text).unwrap();
}

/// Rules a hybrid system cannot hold, from `.fis` (the FLL reader refuses them first) and
/// through links: each on its line.
#[test]
fn rules_of_both_kinds_are_refused() {
    let fis = text_as(&F::parse_fll(HYBRID).unwrap(), Format::Fis);
    // Rule 4 (tsTip is cheap) concluding mTip too.
    let (head, rules) = fis.split_once("[Rules]\n").unwrap();
    let mut lines: Vec<String> = rules.lines().map(str::to_owned).collect();
    lines[3] = lines[3].replacen(", 0 1 0", ", 1 1 0", 1);
    let both = format!("{head}[Rules]\n{}\n", lines.join("\n"));
    let e = F::parse(&both).unwrap_err();
    let rule_line = both.lines().position(|l| l == lines[3]).unwrap() + 1;
    assert_eq!(e.line, rule_line, "{e}\n{both}");
    assert!(
        matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("both") || w.contains("Mamdani and Takagi-Sugeno")),
        "{e}"
    );
    // A Takagi-Sugeno rule conditioned on a Mamdani output's term (feature `chained`).
    #[cfg(feature = "chained")]
    {
        let linked = HYBRID.replacen(
            "rule: if service is good then tsTip is average",
            "rule: if mTip is average then tsTip is average",
            1,
        );
        let e = F::parse_fll(&linked).unwrap_err();
        assert!(
            matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("link")),
            "{e}"
        );
    }
}

/// `FisHybrid::try_new` takes two engines that fit and refuses each way they do not.
#[test]
fn try_new_checks_the_two_engines_fit() {
    use fuzzy_core::fis::{FisHybrid, HybridError};
    let parts = |text: &str| {
        let FisEngine::Hybrid(h) = F::parse_fll(text).unwrap().engine else {
            panic!()
        };
        h
    };
    let h = parts(HYBRID);
    let (m, s, w, rules) = (*h.mamdani(), *h.sugeno(), *h.weighted(), h.rules());
    assert_eq!(FisHybrid::try_new(m, s, w, rules), Ok(h));
    // The other engine from a system that differs in one way.
    let other = |text: String| *parts(&text).sugeno();
    for (what, text) in [
        (
            "an input range",
            HYBRID.replacen("range: 0 10", "range: 0 11", 1),
        ),
        (
            "the AND",
            HYBRID.replace("conjunction: AlgebraicProduct", "conjunction: Minimum"),
        ),
        (
            "the OR",
            HYBRID.replace("disjunction: AlgebraicSum", "disjunction: Maximum"),
        ),
        ("an output's name", HYBRID.replace("mood", "humour")),
        (
            "clamped inputs",
            HYBRID.replace("  range: 0 10\n", "  range: 0 10\n  lock-range: true\n"),
        ),
    ] {
        assert_eq!(
            FisHybrid::try_new(m, other(text), w, rules),
            Err(HybridError::Mismatch),
            "{what}"
        );
    }
    let unfloored = F::parse_fll(HYBRID)
        .unwrap()
        .with_firing_floor(None)
        .unwrap();
    let FisEngine::Hybrid(u) = unfloored.engine else {
        panic!()
    };
    assert_eq!(
        FisHybrid::try_new(m, *u.sugeno(), w, rules),
        Err(HybridError::Mismatch),
        "the firing floor"
    );
    // Rules: one left out, one changed, a rule of the other kind, one the engines lack.
    assert_eq!(
        FisHybrid::try_new(m, s, w, &rules[..7]),
        Err(HybridError::Mismatch)
    );
    let mut changed = rules.to_vec();
    changed[4] = changed[4].with_weight(0.25);
    assert_eq!(
        FisHybrid::try_new(m, s, w, &changed),
        Err(HybridError::Rule { index: 4 })
    );
    let flipped = [w[0], !w[1], w[2]];
    assert_eq!(
        FisHybrid::try_new(m, s, flipped, rules),
        Err(HybridError::Rule { index: 3 })
    );
    // (Seven rules, then one the Mamdani engine holds differently: index 7.)
    let extra: Vec<_> = rules[..7].iter().chain(&rules[..1]).copied().collect();
    assert_eq!(
        FisHybrid::try_new(m, s, w, &extra),
        Err(HybridError::Rule { index: 7 })
    );
    // More rules than the capacity.
    let many: Vec<_> = rules.iter().chain(&rules[..1]).copied().collect();
    assert_eq!(
        FisHybrid::try_new(m, s, w, &many),
        Err(HybridError::Mismatch)
    );
}

/// fuzzylite's own exports: a `Type='hybrid'` file whose first output is weighted says
/// `DefuzzMethod='wtaver'` (its Mamdani outputs take MATLAB's centroid); one of a single kind of
/// output is a system of that kind; a kind no rule concludes is refused on its output's line.
#[test]
fn hybrid_fis_as_fuzzylite_exports_it() {
    let fis = text_as(&F::parse_fll(HYBRID).unwrap(), Format::Fis);
    let wtaver = fis.replace("DefuzzMethod='centroid'", "DefuzzMethod='wtaver'");
    let (a, b) = (F::parse(&fis).unwrap(), F::parse(&wtaver).unwrap());
    assert_eq!(a, b);
    // Only the Takagi-Sugeno output and its rules: a Sugeno system.
    let sugeno = Fis::<f64, 2, 1, 3, 3>::parse_fll(&part(&["tsTip"])).unwrap();
    let one_kind = text_as(&sugeno, Format::Fis)
        .replace("Type='sugeno'", "Type='hybrid'")
        .replace("'wtaver'", "'centroid'");
    let back =
        Fis::<f64, 2, 1, 3, 3>::parse(&one_kind).unwrap_or_else(|e| panic!("{e}\n{one_kind}"));
    assert!(matches!(back.engine, FisEngine::Sugeno(_)), "{back:?}");
    // `mood`'s rules gone: the Mamdani kind keeps `mTip`'s; `tsTip`'s gone: refused.
    let no_ts: String = HYBRID
        .lines()
        .filter(|l| !l.contains("then tsTip"))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = F::parse_fll(&no_ts).unwrap_err();
    let ts_line = HYBRID
        .lines()
        .position(|l| l == "OutputVariable: tsTip")
        .unwrap()
        + 1;
    assert_eq!(e.line, ts_line, "{e}");
}

/// `implication:` anywhere in a block counts (after its rules too), and a Mamdani block's
/// must agree with the others'.
#[test]
fn a_blocks_implication_after_its_rules() {
    let moved = HYBRID.replacen(
        "  implication: Minimum\n  rule: if food is rancid then mood is sad\n",
        "  rule: if food is rancid then mood is sad\n  implication: AlgebraicProduct\n",
        1,
    );
    assert_ne!(moved, HYBRID);
    let e = F::parse_fll(&moved).unwrap_err();
    assert!(
        matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("operators")),
        "{e}"
    );
    let same = moved.replace("implication: AlgebraicProduct", "implication: Minimum");
    assert_eq!(F::parse_fll(&same).unwrap(), F::parse_fll(HYBRID).unwrap());
}

/// A link to a Takagi-Sugeno output with an aggregation: fuzzylite combines its activations by
/// it, a Sugeno engine here by their sum: refused, on the rule's line (feature `chained`).
#[cfg(feature = "chained")]
#[test]
fn a_link_to_an_aggregated_weighted_output() {
    let rule = "  rule: if service is good then tsTip is average\n";
    let linked = format!("{rule}  rule: if tsTip is cheap then tsTip is average\n");
    let none = HYBRID.replacen(rule, &linked, 1);
    let line = none
        .lines()
        .position(|l| l.contains("if tsTip is cheap"))
        .unwrap()
        + 1;
    Fis::<f64, 2, 3, 3, 9>::parse_fll(&none).unwrap_or_else(|e| panic!("{e}"));
    let max = none.replacen("aggregation: none", "aggregation: Maximum", 1);
    let e = Fis::<f64, 2, 3, 3, 9>::parse_fll(&max).unwrap_err();
    assert_eq!(e.line, line, "{e}");
    assert!(
        matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("aggregation")),
        "{e}"
    );
}
