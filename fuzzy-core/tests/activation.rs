//! fuzzylite's activation methods (feature `activation`): each method's strengths against a
//! reference written from fuzzylite 6.0's `src/activation/*.cpp` (and computed here apart
//! from the library's code: sorting for `Highest` and `Lowest`), the FLL text of each read
//! back as the same engine, and what the reader refuses. `scripts/fuzzylite_conformance.sh`
//! checks the same methods against fuzzylite 6.0 itself (`scripts/fuzzylite/activation`).
#![cfg(feature = "activation")]
#![expect(
    clippy::float_cmp,
    reason = "fuzzylite's comparisons: equal, or within 1e-6"
)]

use fuzzy_core::ErrorKind;
use fuzzy_core::activation::{Activation, Comparison};
use fuzzy_core::fis::{Fis, FisErrorKind, Format};

type F = Fis<f64, 2, 1, 3, 9>;

const SYSTEM: &str = "\
Engine: act
InputVariable: a
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: low Triangle -0.500 0.000 0.600
  term: mid Triangle 0.100 0.500 0.900
  term: high Triangle 0.400 1.000 1.500
InputVariable: b
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: low Gaussian 0.000 0.300
  term: mid Gaussian 0.500 0.200
  term: high Gaussian 1.000 0.350
OutputVariable: y
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0.500
  lock-previous: false
  term: l Triangle 0.000 0.000 0.500
  term: m Triangle 0.200 0.500 0.800
  term: h Triangle 0.500 1.000 1.000
RuleBlock: rules
  enabled: true
  conjunction: AlgebraicProduct
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if a is low and b is low then y is l
  rule: if a is low and b is mid then y is l
  rule: if a is low and b is high then y is m
  rule: if a is mid and b is low then y is l with 0.8
  rule: if a is mid and b is mid then y is m
  rule: if a is mid and b is high then y is h
  rule: if a is high and b is low then y is m
  rule: if a is high and b is mid then y is h with 0.9
  rule: if a is high and b is high then y is h
";

fn with(method: &str) -> String {
    SYSTEM.replace("activation: General", &format!("activation: {method}"))
}

/// fuzzylite's method on `w`, the strengths every rule has under `General`.
fn reference(method: &str, w: &[f64]) -> Vec<f64> {
    let words: Vec<&str> = method.split_whitespace().collect();
    let close = |a: f64, b: f64| a == b || (a - b).abs() < 1e-6;
    let mut out = vec![0.0; w.len()];
    let positive: Vec<usize> = (0..w.len()).filter(|&i| w[i] > 0.0).collect();
    match words.as_slice() {
        ["General"] => out.copy_from_slice(w),
        ["First", n, t] | ["Last", n, t] => {
            let (n, t): (usize, f64) = (n.parse().unwrap(), t.parse().unwrap());
            let mut order = positive.clone();
            if words[0] == "Last" {
                order.reverse();
            }
            for i in order
                .into_iter()
                .filter(|&i| w[i] >= t || close(w[i], t))
                .take(n)
            {
                out[i] = w[i];
            }
        }
        ["Highest", n] | ["Lowest", n] => {
            let mut order = positive.clone();
            // (A stable sort: equal strengths keep the rules' order.)
            order.sort_by(|&i, &j| w[j].partial_cmp(&w[i]).unwrap());
            if words[0] == "Lowest" {
                order.sort_by(|&i, &j| w[i].partial_cmp(&w[j]).unwrap());
            }
            for i in order.into_iter().take(n.parse().unwrap()) {
                out[i] = w[i];
            }
        }
        ["Proportional"] => {
            let sum: f64 = w.iter().sum();
            for (o, &x) in out.iter_mut().zip(w) {
                *o = x / sum;
            }
        }
        ["Threshold", c, v] => {
            let v: f64 = v.parse().unwrap();
            for (o, &x) in out.iter_mut().zip(w) {
                let keep = match *c {
                    "<" => !close(x, v) && x < v,
                    "<=" => close(x, v) || x < v,
                    "==" => close(x, v),
                    "!=" => !close(x, v),
                    ">=" => close(x, v) || x > v,
                    ">" => !close(x, v) && x > v,
                    _ => unreachable!(),
                };
                if keep {
                    *o = x;
                }
            }
        }
        _ => unreachable!("{method}"),
    }
    out
}

const METHODS: [&str; 12] = [
    "First 2 0.2",
    "First 1 0",
    "Last 3 0.1",
    "Last 20 0.3",
    "Highest 2",
    "Highest 1",
    "Lowest 3",
    "Proportional",
    "Threshold >= 0.3",
    "Threshold < 0.25",
    "Threshold == 0.5",
    "Threshold != 0",
];

#[test]
fn each_method_fires_what_fuzzylite_fires() {
    let general = F::parse_fll(SYSTEM).unwrap();
    for method in METHODS {
        let f = F::parse_fll(&with(method)).unwrap_or_else(|e| panic!("{method}: {e}"));
        let mut differs = false;
        for i in 0..=10 {
            for j in 0..=10 {
                let x = [f64::from(i) * 0.1, f64::from(j) * 0.1];
                let w = general.infer(&x).strengths;
                let want = reference(method, &w);
                let got = f.infer(&x).strengths;
                for (g, r) in got.iter().zip(&want) {
                    assert!(
                        (g - r).abs() < 1e-15,
                        "{method} at {x:?}: {got:?} vs {want:?}"
                    );
                }
                differs |= f.eval(&x) != general.eval(&x);
            }
        }
        // (`!= 0` keeps every rule that fires, as `General`.)
        assert!(
            differs || method == "Threshold != 0",
            "{method} changes nothing"
        );
    }
}

#[test]
fn fll_round_trips_and_fis_cannot_hold_one() {
    for method in METHODS {
        let f = F::parse_fll(&with(method)).unwrap();
        let text = f.fll().to_string();
        let back = F::parse_fll(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back, f, "{text}");
        assert_eq!(back.fll().to_string(), text);
        assert!(!f.writable_as(Format::Fis), "{method}");
    }
    let f = F::parse_fll(&with("Threshold > 0.5")).unwrap();
    assert_eq!(
        f.activation(),
        Activation::Threshold {
            comparison: Comparison::Greater,
            value: 0.5
        }
    );
    assert!(
        f.fll()
            .to_string()
            .contains("activation: Threshold > 0.5\n")
    );
    // fuzzylite's defaults where no parameters are given.
    for (method, want) in [
        (
            "First",
            Activation::First {
                rules: 1,
                threshold: 0.0,
            },
        ),
        (
            "Last",
            Activation::Last {
                rules: 1,
                threshold: 0.0,
            },
        ),
        ("Highest", Activation::Highest { rules: 1 }),
        ("Lowest", Activation::Lowest { rules: 1 }),
        (
            "Threshold",
            Activation::Threshold {
                comparison: Comparison::GreaterOrEqual,
                value: 0.0,
            },
        ),
    ] {
        assert_eq!(
            F::parse_fll(&with(method)).unwrap().activation(),
            want,
            "{method}"
        );
    }
    // `General` writes as it reads, and `.fis` holds it.
    let g = F::parse_fll(SYSTEM).unwrap();
    assert!(g.fll().to_string().contains("activation: General\n"));
    assert!(g.writable_as(Format::Fis));
    // Set on a system read from `.fis`, and taken off again.
    let h = g.with_activation(Activation::Highest { rules: 2 }).unwrap();
    assert_eq!(h, F::parse_fll(&with("Highest 2")).unwrap());
    assert_eq!(h.with_activation(Activation::General).unwrap(), g);
}

#[test]
fn what_the_reader_refuses() {
    let line = SYSTEM
        .lines()
        .position(|l| l.contains("activation:"))
        .unwrap()
        + 1;
    for (method, kind) in [
        (
            "First 2",
            FisErrorKind::ParamCount {
                expected: 2,
                found: 1,
            },
        ),
        (
            "Highest 1 2",
            FisErrorKind::ParamCount {
                expected: 1,
                found: 2,
            },
        ),
        (
            "Proportional 1",
            FisErrorKind::ParamCount {
                expected: 0,
                found: 1,
            },
        ),
        ("Highest -1", FisErrorKind::BadInteger),
        ("Lowest 1.5", FisErrorKind::BadInteger),
        (
            "Threshold => 0.5",
            FisErrorKind::Syntax("a comparison: <, <=, ==, !=, >= or >"),
        ),
        ("First 1 x", FisErrorKind::BadNumber),
    ] {
        let e = F::parse_fll(&with(method)).unwrap_err();
        assert_eq!((e.line, e.kind), (line, kind), "{method}");
    }
    let e = F::parse_fll(&with("Strongest")).unwrap_err();
    assert!(matches!(
        e.kind,
        FisErrorKind::UnknownMethod {
            key: "activation",
            ..
        }
    ));
    let e = F::parse_fll(&with("First 1 inf")).unwrap_err();
    assert_eq!(e.kind, FisErrorKind::Config(e_kind(&e)));
    // Two rule blocks: fuzzylite activates each apart.
    let two = with("Highest 2").replace(
        "  rule: if a is high and b is high then y is h\n",
        "RuleBlock: more\n  enabled: true\n  conjunction: AlgebraicProduct\n  disjunction: Maximum\n  implication: Minimum\n  activation: Highest 2\n  rule: if a is high and b is high then y is h\n",
    );
    let e = F::parse_fll(&two).unwrap_err();
    assert_eq!(e.line, line);
    assert!(matches!(e.kind, FisErrorKind::Unsupported(_)), "{e}");
    // A variable twice in an OR rule reads as two rules, which an activation would see apart.
    let twice = with("Highest 2").replace(
        "rule: if a is low and b is low then y is l",
        "rule: if a is low or a is high then y is l",
    );
    let e = Fis::<f64, 2, 1, 3, 10>::parse_fll(&twice).unwrap_err();
    let rule = SYSTEM
        .lines()
        .position(|l| l.contains("a is low and b is low"))
        .unwrap()
        + 1;
    assert_eq!(e.line, rule);
    assert!(matches!(e.kind, FisErrorKind::Unsupported(_)), "{e}");
    let mixed = two.replacen("activation: Highest 2", "activation: General", 1);
    assert!(matches!(
        F::parse_fll(&mixed).unwrap_err().kind,
        FisErrorKind::Unsupported(_)
    ));
}

/// The kind of a configuration error (what `Config` holds).
fn e_kind(e: &fuzzy_core::fis::FisError) -> fuzzy_core::ConfigError {
    match e.kind {
        FisErrorKind::Config(c) => {
            assert_eq!(c.kind, ErrorKind::BadActivation);
            c
        }
        _ => panic!("{e}"),
    }
}

#[cfg(feature = "chained")]
#[test]
fn links_need_every_rule_to_fire_in_order() {
    let last = "  rule: if a is high and b is high then y is h\n";
    let text = with("First 2 0").replace(last, &format!("{last}  rule: if y is m then y is l\n"));
    let e = Fis::<f64, 2, 1, 3, 10>::parse_fll(&text).unwrap_err();
    let FisErrorKind::Config(c) = e.kind else {
        panic!("{e}")
    };
    assert_eq!(c.kind, ErrorKind::BadActivation);
}

/// A hybrid system's two engines would activate each kind of rule apart: only `General`.
#[cfg(feature = "hybrid")]
#[test]
fn a_hybrid_system_fires_every_rule() {
    let z = "OutputVariable: z\n  enabled: true\n  range: 0.000 1.000\n  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: 0.000\n  lock-previous: false\n  term: c Constant 0.500\nRuleBlock: rules\n";
    let text = with("Highest 2")
        .replacen("RuleBlock: rules\n", z, 1)
        .replace(
            "then y is h with 0.9",
            "then y is h with 0.9\n  rule: if a is mid then z is c",
        );
    let e = Fis::<f64, 2, 2, 3, 10>::parse_fll(&text).unwrap_err();
    let line = text
        .lines()
        .position(|l| l.contains("activation:"))
        .unwrap()
        + 1;
    assert_eq!(e.line, line);
    assert!(matches!(e.kind, FisErrorKind::Unsupported(_)), "{e}");
    // With `General` it reads.
    let general = text.replace("activation: Highest 2", "activation: General");
    assert!(Fis::<f64, 2, 2, 3, 10>::parse_fll(&general).is_ok());
}
