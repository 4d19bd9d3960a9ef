//! fuzzylite's hedges (feature `hedges`): each hedge's formula through a whole engine, read
//! from FLL and from fuzzylite's `.fis` codes, in antecedents and consequents (with the
//! hedges fuzzylite carries from one conclusion to the next), in `f64` and `Q16`, written
//! back in both formats; and the errors.
#![cfg(feature = "hedges")]
#![expect(clippy::float_cmp, reason = "the same engine gives the same bits")]

use fuzzy_core::fis::{Fis, FisErrorKind, Format};
use fuzzy_core::{ErrorKind, Hedge, Hedges, Literal, NoMath};

type F = Fis<f64, 1, 2, 4, 4>;
/// A strength as a function of μ.
type H = fn(f64) -> f64;

/// A Sugeno engine with input `x` in [0, 1], term `a` (μ = x there), outputs `y` and `z` with
/// constant terms `zero` and `one`. Rule 1 is `rule`; rule 2 (`x is any`, strength 1)
/// concludes `zero` for both, so an output `v` reads back rule 1's strength s for it as
/// v / (1 − v) (v = s / (s + 1)).
fn fll(rule: &str) -> String {
    format!(
        "Engine: h
InputVariable: x
  range: 0.000 1.000
  term: a Triangle 0.000 1.000 2.000
OutputVariable: y
  range: 0.000 1.000
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: zero Constant 0.000
  term: one Constant 1.000
OutputVariable: z
  range: 0.000 1.000
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: zero Constant 0.000
  term: one Constant 1.000
RuleBlock: 
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: AlgebraicProduct
  activation: General
  rule: {rule}
  rule: if x is any then y is zero and z is zero
"
    )
}

/// Rule 1's strength for each output at `x`.
fn strengths(f: &F, x: f64) -> [f64; 2] {
    f.eval(&[x]).map(|v| v / (1.0 - v))
}

fn extremely(m: f64) -> f64 {
    if m <= 0.5 {
        2.0 * m * m
    } else {
        1.0 - 2.0 * (1.0 - m) * (1.0 - m)
    }
}

fn seldom(m: f64) -> f64 {
    if m <= 0.5 {
        (0.5 * m).sqrt()
    } else {
        1.0 - (0.5 * (1.0 - m)).sqrt()
    }
}

const XS: [f64; 6] = [0.0, 0.1, 0.3, 0.5, 0.8, 0.95];

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn each_hedge_in_an_antecedent() {
    let cases: [(&str, H); 7] = [
        ("very", |m| m * m),
        ("somewhat", f64::sqrt),
        ("extremely", extremely),
        ("seldom", seldom),
        ("not very", |m| 1.0 - m * m),
        ("very not", |m| (1.0 - m) * (1.0 - m)),
        ("very very somewhat", |m| m.sqrt().powi(4)),
    ];
    for (hedges, h) in cases {
        let f = F::parse_fll(&fll(&format!(
            "if x is {hedges} a then y is one and z is one"
        )))
        .unwrap_or_else(|e| panic!("{hedges}: {e}"));
        for x in XS {
            let [sy, sz] = strengths(&f, x);
            assert!(close(sy, h(x)) && close(sz, h(x)), "{hedges} at {x}: {sy}");
        }
    }
}

/// A consequent's hedges change the rule's strength for that output; fuzzylite carries them
/// on to the later conclusions of the rule (`Consequent::modify` hedges the degree in place).
#[test]
fn consequent_hedges_carry_to_later_conclusions() {
    let f = F::parse_fll(&fll("if x is a then y is very one and z is somewhat one")).unwrap();
    for x in XS {
        let [sy, sz] = strengths(&f, x);
        // z: somewhat(very(x)) = x.
        assert!(close(sy, x * x) && close(sz, x), "at {x}: {sy} {sz}");
    }
    // In the text's order, not the outputs'.
    let f = F::parse_fll(&fll("if x is a then z is very one and y is one")).unwrap();
    for x in XS {
        let [sy, sz] = strengths(&f, x);
        assert!(close(sy, x * x) && close(sz, x * x), "at {x}: {sy} {sz}");
    }
    // `not` alone in a conclusion is MATLAB's complement and carries nothing (a Sugeno one
    // is refused, as before).
    let e = F::parse_fll(&fll("if x is a then y is not one and z is one")).unwrap_err();
    assert!(
        matches!(e.kind, FisErrorKind::Config(c) if c.kind == ErrorKind::NegatedSugenoConsequent)
    );
}

/// fuzzylite's `.fis` codes: `.2` very, `.05` somewhat, `.3` extremely, `.01` seldom, `.4`
/// very very, a negative index `not` outside; the same carrying in the consequent.
#[test]
fn fis_codes_read_as_fuzzylite_reads_them() {
    let fis = |rule: &str| {
        format!(
            "[System]
Name='h'
Type='sugeno'
NumInputs=1
NumOutputs=2
NumRules=2
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='x'
Range=[0 1]
NumMFs=1
MF1='a':'trimf',[0 1 2]

[Output1]
Name='y'
Range=[0 1]
NumMFs=2
MF1='zero':'constant',[0]
MF2='one':'constant',[1]

[Output2]
Name='z'
Range=[0 1]
NumMFs=2
MF1='zero':'constant',[0]
MF2='one':'constant',[1]

[Rules]
{rule}
0, 1 1 (1) : 1
"
        )
    };
    let cases: [(&str, H, H); 5] = [
        ("1.200, 2 2 (1) : 1", |m| m * m, |m| m * m),
        (
            "-1.300, 2 2 (1) : 1",
            |m| 1.0 - extremely(m),
            |m| 1.0 - extremely(m),
        ),
        ("1.01, 2 2 (1) : 1", seldom, seldom),
        ("1, 2.4 2.05 (1) : 1", |m| m.powi(4), |m| m * m),
        ("1.000, 2.000 2.200 (1.000) : 1", |m| m, |m| m * m),
    ];
    for (rule, hy, hz) in cases {
        let text = fis(rule);
        let f = F::parse(&text).unwrap_or_else(|e| panic!("{rule}: {e}"));
        for x in XS {
            let [sy, sz] = strengths(&f, x);
            assert!(
                close(sy, hy(x)) && close(sz, hz(x)),
                "{rule} at {x}: {sy} {sz}"
            );
        }
        // Written back, in both formats, the same engine.
        for format in [Format::Fis, Format::Fll] {
            let mut out = String::new();
            f.write_as(format, &mut out).unwrap();
            let g = F::parse_any(&out, |_| {})
                .unwrap_or_else(|e| panic!("{rule} as {format:?}: {e}\n{out}"));
            for x in XS {
                assert_eq!(f.eval(&[x]), g.eval(&[x]), "{rule} as {format:?}:\n{out}");
            }
        }
    }
    // A fraction that is no code, and `not` with a hedge in a conclusion.
    let e = F::parse(&fis("1.5, 2 2 (1) : 1")).unwrap_err();
    assert!(matches!(e.kind, FisErrorKind::Unsupported(m) if m.contains("hedge codes")));
    assert_eq!(e.line, 34);
    let e = F::parse(&fis("1, -2.2 2 (1) : 1")).unwrap_err();
    assert!(matches!(e.kind, FisErrorKind::Unsupported(m) if m.contains("'not' with a hedge")));
}

#[test]
fn chains_fis_cannot_hold_are_an_error_when_written() {
    let f = F::parse_fll(&fll("if x is somewhat very a then y is one and z is one")).unwrap();
    assert!(f.write_as(Format::Fis, &mut String::new()).is_err());
    assert!(!f.writable_as(Format::Fis) && f.writable_as(Format::Fll));
    let g = F::parse_fll(&fll("if x is not very a then y is very one and z is one")).unwrap();
    assert!(g.writable_as(Format::Fis) && g.writable_as(Format::Fll));
    // FLL holds any chain.
    let mut out = String::new();
    f.write_as(Format::Fll, &mut out).unwrap();
    assert!(out.contains("x is somewhat very a"), "{out}");
    let g = F::parse_fll(&out).unwrap();
    assert_eq!(f.eval(&[0.3]), g.eval(&[0.3]));
}

#[test]
fn errors_name_the_line_and_the_problem() {
    let unsupported = |rule: &str| match F::parse_fll(&fll(rule)) {
        Err(e) if e.line == 22 => match e.kind {
            FisErrorKind::Unsupported(m) => m,
            k => panic!("{rule}: {k:?}"),
        },
        other => panic!("{rule}: {other:?}"),
    };
    assert!(
        unsupported("if x is very very very very very very a then y is one").contains("5 hedges")
    );
    assert!(unsupported("if x is very any then y is one").contains("on 'any'"));
    assert!(unsupported("if x is a then y is not very one").contains("'not' with other hedges"));
    assert!(
        unsupported("if x is a then y is very one and z is not one").contains("after a hedged")
    );
    assert!(
        unsupported("if x is a then y is very very very one and z is very very very one")
            .contains("5 hedges")
    );
    // A square root needs a math backend.
    let e = Fis::<f64, 1, 2, 4, 4, NoMath>::parse_fll(&fll("if x is somewhat a then y is one"))
        .unwrap_err();
    assert!(matches!(e.kind, FisErrorKind::Config(c) if c.kind == ErrorKind::NeedsMathBackend));
    // `very` and `extremely` need none.
    let f = Fis::<f64, 1, 2, 4, 4, NoMath>::parse_fll(&fll(
        "if x is extremely a then y is very one and z is one",
    ))
    .unwrap();
    assert!(close(
        f.eval(&[0.3])[0] / (1.0 - f.eval(&[0.3])[0]),
        0.18 * 0.18
    ));
}

#[test]
fn literals_and_chains() {
    let h = Hedges::new(&[Hedge::Not, Hedge::Very]);
    assert_eq!(Literal::hedged(2, h), Literal::Hedged(2, h));
    assert_eq!(Literal::hedged(2, Hedges::NONE), Literal::Is(2));
    assert_eq!(core::mem::size_of::<Literal>(), 4);
}

#[cfg(feature = "fixed")]
#[test]
fn q16_agrees_with_f64() {
    use fuzzy_core::fis::FisEngine;
    use fuzzy_core::{DefaultMath, Q16, Sugeno};
    let text = fll("if x is not extremely a then y is very one and z is seldom one");
    let f = F::parse_fll(&text).unwrap();
    let FisEngine::Sugeno(e) = &f.engine else {
        panic!("a Sugeno engine")
    };
    let q = Sugeno::<Q16, 1, 2, 4, 4, _, DefaultMath>::try_quantize(e).unwrap();
    for x in XS {
        let a = f.eval(&[x]);
        let b = q.eval(&[Q16::from_f64(x)]).map(Q16::to_f64);
        for (a, b) in a.iter().zip(b) {
            assert!((a - b).abs() < 1e-3, "at {x}: {a} in f64, {b} in Q16");
        }
    }
}

/// In a Mamdani engine too, a consequent's hedges act on the rule's strength: with one
/// proposition, `x is very a then y is b` and `x is a then y is very b` are the same engine,
/// under max aggregation (one set per term) and sum aggregation (one set per rule).
#[test]
fn mamdani_consequent_hedges_act_on_the_strength() {
    let mamdani = |aggregation: &str, rule: &str| {
        format!(
            "Engine: m
InputVariable: x
  range: 0.000 1.000
  term: a Triangle 0.000 1.000 2.000
  term: b Triangle -1.000 0.000 1.000
OutputVariable: y
  range: 0.000 1.000
  aggregation: {aggregation}
  defuzzifier: Centroid 1001
  default: nan
  term: lo Triangle 0.000 0.250 0.500
  term: hi Triangle 0.500 0.750 1.000
RuleBlock: 
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  {rule}
  rule: if x is b then y is lo
"
        )
    };
    type M = Fis<f64, 1, 1, 4, 4>;
    for aggregation in ["Maximum", "AlgebraicSum"] {
        for hedge in ["very", "extremely", "somewhat", "seldom"] {
            let a = M::parse_fll(&mamdani(
                aggregation,
                &format!("rule: if x is {hedge} a then y is hi"),
            ))
            .unwrap();
            let b = M::parse_fll(&mamdani(
                aggregation,
                &format!("rule: if x is a then y is {hedge} hi"),
            ))
            .unwrap();
            let plain =
                M::parse_fll(&mamdani(aggregation, "rule: if x is a then y is hi")).unwrap();
            for x in XS {
                assert_eq!(a.eval(&[x]), b.eval(&[x]), "{aggregation}, {hedge} at {x}");
            }
            assert_ne!(a.eval(&[0.3]), plain.eval(&[0.3]), "{aggregation}, {hedge}");
        }
    }
}

/// A hedged literal has one form: a chain that `Hedges::new` makes, with a hedge other than
/// `not` alone (an engine built by hand, or deserialized, is checked).
#[test]
fn an_engine_refuses_hedged_literals_in_another_form() {
    use fuzzy_core::{Mamdani, Options, Rule, Term, Variable};
    let engine = |lit: Literal| {
        let x = Variable::new(
            "x",
            0.0,
            1.0,
            [Term::new("a", fuzzy_core::Mf::triangle(0.0, 1.0, 2.0))],
        );
        let y = Variable::new(
            "y",
            0.0,
            1.0,
            [Term::new("b", fuzzy_core::Mf::triangle(0.0, 0.5, 1.0))],
        );
        Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [x],
            [y],
            [Rule::new([lit], [Literal::Is(0)])],
            fuzzy_core::Ops {
                and: fuzzy_core::Min,
                or: fuzzy_core::Max,
                imp: fuzzy_core::Min,
                agg: fuzzy_core::Max,
            },
            Options::exact(),
        )
        .map(|_| ())
        .map_err(|e| e.kind)
    };
    assert_eq!(
        engine(Literal::Hedged(0, Hedges::NONE)),
        Err(ErrorKind::BadHedges)
    );
    let not = Hedges::new(&[Hedge::Not]);
    assert_eq!(engine(Literal::Hedged(0, not)), Err(ErrorKind::BadHedges));
    assert_eq!(Literal::hedged(0, not), Literal::Not(0));
    assert_eq!(
        engine(Literal::hedged(0, Hedges::new(&[Hedge::Very]))),
        Ok(())
    );
    #[cfg(feature = "serde")]
    {
        // Bits no chain has (a 0 group below a hedge, a code past 5): refused when built.
        for bits in [67u16, 6, 0b111_010] {
            let h: Hedges = serde_json::from_str(&bits.to_string()).unwrap();
            assert!(!h.is_valid(), "{bits}");
            assert_eq!(
                engine(Literal::Hedged(0, h)),
                Err(ErrorKind::BadHedges),
                "{bits}"
            );
        }
    }
}
