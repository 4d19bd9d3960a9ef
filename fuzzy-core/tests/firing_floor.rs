//! The firing floor: a rule fires only above it (fuzzylite's rule activation, which FLL
//! follows), in every engine path: Mamdani with max aggregation (strengths per term), with sum
//! aggregation (a set per rule), Sugeno, and `Q16` after quantizing.
#![expect(clippy::float_cmp, reason = "the same rules give the same bits")]

use fuzzy_core::ErrorKind;
use fuzzy_core::fis::{FUZZYLITE_FIRING_FLOOR, Fis, FisEngine};

type F = Fis<f64, 1, 1, 4, 4>;

/// Input `x` in [0, 1] with `a` (μ = x) and `b` (μ = 1 − x); output `y` in [0, 1]. Rule 1
/// `a → hi` has weight `w`, rule 2 `b → lo` weight 1.
fn model(kind: &str, agg: &str, w: &str) -> String {
    let (outs, defuzz) = if kind == "mamdani" {
        (
            "MF1='lo':'trimf',[0 0.25 0.5]\nMF2='hi':'trimf',[0.5 0.75 1]",
            "centroid",
        )
    } else {
        ("MF1='lo':'constant',[0]\nMF2='hi':'constant',[1]", "wtaver")
    };
    format!(
        "[System]\nName='f'\nType='{kind}'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n\
         AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='{agg}'\n\
         DefuzzMethod='{defuzz}'\n\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\n\
         MF1='a':'trimf',[0 1 2]\nMF2='b':'trimf',[-1 0 1]\n\n[Output1]\nName='y'\n\
         Range=[0 1]\nNumMFs=2\n{outs}\n\n[Rules]\n1, 2 ({w}) : 1\n2, 1 (1) : 1\n"
    )
}

#[test]
fn a_rule_at_or_below_the_floor_does_not_fire() {
    for (kind, agg) in [("mamdani", "max"), ("mamdani", "sum"), ("sugeno", "max")] {
        let weak = F::parse(&model(kind, agg, "0.000002")).unwrap();
        let off = F::parse(&model(kind, agg, "0")).unwrap();
        let floored = weak
            .with_firing_floor(Some(FUZZYLITE_FIRING_FLOOR))
            .unwrap();
        // At x = 0.4 rule 1's strength is 0.8·10⁻⁶: it fires without the floor only.
        let x = [0.4];
        assert_ne!(weak.eval(&x), off.eval(&x), "{kind} {agg}");
        assert_eq!(floored.eval(&x), off.eval(&x), "{kind} {agg}");
        // At x = 0.5 it is 10⁻⁶ exactly and fires, as in fuzzylite (`isGt(1e-6, 0)`).
        let x = [0.5];
        assert_ne!(floored.eval(&x), off.eval(&x), "{kind} {agg}");
        assert_eq!(floored.eval(&x), weak.eval(&x), "{kind} {agg}");
        // No rule above the floor: no rule fired.
        let both_weak =
            F::parse(&model(kind, agg, "0.000002").replace("2, 1 (1)", "2, 1 (0.0000001)"))
                .unwrap()
                .with_firing_floor(Some(0.5))
                .unwrap();
        let r = both_weak.infer(&[0.5]);
        assert!(
            r.status
                .iter()
                .all(|s| *s == fuzzy_core::Status::NoRuleFired),
            "{kind} {agg}: {r:?}"
        );
    }
}

#[test]
fn the_floor_is_checked_and_kept() {
    let f = F::parse(&model("mamdani", "max", "1")).unwrap();
    for bad in [-0.1, 1.5, f64::NAN, f64::INFINITY] {
        let e = f.with_firing_floor(Some(bad)).unwrap_err();
        assert_eq!(e.kind, ErrorKind::FloorOutOfRange, "{bad}");
    }
    let FisEngine::Mamdani(m) = f.with_firing_floor(Some(0.25)).unwrap().engine else {
        panic!("Mamdani")
    };
    assert_eq!(m.firing_floor(), Some(0.25));
    let m = m.try_with_firing_floor(0.5).unwrap();
    assert_eq!(m.firing_floor(), Some(0.5));
    assert!(m.try_with_firing_floor(2.0).is_err());
    #[cfg(feature = "fixed")]
    {
        use fuzzy_core::{DefaultMath, Mamdani, Q16};
        let q = Mamdani::<Q16, 1, 1, 4, 4, _, DefaultMath>::try_quantize(&m).unwrap();
        assert_eq!(q.firing_floor(), Some(Q16::from_f64(0.5)));
        // Below the floor at x = 0.4 (strengths 0.4 and 0.6): rule 1 does not fire.
        let (a, b) = (m.eval(&[0.4])[0], q.eval(&[Q16::from_f64(0.4)])[0].to_f64());
        assert!((a - b).abs() < 1e-3, "{a} {b}");
        assert_eq!(
            a,
            F::parse(&model("mamdani", "max", "0"))
                .unwrap()
                .eval(&[0.4])[0]
        );
    }
}

/// fuzzylite decides whether a rule fires before its consequent's hedges act: a rule of
/// strength 2·10⁻⁶ concluding `very hi` fires, with strength 4·10⁻¹².
#[cfg(feature = "hedges")]
#[test]
fn the_floor_comes_before_the_consequent_hedges() {
    // At x = 0.5 rule 1 has strength 0.5 · 4·10⁻⁶, `very` makes it 4·10⁻¹², and rule 2
    // (strength 0.5, output 0) weighs it: y = 4·10⁻¹² / 0.5.
    let text = model("sugeno", "max", "0.000004").replace("1, 2 (", "1, 2.2 (");
    let f = F::parse(&text)
        .unwrap()
        .with_firing_floor(Some(FUZZYLITE_FIRING_FLOOR))
        .unwrap();
    let y = f.eval(&[0.5])[0];
    assert!((y - 8e-12).abs() < 1e-15, "{y}");
}
