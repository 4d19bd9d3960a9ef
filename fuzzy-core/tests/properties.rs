//! Property tests of shapes, operators and the engine.
#![allow(
    clippy::float_cmp,
    reason = "laws and MATLAB definitions are checked for exact values"
)]

use fuzzy_core::{
    AggMethod, Aggregation, AndMethod, BoundedDifference, BoundedSum, Defuzz, DrasticProduct,
    DrasticSum, EinsteinProduct, EinsteinSum, HamacherProduct, HamacherSum, ImpMethod, Literal,
    Mamdani, Max, Mf, Min, NilpotentMaximum, NilpotentMinimum, NormalizedSum, Ops, Options,
    OrMethod, ProbOr, Product, Rule, SNorm, Sum, TNorm, Term, Variable,
};
use proptest::prelude::*;

type M = fuzzy_core::DefaultMath;

/// A valid shape of any kind with parameters in [-10, 10].
fn shape() -> impl Strategy<Value = Mf<f64>> {
    let p = || -10.0f64..10.0;
    let sorted = |n: usize| {
        proptest::collection::vec(-10.0f64..10.0, n).prop_map(|mut v| {
            v.sort_by(f64::total_cmp);
            v
        })
    };
    let nz = || prop_oneof![-5.0f64..-0.01, 0.01f64..5.0];
    prop_oneof![
        sorted(3).prop_map(|v| Mf::triangle(v[0], v[1], v[2])),
        sorted(4).prop_map(|v| Mf::trapezoid(v[0], v[1], v[2], v[3])),
        sorted(2).prop_map(|v| Mf::left_shoulder(v[0], v[1])),
        sorted(2).prop_map(|v| Mf::right_shoulder(v[0], v[1])),
        sorted(2).prop_map(|v| Mf::rectangle(v[0], v[1])),
        p().prop_map(Mf::singleton),
        (nz(), p()).prop_map(|(s, c)| Mf::gauss(s, c)),
        (nz(), p(), nz(), p()).prop_map(|(s1, c1, s2, c2)| Mf::gauss2(s1, c1, s2, c2)),
        (nz(), -3.0f64..3.0, p()).prop_map(|(a, b, c)| Mf::bell(a, b, c)),
        (p(), p()).prop_map(|(a, c)| Mf::sigmoid(a, c)),
        (p(), p(), p(), p()).prop_map(|(a, b, c, d)| Mf::diff_sigmoid(a, b, c, d)),
        (p(), p(), p(), p()).prop_map(|(a, b, c, d)| Mf::prod_sigmoid(a, b, c, d)),
        (p(), p(), p(), p()).prop_map(|(a, b, c, d)| Mf::pi(a, b, c, d)),
        (p(), p()).prop_map(|(a, b)| Mf::s(a, b)),
        (p(), p()).prop_map(|(a, b)| Mf::z(a, b)),
        (p(), nz()).prop_map(|(c, w)| Mf::spike(c, w)),
        (p(), 0.01f64..5.0).prop_map(|(c, w)| Mf::cosine(c, w)),
        (p(), p()).prop_map(|(i, e)| Mf::concave(i, e)),
    ]
}

fn any_x() -> impl Strategy<Value = f64> {
    prop_oneof![8 => -20.0f64..20.0, 1 => proptest::num::f64::ANY]
}

fn degree() -> impl Strategy<Value = f64> {
    0.0f64..=1.0
}

/// Every t-norm and every s-norm, as run-time operators.
const T_NORMS: [AndMethod; 7] = [
    AndMethod::Min,
    AndMethod::Product,
    AndMethod::EinsteinProduct,
    AndMethod::HamacherProduct,
    AndMethod::BoundedDifference,
    AndMethod::DrasticProduct,
    AndMethod::NilpotentMinimum,
];
const S_NORMS: [OrMethod; 8] = [
    OrMethod::Max,
    OrMethod::ProbOr,
    OrMethod::BoundedSum,
    OrMethod::EinsteinSum,
    OrMethod::HamacherSum,
    OrMethod::DrasticSum,
    OrMethod::NilpotentMaximum,
    OrMethod::NormalizedSum,
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn membership_is_in_unit_interval(mf in shape(), x in any_x()) {
        let y = mf.eval::<M>(x);
        prop_assert!((0.0..=1.0).contains(&y), "{mf:?} at {x}: {y}");
    }

    /// T-norm laws: commutative, monotone, 1 is neutral, 0 absorbs, bounded by min.
    #[test]
    fn t_norm_laws(a in degree(), b in degree(), c in degree()) {
        for t in T_NORMS {
            prop_assert_eq!(t.and(a, b), t.and(b, a));
            // (Einstein's a·1 / (2 − (a + 1 − a)) may be an ulp off a.)
            prop_assert!((t.and(a, 1.0) - a).abs() <= 1e-16, "{t:?}");
            prop_assert_eq!(t.and(a, 0.0), 0.0);
            prop_assert!(t.and(a, b) <= a.min(b) + 1e-16);
            let tol = if t == AndMethod::HamacherProduct { 1e-13 } else { 1e-15 };
            prop_assert!((t.and(t.and(a, b), c) - t.and(a, t.and(b, c))).abs() < tol, "{t:?}");
            if b <= c { prop_assert!(t.and(a, b) <= t.and(a, c) + 1e-16); }
        }
        // drastic ≤ bounded difference ≤ Einstein ≤ product ≤ Hamacher ≤ min; the nilpotent
        // minimum is 0 or the minimum.
        prop_assert!(DrasticProduct.and(a, b) <= BoundedDifference.and(a, b));
        prop_assert!(BoundedDifference.and(a, b) <= EinsteinProduct.and(a, b) + 1e-16);
        prop_assert!(EinsteinProduct.and(a, b) <= a * b + 1e-16);
        prop_assert!(a * b <= HamacherProduct.and(a, b) + 1e-16);
        let n = NilpotentMinimum.and(a, b);
        prop_assert!(n == 0.0 || n == a.min(b));
        prop_assert_eq!(Min.and(a, b), AndMethod::Min.and(a, b));
        prop_assert_eq!(Product.and(a, b), AndMethod::Product.and(a, b));
        prop_assert_eq!(EinsteinProduct.and(a, b), AndMethod::EinsteinProduct.and(a, b));
    }

    /// S-norm laws: commutative, monotone, 0 is neutral, 1 absorbs, bounded below by max.
    #[test]
    fn s_norm_laws(a in degree(), b in degree(), c in degree()) {
        for s in S_NORMS {
            prop_assert_eq!(s.or(a, b), s.or(b, a));
            prop_assert_eq!(s.or(a, 0.0), a);
            prop_assert!((s.or(a, 1.0) - 1.0).abs() < 1e-15);
            prop_assert!(s.or(a, b) >= a.max(b) - 1e-15);
            prop_assert!(s.or(a, b) <= 1.0 + 1e-15);
            let tol = 1e-15;
            prop_assert!((s.or(s.or(a, b), c) - s.or(a, s.or(b, c))).abs() < tol, "{s:?}");
            if b <= c { prop_assert!(s.or(a, b) <= s.or(a, c) + 1e-15); }
        }
        prop_assert_eq!(Max.or(a, b), OrMethod::Max.or(a, b));
        prop_assert_eq!(ProbOr.or(a, b), OrMethod::ProbOr.or(a, b));
        prop_assert_eq!(BoundedSum.or(a, b), OrMethod::BoundedSum.or(a, b));
        prop_assert_eq!(EinsteinSum.or(a, b), OrMethod::EinsteinSum.or(a, b));
        prop_assert_eq!(NormalizedSum.or(a, b), BoundedSum.or(a, b));
        prop_assert!(DrasticSum.or(a, b) >= BoundedSum.or(a, b));
        prop_assert!(HamacherSum.or(a, b) <= ProbOr.or(a, b) + 1e-15);
        let n = NilpotentMaximum.or(a, b);
        prop_assert!(n == 1.0 || n == a.max(b));
        // The Einstein sum lies between the probabilistic OR and the bounded sum.
        prop_assert!(EinsteinSum.or(a, b) >= ProbOr.or(a, b) - 1e-16);
        prop_assert!(EinsteinSum.or(a, b) <= BoundedSum.or(a, b) + 1e-16);
        prop_assert_eq!(Sum.aggregate(a, b), AggMethod::Sum.aggregate(a, b));
    }
}

/// A rule of one antecedent gets its degree, however small: AND folds from 1 and OR from 0, so
/// 1 and 0 must be neutral exactly (within an ulp), in `f64` and `f32`, below the rounding
/// step of 1 too.
#[test]
fn neutral_elements_hold_for_tiny_degrees() {
    for d in [0.3, 1e-8, 1e-17, 1e-200, f64::MIN_POSITIVE, 5e-324] {
        for t in T_NORMS {
            let y = t.and(1.0, d);
            assert!((y - d).abs() <= d * 1e-15, "{t:?}(1, {d:e}) = {y:e}");
        }
        for o in S_NORMS {
            assert_eq!(o.or(0.0, d), d, "{o:?}(0, {d:e})");
        }
    }
    for d in [0.3f32, 1e-8, 1e-30, f32::MIN_POSITIVE, 1e-45] {
        for t in T_NORMS {
            let y: f32 = t.and(1.0, d);
            assert!((y - d).abs() <= d * 1e-6, "{t:?}(1, {d:e}) = {y:e} (f32)");
        }
        for o in S_NORMS {
            assert_eq!(o.or(0.0f32, d), d, "{o:?}(0, {d:e}) (f32)");
        }
    }
}

/// A random 2-input, 1-output engine over sorted triangular partitions, with run-time
/// operators so one strategy covers every combination.
type Engine = Mamdani<f64, 2, 1, 3, 9, Ops<AndMethod, OrMethod, ImpMethod, AggMethod>>;

fn partition(lo: f64, hi: f64, cuts: &[f64]) -> [Term<f64>; 3] {
    let (a, b) = (
        lo + (hi - lo) * cuts[0].min(cuts[1]),
        lo + (hi - lo) * cuts[0].max(cuts[1]),
    );
    [
        Term::new("lo", Mf::triangle(lo, lo, b)),
        Term::new("mid", Mf::triangle(lo, a, hi)),
        Term::new("hi", Mf::triangle(a, hi, hi)),
    ]
}

#[derive(Debug, Clone)]
struct Case {
    cuts: Vec<f64>,
    rules: Vec<(u8, u8, u8, bool, f64)>,
    imp: ImpMethod,
    agg: AggMethod,
    and: AndMethod,
    exact: bool,
}

fn case() -> impl Strategy<Value = Case> {
    (
        proptest::collection::vec(0.05f64..0.95, 6),
        proptest::collection::vec((0u8..3, 0u8..3, 0u8..3, any::<bool>(), 0.05f64..=1.0), 9),
        prop_oneof![Just(ImpMethod::Min), Just(ImpMethod::Product)],
        prop_oneof![
            Just(AggMethod::Max),
            Just(AggMethod::Sum),
            Just(AggMethod::ProbOr)
        ],
        prop_oneof![Just(AndMethod::Min), Just(AndMethod::Product)],
        any::<bool>(),
    )
        .prop_map(|(cuts, rules, imp, agg, and, exact)| Case {
            cuts,
            rules,
            imp,
            agg,
            and,
            exact,
        })
}

fn build(c: &Case, order: &[usize]) -> Engine {
    let x = Variable::new("x", 0.0, 1.0, partition(0.0, 1.0, &c.cuts[0..2]));
    let y = Variable::new("y", -1.0, 1.0, partition(-1.0, 1.0, &c.cuts[2..4]));
    let z = Variable::new("z", 0.0, 10.0, partition(0.0, 10.0, &c.cuts[4..6]));
    let mut rules = [Rule::new([Literal::Any; 2], [Literal::Any]); 9];
    for (slot, &i) in rules.iter_mut().zip(order) {
        let (a, b, out, neg, w) = c.rules[i];
        let lit = if neg {
            Literal::Not(out)
        } else {
            Literal::Is(out)
        };
        *slot = Rule::new([Literal::Is(a), Literal::Is(b)], [lit]).with_weight(w);
    }
    let defuzz = if c.exact {
        Defuzz::ExactCentroid
    } else {
        Defuzz::MATLAB
    };
    Engine::try_new(
        [x, y],
        [z],
        rules,
        Ops {
            and: c.and,
            or: OrMethod::Max,
            imp: c.imp,
            agg: c.agg,
        },
        Options::new(defuzz),
    )
    .expect("valid by construction")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    /// The centroid lies in the output range and does not depend on the order of the rules.
    #[test]
    fn centroid_in_range_and_rule_order_free(
        c in case(),
        perm in Just((0..9).collect::<Vec<usize>>()).prop_shuffle(),
        xs in proptest::collection::vec((0.0f64..=1.0, -1.0f64..=1.0), 8),
    ) {
        let a = build(&c, &(0..9).collect::<Vec<_>>());
        let b = build(&c, &perm);
        for (x, y) in xs {
            let (oa, ob) = (a.eval(&[x, y])[0], b.eval(&[x, y])[0]);
            prop_assert!((0.0..=10.0).contains(&oa), "{oa}");
            prop_assert!((oa - ob).abs() <= 1e-9, "order changed the output: {oa} vs {ob}");
        }
    }
}
