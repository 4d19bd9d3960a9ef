//! Chained systems (feature `chained`): random rules with links on outputs' terms against a
//! reference written from fuzzylite 6.0's algorithm (`General::activate` fires the rules in
//! order; an output's term in an antecedent is `Aggregated::activationDegree`, the
//! aggregation of the strengths of the earlier rules that fired with that term), in Mamdani
//! and Sugeno engines; the FLL text of each reads back as the same engine, and outputs stay
//! finite.
#![cfg(feature = "chained")]
#![expect(
    clippy::float_cmp,
    reason = "min and max give the same bits in any order"
)]

use fuzzy_core::fis::{Fis, FisEngine, FisMamdani, FisSugeno, Format};
use fuzzy_core::{
    AggMethod, AndMethod, AndOr, Connective, Crisp, ImpMethod, Literal, Mf, Ops, Options, OrMethod,
    Rule, SugenoOptions, SugenoOutput, SugenoTerm, Term, Variable,
};
use proptest::prelude::*;

const NR: usize = 6;
type F = Fis<f64, 1, 2, 3, NR>;

fn terms(lo: f64, hi: f64) -> [Term<f64>; 3] {
    let (d, m) = ((hi - lo) / 2.0, (hi + lo) / 2.0);
    [
        Term::new("a", Mf::triangle(lo - d, lo, m)),
        Term::new("b", Mf::triangle(lo, m, hi)),
        Term::new("c", Mf::triangle(m, hi, hi + d)),
    ]
}

/// A literal from a code: 0 any, 1 is, 2 not; `t` the term.
fn lit(code: u8, t: u8) -> Literal {
    match code {
        1 => Literal::Is(t),
        2 => Literal::Not(t),
        _ => Literal::Any,
    }
}

type RuleSpec = ((u8, u8), [(u8, u8); 2], [(u8, u8); 2], bool, f64);

fn rules(spec: &[RuleSpec], sugeno: bool) -> [Rule<f64, 1, 2>; NR] {
    std::array::from_fn(|r| {
        let (a, c, l, or, w) = spec[r];
        // A Sugeno consequent cannot be negated; every rule concludes something.
        let mut cons = c.map(|(k, t)| lit(if sugeno && k == 2 { 1 } else { k }, t));
        if cons.iter().all(|l| *l == Literal::Any) {
            cons[r % 2] = Literal::Is(0);
        }
        let rule = Rule::new([lit(a.0, a.1)], cons)
            .with_links(l.map(|(k, t)| lit(k, t)))
            .with_weight(w);
        if or {
            rule.with_connective(Connective::Or)
        } else {
            rule
        }
    })
}

fn engine(spec: &[RuleSpec], sugeno: bool) -> F {
    let x = Variable::new("x", 0.0, 1.0, terms(0.0, 1.0));
    let ops = (AndMethod::Min, OrMethod::Max);
    let engine = if sugeno {
        let out = |name| {
            SugenoOutput::new(
                name,
                0.0,
                1.0,
                [
                    SugenoTerm::new("a", Crisp::Constant(0.0)),
                    SugenoTerm::new("b", Crisp::Constant(0.5)),
                    SugenoTerm::new("c", Crisp::Constant(1.0)),
                ],
            )
        };
        FisEngine::Sugeno(
            FisSugeno::<f64, 1, 2, 3, NR>::try_new(
                [x],
                [out("y"), out("z")],
                rules(spec, true),
                AndOr {
                    and: ops.0,
                    or: ops.1,
                },
                SugenoOptions::matlab(),
            )
            .unwrap(),
        )
    } else {
        FisEngine::Mamdani(
            FisMamdani::<f64, 1, 2, 3, NR>::try_new(
                [x],
                [
                    Variable::new("y", 0.0, 1.0, terms(0.0, 1.0)),
                    Variable::new("z", 0.0, 1.0, terms(0.0, 1.0)),
                ],
                rules(spec, false),
                Ops {
                    and: ops.0,
                    or: ops.1,
                    imp: ImpMethod::Min,
                    agg: AggMethod::Max,
                },
                Options::matlab(),
            )
            .unwrap(),
        )
    };
    Fis {
        name: fuzzy_core::Name::try_new("chain").unwrap(),
        engine,
    }
}

/// fuzzylite's strengths, rule by rule: inputs and links joined by min (AND) or max (OR), the
/// weight, and each link the max (Mamdani's aggregation here) or sum (Sugeno's, at most 1) of
/// the earlier rules' strengths above 0 that conclude the term (a rule concluding its
/// complement, MATLAB's `not`, does not: this library's reading, not fuzzylite's).
fn reference(f: &F, x: f64, sugeno: bool) -> Vec<f64> {
    let rules = f.rules();
    let mu = |t: u8| {
        f.inputs()[0].terms()[usize::from(t)]
            .mf
            .eval::<fuzzy_core::NoMath>(x)
    };
    let mut w: Vec<f64> = Vec::new();
    for rule in rules {
        let mut degrees = Vec::new();
        match rule.antecedent()[0] {
            Literal::Is(t) => degrees.push(mu(t)),
            Literal::Not(t) => degrees.push(1.0 - mu(t)),
            _ => {}
        }
        for (o, link) in rule.links().iter().enumerate() {
            let t = match *link {
                Literal::Is(t) | Literal::Not(t) => t,
                _ => continue,
            };
            let mut act = 0.0;
            for (earlier, &we) in rules.iter().zip(&w) {
                if we > 0.0 && earlier.consequent()[o] == Literal::Is(t) {
                    act = if sugeno { act + we } else { f64::max(act, we) };
                }
            }
            // (An activation above 1, a Sugeno sum, counts as 1: `Rule::with_links`.)
            let act = f64::min(act, 1.0);
            degrees.push(if matches!(link, Literal::Not(_)) {
                1.0 - act
            } else {
                act
            });
        }
        let d = match rule.connective() {
            Connective::And => degrees.iter().fold(1.0, |a, &d| f64::min(a, d)),
            Connective::Or => degrees.iter().fold(0.0, |a, &d| f64::max(a, d)),
        };
        w.push(if rule.weight() == 1.0 {
            d
        } else {
            d * rule.weight()
        });
    }
    w
}

fn rule_spec() -> impl Strategy<Value = RuleSpec> {
    let l = || (0u8..3, 0u8..3);
    let weight = prop_oneof![Just(1.0), 0.0f64..=1.0];
    (l(), [l(), l()], [l(), l()], any::<bool>(), weight)
}

proptest! {
    #[test]
    fn links_are_fuzzylites_activation_degrees(
        spec in prop::collection::vec(rule_spec(), NR),
        sugeno in any::<bool>(),
        xs in prop::collection::vec(-0.2f64..1.2, 8),
    ) {
        let f = engine(&spec, sugeno);
        for &x in &xs {
            let inf = f.infer(&[x]);
            prop_assert_eq!(&inf.strengths[..], &reference(&f, x, sugeno)[..], "at {}", x);
            prop_assert!(inf.outputs.iter().all(|v| v.is_finite()));
        }
        // Written as FLL and read back: the same engine, rules, links and all.
        let mut text = String::new();
        f.write_as(Format::Fll, &mut text).unwrap();
        let back = F::parse_fll(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        // (FLL gives the engine fuzzylite's firing floor; the rules are what they were, but
        // for the connective of a rule of one proposition, which FLL does not write.)
        let mut again = String::new();
        back.write_as(Format::Fll, &mut again).unwrap();
        prop_assert_eq!(&again, &text);
        for (b, r) in back.rules().iter().zip(f.rules()) {
            let single = r.antecedent().iter().chain(r.links()).filter(|l| **l != Literal::Any).count() <= 1;
            let r = if single { r.with_connective(b.connective()) } else { *r };
            prop_assert_eq!(b, &r, "{}", text);
        }
        // `.fis` holds a system only without links.
        let linked = f.rules().iter().any(|r| r.links().iter().any(|l| *l != Literal::Any));
        prop_assert_eq!(f.writable_as(Format::Fis), !linked);
    }
}
