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
/// a second Mamdani output `mood` whose rules come after the Takagi-Sugeno block.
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
  rule: if food is delicious then mood is happy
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
    let mut fis = String::new();
    h.write_as(Format::Fis, &mut fis).unwrap();
    assert!(fis.contains("Type='hybrid'"), "{fis}");
    let from_fis = F::parse(&fis).unwrap_or_else(|e| panic!("{e}\n{fis}"));
    let mut again = String::new();
    from_fis.write_as(Format::Fis, &mut again).unwrap();
    assert_eq!(again, fis);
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
    let mut fis = String::new();
    F::parse_fll(HYBRID)
        .unwrap()
        .write_as(Format::Fis, &mut fis)
        .unwrap();
    let mixed = fis.replacen("'constant',[25]", "'trimf',[20 25 30]", 1);
    let e = F::parse(&mixed).unwrap_err();
    assert!(
        matches!(e.kind, FisErrorKind::Unsupported(w) if w.contains("shape and crisp")),
        "{e}"
    );
}
