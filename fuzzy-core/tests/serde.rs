//! Serde round trips of the configurations and value types (feature `serde`).
#![cfg(feature = "serde")]

use core::fmt::Debug;

use serde::Serialize;
use serde::de::DeserializeOwned;

use fuzzy_core::{
    AndMethod, AndOr, Connective, Crisp, Defuzz, InputPolicy, Literal, Mamdani, Mf, NoFire, Ops,
    Options, OrMethod, ProbOr, Product, Rule, State, SugenoOptions, SugenoOutput, SugenoTerm, Term,
    Variable,
};

/// `value` written to JSON and read back.
fn round_trip<V: Serialize + DeserializeOwned + PartialEq + Debug>(value: &V) -> V {
    let json = serde_json::to_string(value).unwrap();
    let back: V = serde_json::from_str(&json).unwrap();
    assert_eq!(&back, value, "{json}");
    back
}

type Engine = Mamdani<f64, 2, 1, 3, 3>;
/// An engine's inputs, outputs, rules and options.
type Parts = (
    [Variable<f64, 3>; 2],
    [Variable<f64, 3>; 1],
    [Rule<f64, 2, 1>; 3],
    Options<f64, 1>,
);

fn configuration() -> Parts {
    let error = Variable::new(
        "error",
        -1.0,
        1.0,
        [
            Term::new("N", Mf::left_shoulder(-1.0, 0.0)),
            Term::new("Z", Mf::triangle(-0.5, 0.0, 0.5)),
            Term::new("P", Mf::right_shoulder(0.0, 1.0)),
        ],
    );
    let rate = Variable::with_terms(
        "rate",
        -2.0,
        2.0,
        &[
            Term::new("slow", Mf::trapezoid(-2.0, -2.0, -0.5, 0.5)),
            Term::new("fast", Mf::right_shoulder(-0.5, 2.0)),
        ],
    );
    let out = Variable::new(
        "u",
        0.0,
        10.0,
        [
            Term::new("low", Mf::triangle(0.0, 0.0, 5.0)),
            Term::new("mid", Mf::triangle(2.0, 5.0, 8.0)),
            Term::new("high", Mf::triangle(5.0, 10.0, 10.0)),
        ],
    );
    let rules = [
        Rule::new([Literal::Is(0), Literal::Any], [Literal::Is(0)]),
        Rule::new([Literal::Is(1), Literal::Not(1)], [Literal::Is(1)]).with_weight(0.5),
        Rule::new([Literal::Is(2), Literal::Is(1)], [Literal::Is(2)])
            .with_connective(Connective::Or),
    ];
    let options = Options::new(Defuzz::Centroid { points: 201 })
        .with_inputs(InputPolicy::Clamp)
        .with_no_fire(0, NoFire::Value(0.0));
    ([error, rate], [out], rules, options)
}

#[test]
fn a_mamdani_configuration_round_trips_and_builds_the_same_engine() {
    let (inputs, outputs, rules, options) = configuration();
    let engine = Engine::try_new(inputs, outputs, rules, Ops::MIN_MAX, options).unwrap();
    let back = Engine::try_new(
        round_trip(&inputs),
        round_trip(&outputs),
        round_trip(&rules),
        round_trip(&Ops::MIN_MAX),
        round_trip(&options),
    )
    .unwrap();
    for x in [[-0.7, 0.3], [0.2, -1.5], [0.9, 1.9], [5.0, -5.0]] {
        let inference = engine.infer(&x);
        assert_eq!(back.infer(&x), inference);
        assert_eq!(round_trip(&inference), inference);
    }
    round_trip(&State { last: [1.5, -2.0] });
    round_trip(&Options::<f64, 2>::exact().with_no_fire_all(NoFire::Hold));
}

#[test]
fn operators_and_sugeno_parts_round_trip() {
    round_trip(&AndOr::PRODUCT_PROBOR);
    round_trip(&AndOr {
        and: AndMethod::Min,
        or: OrMethod::BoundedSum,
    });
    round_trip(&AndOr::<Product, ProbOr>::default());
    let out: SugenoOutput<f64, 2, 2> = SugenoOutput::new(
        "z",
        -1.0,
        1.0,
        [
            SugenoTerm::new("flat", Crisp::Constant(0.25)),
            SugenoTerm::new(
                "slope",
                Crisp::Linear {
                    coeffs: [1.0, -2.0],
                    offset: 0.5,
                },
            ),
        ],
    );
    round_trip(&out);
    round_trip(&SugenoOptions::<f64, 2>::matlab());
    for mf in [
        Mf::gauss(0.3, 0.0),
        Mf::bell(1.0, 2.0, 0.5),
        Mf::singleton(0.7),
    ] {
        round_trip(&mf);
    }
}

#[test]
fn arrays_must_have_their_length() {
    let rule: Rule<f64, 2, 1> = Rule::new([Literal::Is(0), Literal::Any], [Literal::Is(1)]);
    let json = serde_json::to_string(&rule).unwrap();
    assert!(json.contains(r#""antecedent":[{"Is":0},"Any"]"#), "{json}");
    let short = json.replace(r#"[{"Is":0},"Any"]"#, r#"[{"Is":0}]"#);
    let err = serde_json::from_str::<Rule<f64, 2, 1>>(&short).unwrap_err();
    assert!(err.to_string().contains("an array of length 2"), "{err}");
    // serde_json reads a tuple of the length asked for; what follows is "trailing characters".
    let long = json.replace(r#"[{"Is":0},"Any"]"#, r#"[{"Is":0},"Any","Any"]"#);
    assert!(serde_json::from_str::<Rule<f64, 2, 1>>(&long).is_err());
}
