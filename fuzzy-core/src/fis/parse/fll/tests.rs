//! The FLL reader: fuzzylite's text reads as the same engine as MATLAB's for the same system,
//! every shape and option maps as documented, each error is on its line, and the writer's
//! text reads back as the same engine.

extern crate std;

use std::string::{String, ToString};

use crate::defuzz::Defuzz;
use crate::engine::{InputPolicy, NoFire};
use crate::fis::{Fis, FisEngine, FisErrorKind, Format};
use crate::mf::Mf;
use crate::name::Name;
use crate::rule::{Connective, Literal};
use crate::sugeno::{Crisp, SugenoMethod};

type F = Fis<f64, 2, 2, 5, 5>;

pub(super) const TIPPER_FLL: &str = include_str!("../../testdata/tipper.fll");
const TIPPER_FIS: &str = include_str!("../../testdata/tipper.fis");

fn fails(text: &str) -> (usize, FisErrorKind) {
    let e = F::parse_fll(text).expect_err("should fail");
    (e.line, e.kind)
}

/// `TIPPER_FLL` with the first line equal to `old` (trimmed) replaced by `new`; its number.
fn edit(old: &str, new: &str) -> (String, usize) {
    edit_in(TIPPER_FLL, old, new)
}

/// `text` with the first line equal to `old` (trimmed) replaced by `new`; its number.
pub(super) fn edit_in(text: &str, old: &str, new: &str) -> (String, usize) {
    let mut at = 0;
    let mut out = String::new();
    for (i, l) in text.lines().enumerate() {
        if l.trim() == old && at == 0 {
            at = i + 1;
            out.push_str(new);
        } else {
            out.push_str(l);
        }
        out.push('\n');
    }
    assert_ne!(at, 0, "{old:?} not in the text");
    (out, at)
}

fn fails_at(old: &str, new: &str) -> FisErrorKind {
    let (text, line) = edit(old, new);
    let (at, kind) = fails(&text);
    assert_eq!(at, line, "{kind}");
    kind
}

#[test]
fn fuzzylite_text_is_the_matlab_engine() {
    let fll = F::parse_fll(TIPPER_FLL).unwrap();
    let fis = F::parse(TIPPER_FIS).unwrap();
    // The same system: FLL's rules by name, its parameter order and its resolution; FLL
    // with fuzzylite's firing threshold, `.fis` with MATLAB's (none).
    assert_eq!(fll.firing_floor(), Some(crate::fis::FUZZYLITE_FIRING_FLOOR));
    assert_eq!(
        crate::fis::FUZZYLITE_FIRING_FLOOR.to_bits() + 1,
        1e-6f64.to_bits()
    );
    assert_eq!(fis.firing_floor(), None);
    let fuzzylite = fis
        .with_firing_floor(Some(crate::fis::FUZZYLITE_FIRING_FLOOR))
        .unwrap();
    assert_eq!(fll, fuzzylite);
    assert_eq!(fll.with_firing_floor(None).unwrap(), fis);
    assert_eq!(Format::of(TIPPER_FLL), Format::Fll);
    assert_eq!(F::parse_any(TIPPER_FLL, |_| {}).unwrap(), fuzzylite);
    assert_eq!(F::parse_any(TIPPER_FIS, |_| {}).unwrap(), fis);
    // Written as FLL and read again, and as .fis: the same engine.
    assert_eq!(F::parse_fll(&fis.fll().to_string()).unwrap(), fuzzylite);
    let mut text = String::new();
    fll.write_as(Format::Fis, &mut text).unwrap();
    assert_eq!(F::parse(&text).unwrap(), fis);
    // At (0, 0) the rule `service is excellent or food is delicious` has strength e^(-22.2)
    // (a Gaussian's tail): below fuzzylite's 1e-6, it does not fire in FLL, where its
    // strength reads as 0.
    let x = [0.0, 0.0];
    assert_ne!(fll.eval(&x), fis.eval(&x));
    let w = fis.infer(&x).strengths[2];
    assert!(w > 0.0 && w < 1e-6, "{w}");
    assert_eq!(fll.infer(&x).strengths[2], 0.0);
    // Without that rule, the same output.
    let without = TIPPER_FIS.replace("3 2, 3 (1) : 2", "3 2, 3 (0) : 2");
    assert_ne!(without, TIPPER_FIS);
    assert_eq!(fll.eval(&x), F::parse(&without).unwrap().eval(&x));
    let e = fis.with_firing_floor(Some(1.5)).unwrap_err();
    assert_eq!(e.kind, crate::ErrorKind::FloorOutOfRange);
    assert!(fis.with_firing_floor(Some(f64::NAN)).is_err());
    assert_eq!(Format::from_extension("a/b.FLL"), Some(Format::Fll));
    assert_eq!(Format::from_extension("b.fis"), Some(Format::Fis));
    assert_eq!(Format::from_extension("b.txt"), None);
}

#[test]
fn every_shape_in_fuzzylite_order() {
    let shapes = [
        ("Triangle 1 2 3", Mf::triangle(1.0, 2.0, 3.0)),
        ("Trapezoid 1 2 3 4", Mf::trapezoid(1.0, 2.0, 3.0, 4.0)),
        ("Trapezoid -inf -inf 3 4", Mf::left_shoulder(3.0, 4.0)),
        ("Trapezoid 1 2 inf inf", Mf::right_shoulder(1.0, 2.0)),
        ("Ramp 1 2", Mf::right_shoulder(1.0, 2.0)),
        ("Ramp 2 1", Mf::left_shoulder(1.0, 2.0)),
        ("Rectangle 1 2", Mf::rectangle(1.0, 2.0)),
        ("Gaussian 5 1.5", Mf::gauss(1.5, 5.0)),
        (
            "GaussianProduct 1 0.5 3 0.25",
            Mf::gauss2(0.5, 1.0, 0.25, 3.0),
        ),
        ("Bell 5 2 3", Mf::bell(2.0, 3.0, 5.0)),
        ("Sigmoid 5 -2", Mf::sigmoid(-2.0, 5.0)),
        (
            "SigmoidDifference 2 10 -10 8",
            Mf::diff_sigmoid(10.0, 2.0, -10.0, 8.0),
        ),
        (
            "SigmoidProduct 2 10 -10 8",
            Mf::prod_sigmoid(10.0, 2.0, -10.0, 8.0),
        ),
        ("PiShape 1 2 3 4", Mf::pi(1.0, 2.0, 3.0, 4.0)),
        ("SShape 1 4", Mf::s(1.0, 4.0)),
        ("ZShape 1 4", Mf::z(1.0, 4.0)),
        ("Spike 5 2", Mf::spike(5.0, 2.0)),
        ("Cosine 5 2", Mf::cosine(5.0, 2.0)),
        ("Concave 5 7", Mf::concave(5.0, 7.0)),
        // A height of 1, written.
        ("Triangle 1 2 3 1.0", Mf::triangle(1.0, 2.0, 3.0)),
    ];
    for (term, mf) in shapes {
        let (text, _) = edit(
            "term: good Gaussian 5.000 1.500",
            &std::format!("term: good {term}"),
        );
        let f = F::parse_fll(&text).unwrap_or_else(|e| panic!("{term}: {e}"));
        assert_eq!(f.inputs()[0].terms()[1].mf, mf, "{term}");
        // Written and read again (a singleton excepted: see `singletons_are_triangles`).
        assert_eq!(F::parse_fll(&f.fll().to_string()).unwrap(), f, "{term}");
    }
}

#[test]
fn singletons_are_triangles() {
    let fis =
        F::parse(&TIPPER_FIS.replace("'trimf',[10 15 20]", "'fuzzydrive_singleton',[15]")).unwrap();
    let text = fis.fll().to_string();
    assert!(text.contains("term: average Triangle 15 15 15\n"), "{text}");
    let back = F::parse_fll(&text)
        .unwrap()
        .with_firing_floor(None)
        .unwrap();
    assert_eq!(
        back.mamdani_outputs()[0].terms()[1].mf,
        Mf::triangle(15.0, 15.0, 15.0)
    );
    for x in [[0.0, 0.0], [5.0, 3.0], [10.0, 10.0], [2.5, 8.0]] {
        assert_eq!(back.eval(&x), fis.eval(&x), "{x:?}");
    }
}

#[test]
fn options_fuzzylite_has() {
    let (text, _) = edit("defuzzifier: Centroid 101", "defuzzifier: Bisector 500");
    let text = text
        .replace("default: nan", "default: 12.5")
        .replace("lock-range: false", "lock-range: true");
    let f = F::parse_fll(&text).unwrap();
    let FisEngine::Mamdani(m) = &f.engine else {
        panic!()
    };
    assert_eq!(m.defuzz(), Defuzz::Bisector { points: 500 });
    assert_eq!(m.options().no_fire[0], NoFire::Value(12.5));
    assert_eq!(m.input_policy(), InputPolicy::Clamp);
    assert_eq!(F::parse_fll(&f.fll().to_string()).unwrap(), f);
    // lock-previous wins over default; the default resolution is fuzzylite's 100.
    let (text, _) = edit("lock-previous: false", "lock-previous: true");
    let text = text
        .replace("Centroid 101", "Centroid")
        .replace("default: nan", "default: 3");
    let f = F::parse_fll(&text).unwrap();
    let FisEngine::Mamdani(m) = &f.engine else {
        panic!()
    };
    assert_eq!(m.options().no_fire[0], NoFire::Hold);
    assert_eq!(m.defuzz(), Defuzz::Centroid { points: 100 });
    assert_eq!(F::parse_fll(&f.fll().to_string()).unwrap(), f);
    // Old names: accumulation, lock-valid.
    let text = TIPPER_FLL
        .replace("aggregation:", "accumulation:")
        .replace("lock-previous:", "lock-valid:");
    assert_eq!(
        F::parse_fll(&text).unwrap(),
        F::parse_fll(TIPPER_FLL).unwrap()
    );
}

#[test]
fn rules_in_words() {
    let rules = "  rule: if service is not poor and food is delicious then tip is not cheap with 0.5\n\
                 \x20 rule: if service is any then tip is average\n\
                 \x20 rule: if food is rancid and service is any then tip is generous\n";
    let mut text: String = TIPPER_FLL
        .lines()
        .filter(|l| !l.contains("rule:"))
        .map(|l| [l, "\n"].concat())
        .collect();
    text.push_str(rules);
    let f = F::parse_fll(&text).unwrap();
    let FisEngine::Mamdani(m) = &f.engine else {
        panic!()
    };
    let r = m.rules();
    assert_eq!(r.len(), 3);
    assert_eq!(r[0].antecedent(), &[Literal::Not(0), Literal::Is(1)]);
    assert_eq!(r[0].consequent()[0], Literal::Not(0));
    assert_eq!((r[0].connective(), r[0].weight()), (Connective::And, 0.5));
    assert_eq!(r[1].antecedent(), &[Literal::Any, Literal::Any]);
    assert_eq!(r[2].antecedent(), &[Literal::Any, Literal::Is(0)]);
    // `any` alone fires fully: rule 2 gives the average tip where nothing else fires.
    assert_eq!(F::parse_fll(&f.fll().to_string()).unwrap(), f);
}

#[test]
fn a_sugeno_engine() {
    let text = "Engine: ts\nInputVariable: x\n  range: 0 1\n  term: lo Ramp 1 0\n  term: hi Ramp 0 1\n\
                InputVariable: y\n  range: -1 1\n  term: mid Triangle -1 0 1\n\
                OutputVariable: z\n  range: 0 10\n  aggregation: none\n\
                defuzzifier: WeightedSum TakagiSugeno\n  default: 2\n\
                term: c Constant 3\n  term: l Linear 1 -2 0.5\n\
                RuleBlock:\n  conjunction: AlgebraicProduct\n  disjunction: none\n  implication: none\n\
                rule: if x is lo and y is mid then z is c\n  rule: if x is hi then z is l\n";
    let f = F::parse_fll(text).unwrap();
    let FisEngine::Sugeno(s) = &f.engine else {
        panic!()
    };
    assert_eq!(s.method(), SugenoMethod::WeightedSum);
    assert_eq!(
        s.outputs()[0].terms()[1].f,
        Crisp::Linear {
            coeffs: [1.0, -2.0],
            offset: 0.5
        }
    );
    assert_eq!(s.options().no_fire[0], NoFire::Value(2.0));
    assert_eq!(F::parse_fll(&f.fll().to_string()).unwrap(), f);
    // x = 1, y = 1: only rule 2 fires, fully: 1 − 2 + 0.5.
    assert_eq!(f.eval(&[1.0, 1.0])[0], -0.5);
    // As .fis and back: the same engine, but for the no-fire value, which .fis cannot hold.
    let g = F::parse(&f.to_string()).unwrap();
    let FisEngine::Sugeno(t) = &g.engine else {
        panic!()
    };
    assert_eq!(t.options().no_fire[0], NoFire::Midpoint);
    assert_eq!(
        g.fll().to_string(),
        f.fll().to_string().replace("default: 2", "default: nan")
    );
}

#[test]
fn writer_makes_names_fll_words_and_unique() {
    let text = TIPPER_FIS
        .replace("Name='service'", "Name='service level'")
        .replace("MF3='generous'", "MF3='cheap'");
    let fis = F::parse(&text).unwrap();
    let fll = fis.fll().to_string();
    assert!(fll.contains("InputVariable: service_level\n"), "{fll}");
    assert!(fll.contains("term: cheap_3 Triangle 20 25 30\n"), "{fll}");
    assert!(fll.contains("then tip is cheap_3\n"), "{fll}");
    let back = F::parse_fll(&fll).unwrap().with_firing_floor(None).unwrap();
    for x in [[0.0, 0.0], [5.0, 3.0], [10.0, 10.0]] {
        assert_eq!(back.eval(&x), fis.eval(&x));
    }
    assert_eq!(back.inputs()[0].name, Name::new("service_level"));
}

#[test]
fn each_error_on_its_line() {
    use FisErrorKind as K;
    let u = |k: K| matches!(k, K::Unsupported(_));
    assert_eq!(
        fails_at("enabled: true", "enabled: maybe"),
        K::Syntax("true or false")
    );
    // (Found by `cargo fuzz run parse_fll`: a control character in a name, which the
    // writers could not write back.)
    assert_eq!(
        fails_at("Engine: tipper", "Engine: tip\u{1}per"),
        K::Syntax("a name without control characters")
    );
    assert!(matches!(
        fails_at("range: 0.000 30.000", "range: 0 30 40"),
        K::ParamCount {
            expected: 2,
            found: 3
        }
    ));
    assert_eq!(
        fails_at("aggregation: Maximum", "colour: red"),
        K::UnknownKey
    );
    assert_eq!(
        fails_at("aggregation: Maximum", "aggregation Maximum"),
        K::Syntax("key: value")
    );
    assert!(matches!(
        fails_at("aggregation: Maximum", "aggregation: Max"),
        K::UnknownMethod {
            key: "aggregation",
            ..
        }
    ));
    assert!(matches!(
        fails_at("aggregation: Maximum", "aggregation: Yager"),
        K::UnknownMethod {
            key: "aggregation",
            ..
        }
    ));
    assert!(matches!(
        fails_at("conjunction: Minimum", "conjunction: Yager"),
        K::UnknownMethod {
            key: "conjunction",
            ..
        }
    ));
    assert!(matches!(
        fails_at("defuzzifier: Centroid 101", "defuzzifier: Middle 101"),
        K::UnknownMethod {
            key: "defuzzifier",
            ..
        }
    ));
    assert!(matches!(
        fails_at("defuzzifier: Centroid 101", "defuzzifier: Centroid 100000"),
        K::TooMany { .. }
    ));
    // (With the feature `activation` it reads: `tests/activation.rs`.)
    #[cfg(not(feature = "activation"))]
    assert!(u(fails_at("activation: General", "activation: Highest 2")));
    assert_eq!(
        fails_at("enabled: true", "enabled: false"),
        K::Unsupported("a disabled variable (enabled: false)")
    );
    assert!(matches!(
        fails_at(
            "term: cheap Triangle 0.000 5.000 10.000",
            "term: cheap Blob 1 2"
        ),
        K::UnknownMf(_)
    ));
    // A Discrete term of an odd count (but for a height of 1), none, or more points than
    // there is room for.
    for bad in [
        "term: cheap Discrete 0 1 2",
        "term: cheap Discrete 0 1 1 0 0.5",
        "term: cheap Discrete",
        "term: cheap Discrete 0 0 1 0 2 0 3 0 4 0 5 0 6 0 7 0 8 0",
    ] {
        assert!(
            matches!(
                fails_at("term: cheap Triangle 0.000 5.000 10.000", bad),
                K::DiscretePoints { .. }
            ),
            "{bad}"
        );
    }
    // Without feature `discrete` a Binary term is refused on its line, naming the feature.
    if !cfg!(feature = "discrete") {
        let kind = fails_at(
            "term: cheap Triangle 0.000 5.000 10.000",
            "term: cheap Binary 4 inf",
        );
        assert!(
            matches!(kind, K::Config(e) if e.kind == crate::ErrorKind::NeedsFeatureDiscrete),
            "{kind}"
        );
        assert!(kind.to_string().contains("feature `discrete`"), "{kind}");
    }
    assert!(u(fails_at(
        "term: cheap Triangle 0.000 5.000 10.000",
        "term: cheap Triangle 0 5 10 0.5"
    )));
    assert!(matches!(
        fails_at(
            "term: cheap Triangle 0.000 5.000 10.000",
            "term: cheap Triangle 0 5"
        ),
        K::ParamCount {
            expected: 3,
            found: 2
        }
    ));
    assert!(u(fails_at(
        "term: cheap Triangle 0.000 5.000 10.000",
        "term: cheap Ramp 5 5"
    )));
    // Rules.
    let r = "rule: if service is good then tip is average";
    assert!(
        matches!(fails_at(r, "rule: if speed is good then tip is average"), K::UnknownVariable(n) if n.as_str() == "speed")
    );
    assert!(
        matches!(fails_at(r, "rule: if service is great then tip is average"), K::UnknownTerm { term, .. } if term.as_str() == "great")
    );
    #[cfg(not(feature = "hedges"))]
    assert!(u(fails_at(
        r,
        "rule: if service is very good then tip is average"
    )));
    assert!(u(fails_at(
        r,
        "rule: if (service is good) then tip is average"
    )));
    assert!(u(fails_at(
        r,
        "rule: if service is good and food is rancid or food is delicious then tip is average"
    )));
    assert!(u(fails_at(
        r,
        "rule: if service is good and service is poor then tip is average"
    )));
    assert!(u(fails_at(
        r,
        "rule: if service is good or food is any then tip is average"
    )));
    // An output in an antecedent: a link with the feature `chained` (on the activation by the
    // rules before, so an output may name itself), else unsupported.
    let own = "rule: if tip is average then tip is average";
    #[cfg(not(feature = "chained"))]
    assert!(u(fails_at(r, own)));
    #[cfg(feature = "chained")]
    {
        let f = F::parse_fll(&edit(r, own).0).unwrap();
        let FisEngine::Mamdani(m) = &f.engine else {
            panic!()
        };
        assert_eq!(m.rules()[1].links()[0], Literal::Is(1));
    }
    assert_eq!(
        fails_at(r, "rule: service is good then tip is average"),
        K::Syntax("'if' at the start of the rule")
    );
    assert_eq!(
        fails_at(r, "rule: if service good then tip is average"),
        K::Syntax("'is' after the variable")
    );
    assert_eq!(
        fails_at(r, "rule: if service is good then tip is average with"),
        K::Syntax("one number after 'with'")
    );
    assert_eq!(
        fails_at(r, "rule: if service is good then tip is average with x"),
        K::BadNumber
    );
    assert_eq!(
        fails_at(r, "rule: if service is good then tip is average but"),
        K::Syntax("'and' or 'with' after a conclusion")
    );
    // A block other than the first with other operators; disabled parts.
    let (text, at) = edit(
        "activation: General",
        "activation: General\nRuleBlock: two\n  conjunction: AlgebraicProduct",
    );
    let (line, kind) = fails(&text);
    assert!(u(kind) && line == at + 2, "{line}");
    // Capacities: a third input, a sixth term.
    let (text, _) = edit(
        "OutputVariable: tip",
        "InputVariable: third\n  range: 0 1\nOutputVariable: tip",
    );
    assert!(matches!(fails(&text).1, K::TooMany { what: "inputs", .. }));
    let six = "term: excellent Gaussian 10.000 1.500\n  term: a Ramp 0 1\n  term: b Ramp 0 1\n  term: c Ramp 0 1";
    let (text, _) = edit("term: excellent Gaussian 10.000 1.500", six);
    assert!(matches!(
        fails(&text).1,
        K::TooMany {
            what: "membership functions",
            ..
        }
    ));
    // Missing parts.
    let (text, _) = edit("defuzzifier: Centroid 101", "");
    assert_eq!(fails(&text), (17, K::MissingKey("defuzzifier")));
    let (text, _) = edit("range: 0.000 30.000", "");
    assert_eq!(fails(&text), (17, K::MissingKey("range")));
    assert_eq!(
        K::MissingKey("range").to_string(),
        "the section starting here has no range:"
    );
    let no_rules: String = TIPPER_FLL
        .lines()
        .filter(|l| !l.contains("rule:"))
        .map(|l| [l, "\n"].concat())
        .collect();
    assert_eq!(fails(&no_rules).1, K::ZeroCount("rules"));
    // An empty conjunction a rule needs: named by its FLL key.
    let (text, at) = edit("disjunction: Maximum", "disjunction: none");
    assert_eq!(
        fails(&text),
        (
            at,
            K::EmptyMethod {
                key: "disjunction",
                rule: 1
            }
        )
    );
    // Mamdani and Sugeno outputs mixed; a Tsukamoto output.
    let hybrid = TIPPER_FLL.replace(
        "term: average Triangle 10.000 15.000 20.000",
        "term: average Constant 15",
    );
    assert_eq!(fails(&hybrid), (26, K::MfForOtherType));
    // Tsukamoto inverts monotonic shapes only, not the tipper's triangles.
    let not_monotonic =
        |k: K| matches!(k, K::Config(c) if c.kind == crate::ErrorKind::NotMonotonic);
    let tsukamoto = TIPPER_FLL.replace("Centroid 101", "WeightedAverage Tsukamoto");
    assert!(not_monotonic(fails(&tsukamoto).1));
    let shapes_weighted = TIPPER_FLL.replace("Centroid 101", "WeightedAverage");
    assert!(not_monotonic(fails(&shapes_weighted).1));
    let takagi_sugeno = TIPPER_FLL.replace("Centroid 101", "WeightedAverage TakagiSugeno");
    assert_eq!(fails(&takagi_sugeno).0, 22);
    assert!(u(fails(&takagi_sugeno).1));
}

#[test]
fn disabled_parts_and_locks() {
    use FisErrorKind as K;
    // Inputs must agree on lock-range.
    let mut n = 0;
    let text: String = TIPPER_FLL
        .lines()
        .map(|l| {
            if l.trim() == "lock-range: false" {
                n += 1;
                if n == 2 {
                    return "  lock-range: true\n".to_string();
                }
            }
            [l, "\n"].concat()
        })
        .collect();
    let (line, kind) = fails(&text);
    assert!(
        matches!(kind, K::Unsupported(_)) && line == 14,
        "{line} {kind}"
    );
    let disabled = TIPPER_FLL.replace("  activation: General", "  enabled: false");
    assert_eq!(
        fails(&disabled).1,
        K::Unsupported("a disabled rule block (enabled: false)")
    );
}

/// Every conjunction and disjunction fuzzylite has, by its FLL name and by its `.fis` name
/// (fuzzylite's `FisExporter`), reads as the same operator and writes back under both names.
#[test]
fn every_norm_by_both_names() {
    use crate::fis::OperatorName;
    use crate::ops::{AndMethod as A, OrMethod as O};
    let ands = [
        A::Min,
        A::Product,
        A::EinsteinProduct,
        A::HamacherProduct,
        A::BoundedDifference,
        A::DrasticProduct,
        A::NilpotentMinimum,
    ];
    let ors = [
        O::Max,
        O::ProbOr,
        O::BoundedSum,
        O::EinsteinSum,
        O::HamacherSum,
        O::DrasticSum,
        O::NilpotentMaximum,
        O::NormalizedSum,
    ];
    for (and, or) in ands.into_iter().zip(ors.into_iter().cycle().skip(1)) {
        for (and, or) in [(and, or), (and, O::Max)] {
            let text = TIPPER_FLL
                .replace(
                    "conjunction: Minimum",
                    &std::format!("conjunction: {}", and.fll_name()),
                )
                .replace(
                    "disjunction: Maximum",
                    &std::format!("disjunction: {}", or.fll_name()),
                );
            let f = F::parse_fll(&text).unwrap_or_else(|e| panic!("{and:?} {or:?}: {e}"));
            let FisEngine::Mamdani(m) = &f.engine else {
                panic!()
            };
            assert_eq!((m.ops().and, m.ops().or), (and, or));
            let fis = F::parse(&f.to_string()).unwrap();
            let FisEngine::Mamdani(n) = &fis.engine else {
                panic!()
            };
            assert_eq!((n.ops().and, n.ops().or), (and, or), "{}", f);
            assert_eq!(F::parse_fll(&f.fll().to_string()).unwrap(), f);
        }
    }
    // fuzzylite writes its bounded sum as `bounded_sum` in .fis; MATLAB's `sum` is the same.
    let text = TIPPER_FIS.replace("OrMethod='max'", "OrMethod='bounded_sum'");
    let FisEngine::Mamdani(m) = F::parse(&text).unwrap().engine else {
        panic!()
    };
    assert_eq!(m.ops().or, O::BoundedSum);
    // Every t-norm implies and every s-norm aggregates (sampled centroid only), by both
    // names; the .fis and FLL texts read back to the same system.
    use crate::ops::{AggMethod as G, ImpMethod as I};
    let imps = [
        I::Min,
        I::Product,
        I::EinsteinProduct,
        I::HamacherProduct,
        I::BoundedDifference,
        I::DrasticProduct,
        I::NilpotentMinimum,
    ];
    let aggs = [
        G::Max,
        G::Sum,
        G::ProbOr,
        G::BoundedSum,
        G::EinsteinSum,
        G::HamacherSum,
        G::DrasticSum,
        G::NilpotentMaximum,
        G::NormalizedSum,
    ];
    for imp in imps {
        for agg in aggs {
            let text = TIPPER_FLL
                .replace(
                    "implication: Minimum",
                    &std::format!("implication: {}", imp.fll_name()),
                )
                .replace(
                    "aggregation: Maximum",
                    &std::format!("aggregation: {}", agg.fll_name()),
                );
            let f = F::parse_fll(&text).unwrap_or_else(|e| panic!("{imp:?} {agg:?}: {e}"));
            let FisEngine::Mamdani(m) = &f.engine else {
                panic!()
            };
            assert_eq!((m.ops().imp, m.ops().agg), (imp, agg));
            let fis = F::parse(&f.to_string()).unwrap_or_else(|e| panic!("{e}\n{f}"));
            assert_eq!(fis.fll().to_string(), f.fll().to_string(), "{f}");
            assert_eq!(F::parse_fll(&f.fll().to_string()).unwrap(), f);
            assert!(fis.eval(&[3.0, 7.0])[0].is_finite());
            // Only min and product implication with max, sum or probor keep the exact
            // centroid.
            let exact =
                matches!(imp, I::Min | I::Product) && matches!(agg, G::Max | G::Sum | G::ProbOr);
            match f.with_defuzz(crate::Defuzz::ExactCentroid) {
                Ok(_) => assert!(exact, "{imp:?} {agg:?}"),
                Err(e) => {
                    assert!(!exact, "{imp:?} {agg:?}: {e}");
                    assert_eq!(e.kind, crate::error::ErrorKind::NoExactCentroid);
                }
            }
        }
    }
}

/// A chained system in fuzzylite's words: the lamp's power from the ambient light, the
/// inverse power from the power's terms (its own model, shaped like fuzzylite's
/// `SimpleDimmerChained`), with the resolutions differing.
const CHAINED_FLL: &str = "Engine: lamp
InputVariable: ambient
  range: 0 1
  term: dark Triangle 0 0.25 0.5
  term: bright Triangle 0.5 0.75 1
OutputVariable: power
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  term: low Triangle 0 0.25 0.5
  term: high Triangle 0.5 0.75 1
OutputVariable: inverse
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 500
  default: nan
  term: low Triangle 0 0.25 0.5
  term: high Triangle 0.5 0.75 1
RuleBlock:
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  rule: if ambient is dark then power is high
  rule: if ambient is bright then power is low
  rule: if power is low then inverse is high
  rule: if ambient is dark and power is not low then inverse is low with 0.5
";

#[cfg(feature = "chained")]
#[test]
fn an_output_in_an_antecedent_is_a_link() {
    let mut warnings = std::vec::Vec::new();
    let f = F::parse_any(CHAINED_FLL, |w| warnings.push(w)).unwrap();
    // The resolutions differ: both outputs are sampled at the larger, with a warning there.
    assert_eq!(warnings.len(), 1);
    assert_eq!(warnings[0].line, 9);
    assert_eq!(
        warnings[0].kind,
        crate::fis::FisWarningKind::Resolution {
            given: 200,
            read: 500
        }
    );
    let FisEngine::Mamdani(m) = &f.engine else {
        panic!()
    };
    assert_eq!(m.defuzz(), Defuzz::Centroid { points: 500 });
    let rules = m.rules();
    assert_eq!(rules[2].antecedent(), &[Literal::Any, Literal::Any]);
    assert_eq!(rules[2].links(), &[Literal::Is(0), Literal::Any]);
    assert_eq!(rules[3].antecedent(), &[Literal::Is(0), Literal::Any]);
    assert_eq!(rules[3].links(), &[Literal::Not(0), Literal::Any]);
    assert_eq!(rules[3].weight(), 0.5);
    // At 0.8 only "bright" holds (0.8): power is low at 0.8, so "inverse is high" at 0.8 and
    // the last rule, AND with "dark" (0), not at all.
    let inf = f.infer(&[0.8, 0.0]);
    let bright = (1.0 - 0.8) / 0.25;
    assert_eq!(&inf.strengths[..4], &[0.0, bright, bright, 0.0]);
    // (The sampled centroid of 500 points: within 1e-5 of the set's own.)
    assert!((inf.outputs[1] - 0.75).abs() < 1e-5, "{:?}", inf.outputs);
    // Written back as FLL: the same engine; `.fis` cannot hold a link.
    let text = f.fll().to_string();
    assert!(text.contains("rule: if ambient is dark and power is not low then inverse is low"));
    assert_eq!(F::parse_fll(&text).unwrap(), f);
    assert!(!f.writable_as(Format::Fis));
    // A link twice on one output: in an OR rule, a rule per proposition (exact with the
    // maximum); in an AND rule refused on its line, as is a link to a term the output lacks.
    let twice = CHAINED_FLL.replace(
        "if power is low then",
        "if power is low or power is high then",
    );
    let split = F::parse_fll(&twice).unwrap();
    assert_eq!(split.rules().len(), f.rules().len() + 1);
    let both = CHAINED_FLL.replace(
        "if power is low then",
        "if power is low and power is high then",
    );
    let (line, kind) = fails(&both);
    assert_eq!(line, 26);
    assert!(
        matches!(kind, FisErrorKind::Unsupported(m) if m.starts_with("a variable twice in a rule's antecedent")),
        "{kind}"
    );
    let (line, kind) = fails(&CHAINED_FLL.replace("if power is low then", "if power is dim then"));
    assert_eq!(line, 26);
    assert!(matches!(kind, FisErrorKind::UnknownTerm { .. }), "{kind}");
}

#[cfg(not(feature = "chained"))]
#[test]
fn an_output_in_an_antecedent_needs_the_feature() {
    let (line, kind) = fails(CHAINED_FLL);
    assert_eq!(line, 26);
    assert!(
        matches!(kind, FisErrorKind::Unsupported(why) if why.contains("`chained`")),
        "{kind}"
    );
}
