//! Rule-surface monotonicity of the paper's controller and of random monotone rule bases.

use fuzzy_core::monotone::{Direction, check_rule_table, check_surface};
use fuzzy_core::{
    AggMethod, AndMethod, Defuzz, ImpMethod, Mamdani, Mf, Ops, Options, OrMethod, Term, Variable,
    grid,
};
use fuzzydrive::controllers::{ANGLE_ERROR, DISTANCE, LEFT, PAPER, PAPER_MONOTONE, RIGHT, SEED};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestError, TestRng, TestRunner};

const PI: f64 = std::f64::consts::PI;

/// The directions Tables II and III imply, derived from the tables by the static check and
/// compared with what a go-to-goal controller needs: the right wheel speeds up as the goal
/// moves to the left (angle error grows), the left wheel slows down, and both slow down as the
/// goal comes nearer.
#[test]
fn tables_ii_and_iii_are_monotone() {
    let expect = [
        (RIGHT, ANGLE_ERROR, Direction::NonDecreasing),
        (LEFT, ANGLE_ERROR, Direction::NonIncreasing),
        (RIGHT, DISTANCE, Direction::NonDecreasing),
        (LEFT, DISTANCE, Direction::NonDecreasing),
    ];
    for engine in [&PAPER, &SEED] {
        for (output, input, direction) in expect {
            let mut offending = Vec::new();
            let report =
                check_rule_table(engine, output, input, None, |a, b| offending.push((a, b)));
            assert_eq!(report.direction, direction, "output {output} input {input}");
            assert!(report.is_monotone(), "offending rule pairs: {offending:?}");
            assert_eq!(report.pairs, 9, "3 rows × 3 pairs per row");
        }
    }
}

/// The static check reports an offending pair when one cell breaks the order.
#[test]
fn static_check_names_offending_rules() {
    let mut rules: [_; 9] = PAPER.rules().try_into().unwrap();
    // Rule 5 is row Z (angle), column Z (distance): right wheel S. Make it F: then going from
    // distance Z (rule 5, F) to distance M (rule 4, M) the right wheel slows down.
    let r5 = rules[5];
    rules[5] = fuzzy_core::Rule::new(
        *r5.antecedent(),
        [fuzzy_core::Literal::Is(2), r5.consequent()[1]],
    );
    let engine = Mamdani::<f64, 2, 2, 3, 9>::try_new(
        [PAPER.inputs()[0], PAPER.inputs()[1]],
        [PAPER.outputs()[0], PAPER.outputs()[1]],
        rules,
        *PAPER.ops(),
        PAPER.options(),
    )
    .unwrap();
    let mut offending = Vec::new();
    let report = check_rule_table(&engine, RIGHT, DISTANCE, None, |a, b| {
        offending.push((a, b))
    });
    assert_eq!(report.direction, Direction::Mixed);
    assert_eq!(offending, [(4, 5)]);
    assert_eq!(report.first_violation, Some((4, 5)));
}

/// Min–max inference with the centroid is not monotone everywhere even though the tables are
/// (Van Broekhoven & De Baets 2009): the surface check finds where and by how much, and each
/// reported step is a real one. The figures are the README's ("What the checks found"), to
/// the digits it prints: the test fails if a step disappears, grows, shrinks or moves. The
/// monotone configuration has none beyond rounding.
#[test]
fn paper_controller_surface() {
    // (name, output, input, direction, README: worst step (rad/s) ± half its last digit,
    // from (angle, distance), to).
    let cases = [
        (
            "right vs angle",
            RIGHT,
            ANGLE_ERROR,
            Direction::NonDecreasing,
            (1.05, 0.005),
            [-0.189, 0.1],
            -0.168,
        ),
        (
            "left vs angle",
            LEFT,
            ANGLE_ERROR,
            Direction::NonIncreasing,
            (1.05, 0.005),
            [0.168, 0.1],
            0.189,
        ),
        (
            "right vs distance",
            RIGHT,
            DISTANCE,
            Direction::NonDecreasing,
            (0.078, 0.0005),
            [PI / 2.0, 0.5],
            0.6,
        ),
        (
            "left vs distance",
            LEFT,
            DISTANCE,
            Direction::NonDecreasing,
            (0.012, 0.0005),
            [-PI, 4.9],
            5.0,
        ),
    ];
    for (name, output, input, direction, (worst, margin), at, to) in cases {
        let r = check_surface(&PAPER, output, input, direction, 301);
        println!(
            "PAPER {name}: worst step against {direction:?} = {:.4} rad/s from (angle {:.4}, distance {:.4}) to {:.4} ({} steps)",
            r.worst, r.at[0], r.at[1], r.to, r.steps
        );
        let mut after = r.at;
        after[input] = r.to;
        let step = PAPER.eval(&after)[output] - PAPER.eval(&r.at)[output];
        let against = if direction == Direction::NonDecreasing {
            -step
        } else {
            step
        };
        assert!(
            (against.max(0.0) - r.worst).abs() < 1e-12,
            "{name}: reported {} found {against}",
            r.worst
        );
        assert!(
            (r.worst - worst).abs() <= margin,
            "{name}: worst step {} rad/s, the README says {worst}",
            r.worst
        );
        // The 301-point grid's spacing is 0.021 rad and 0.1 m; the README rounds to 1e-3.
        let near = |x: f64, y: f64| (x - y).abs() < 1e-3;
        assert!(
            near(r.at[0], at[0]) && near(r.at[1], at[1]) && near(r.to, to),
            "{name}: from {:?} to {}, the README says from {at:?} to {to}",
            r.at,
            r.to
        );
        let m = check_surface(&PAPER_MONOTONE, output, input, direction, 301);
        println!("PAPER_MONOTONE {name}: worst {:.2e}", m.worst);
        // Rounding only (measured ≤ 2.2e-15; the README says below 1e-14).
        assert!(m.is_monotone(1e-14), "{name}: {m:?}");
    }
}

/// A random search for a pair of points where the paper's controller goes against a direction
/// of its tables; proptest shrinks what it finds to a minimal counter-example (printed), which
/// the test checks is genuine. The search is seeded (proptest's deterministic generator), so
/// it finds the same pair every run; the test fails if it finds none. The README's example
/// of that weakness is checked on its own too.
#[test]
fn paper_controller_counterexample() {
    let rises = |a: f64, da: f64, d: f64| {
        let (base, turned) = (PAPER.eval(&[a, d]), PAPER.eval(&[(a + da).min(PI), d]));
        turned[RIGHT] >= base[RIGHT] - 1e-9 && turned[LEFT] <= base[LEFT] + 1e-9
    };
    // The README: "turning a little off course (angle 0 → 0.17 rad at 18.6 m) slows the right
    // wheel".
    let (base, turned) = (PAPER.eval(&[0.0, 18.6]), PAPER.eval(&[0.17, 18.6]));
    assert!(turned[RIGHT] < base[RIGHT], "{base:?} → {turned:?}");

    let config = Config {
        cases: 20_000,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(config.rng_algorithm);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let strategy = (-PI..=PI, 0.0f64..0.5, 0.0f64..30.0);
    match runner.run(&strategy, |(a, da, d)| {
        prop_assert!(rises(a, da, d));
        Ok(())
    }) {
        Err(TestError::Fail(_, (a, da, d))) => {
            println!(
                "PAPER is not monotone in angle error: from ({a}, {d}) to ({}, {d})",
                a + da
            );
            assert!(!rises(a, da, d));
            // The README's figures: from angle 0 to 0.12 rad at 9.4 m.
            assert!(
                a.abs() < 1e-3 && (a + da - 0.12).abs() < 5e-3 && (d - 9.4).abs() < 5e-2,
                "the README says from (0, 9.4) to (0.12, 9.4)"
            );
        }
        other => panic!("expected a counter-example in 20 000 random pairs, got {other:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5000))]

    /// The monotone configuration: right wheel non-decreasing in angle error, left wheel
    /// non-increasing, both non-increasing as the distance shrinks, at any pair of points.
    #[test]
    fn monotone_configuration_is_monotone(
        a in -PI..=PI, da in 0.0f64..1.0, d in 0.0f64..30.0, dd in 0.0f64..5.0,
    ) {
        let tol = 1e-9;
        let base = PAPER_MONOTONE.eval(&[a, d]);
        let turned = PAPER_MONOTONE.eval(&[(a + da).min(PI), d]);
        prop_assert!(turned[RIGHT] >= base[RIGHT] - tol, "{base:?} → {turned:?}");
        prop_assert!(turned[LEFT] <= base[LEFT] + tol, "{base:?} → {turned:?}");
        let farther = PAPER_MONOTONE.eval(&[a, d + dd]);
        prop_assert!(farther[RIGHT] >= base[RIGHT] - tol && farther[LEFT] >= base[LEFT] - tol);
    }
}

/// A random monotone rule base: two inputs with random strong triangular partitions, one output
/// with three equal-area sets at random ordered centres, a table non-decreasing along both
/// inputs, and the given operators.
#[derive(Clone, Debug)]
struct Monotone {
    peaks: [f64; 2],
    centres: [f64; 2],
    slope: (u8, u8, u8),
}

type Runtime = Mamdani<f64, 2, 1, 3, 9, Ops<AndMethod, OrMethod, ImpMethod, AggMethod>>;

fn monotone_case() -> impl Strategy<Value = Monotone> {
    (
        0.05f64..0.95,
        0.05f64..0.95,
        0.5f64..5.0,
        0.5f64..5.0,
        0u8..3,
        0u8..3,
        0u8..2,
    )
        .prop_map(|(p0, p1, g1, g2, a, b, c)| Monotone {
            peaks: [p0, p1],
            centres: [g1, g1 + g2],
            slope: (a, b, c),
        })
}

fn engine(m: &Monotone, ops: Ops<AndMethod, OrMethod, ImpMethod, AggMethod>) -> Runtime {
    let strong = |name: &str, p: f64| {
        Variable::new(
            name,
            0.0,
            1.0,
            [
                Term::new("lo", Mf::triangle(0.0, 0.0, p)),
                Term::new("mid", Mf::triangle(0.0, p, 1.0)),
                Term::new("hi", Mf::triangle(p, 1.0, 1.0)),
            ],
        )
    };
    let h = 0.5; // half-width of every output set: equal areas
    let c = [0.0, m.centres[0], m.centres[1]];
    let out = Variable::new(
        "y",
        -h,
        c[2] + h,
        [
            Term::new("a", Mf::triangle(c[0] - h, c[0], c[0] + h)),
            Term::new("b", Mf::triangle(c[1] - h, c[1], c[1] + h)),
            Term::new("c", Mf::triangle(c[2] - h, c[2], c[2] + h)),
        ],
    );
    let (sa, sb, off) = m.slope;
    let mut table = [[0u8; 3]; 3];
    for (r, row) in table.iter_mut().enumerate() {
        for (col, cell) in row.iter_mut().enumerate() {
            *cell = ((sa as usize * r + sb as usize * col + off as usize) / 2).min(2) as u8;
        }
    }
    Runtime::try_new(
        [strong("x", m.peaks[0]), strong("z", m.peaks[1])],
        [out],
        grid(0, [0, 1, 2], 1, [0, 1, 2], [table]),
        ops,
        Options::new(Defuzz::ExactCentroid),
    )
    .expect("valid")
}

/// `f(x + dx, z) ≥ f(x, z)` and `f(x, z + dz) ≥ f(x, z)` for a random monotone rule base.
fn monotone_at(e: &Runtime, x: f64, dx: f64, z: f64, dz: f64) -> bool {
    let f = |x: f64, z: f64| e.eval(&[x.min(1.0), z.min(1.0)])[0];
    let base = f(x, z);
    f(x + dx, z) >= base - 1e-9 && f(x, z + dz) >= base - 1e-9
}

const SUM_PROD: Ops<AndMethod, OrMethod, ImpMethod, AggMethod> = Ops {
    and: AndMethod::Product,
    or: OrMethod::Max,
    imp: ImpMethod::Product,
    agg: AggMethod::Sum,
};
const MIN_MAX: Ops<AndMethod, OrMethod, ImpMethod, AggMethod> = Ops {
    and: AndMethod::Min,
    or: OrMethod::Max,
    imp: ImpMethod::Min,
    agg: AggMethod::Max,
};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// Product AND, product implication, sum aggregation, strong partitions and equal-area
    /// output sets: monotone, always (the centroid is a bilinear interpolation of the table).
    #[test]
    fn sum_product_monotone_tables_give_monotone_surfaces(
        m in monotone_case(), x in 0.0f64..=1.0, dx in 0.0f64..0.5, z in 0.0f64..=1.0, dz in 0.0f64..0.5,
    ) {
        prop_assert!(monotone_at(&engine(&m, SUM_PROD), x, dx, z, dz));
    }
}

/// The same search for min–max inference fails, and proptest shrinks the failure to a minimal
/// counter-example, which this test prints (and checks really is one).
#[test]
fn min_max_counterexample_shrinks() {
    let mut runner = TestRunner::new(Config {
        cases: 5000,
        failure_persistence: None,
        ..Config::default()
    });
    let strategy = (
        monotone_case(),
        0.0f64..=1.0,
        0.0f64..0.5,
        0.0f64..=1.0,
        0.0f64..0.5,
    );
    let result = runner.run(&strategy, |(m, x, dx, z, dz)| {
        prop_assert!(monotone_at(&engine(&m, MIN_MAX), x, dx, z, dz));
        Ok(())
    });
    match result {
        Err(TestError::Fail(_, (m, x, dx, z, dz))) => {
            println!("minimal min–max counter-example: {m:?} at x={x} dx={dx} z={z} dz={dz}");
            assert!(!monotone_at(&engine(&m, MIN_MAX), x, dx, z, dz));
            assert!(
                monotone_at(&engine(&m, SUM_PROD), x, dx, z, dz),
                "sum–product is monotone there"
            );
        }
        other => panic!("expected min–max to break monotonicity somewhere, got {other:?}"),
    }
}
