//! Q16.16 fixed point against `f64`: the paper's controller on a dense grid, every operator and
//! defuzzifier, the Sugeno weighted average, and no panic for any input bit pattern.
//!
//! Run with `--nocapture` to see the measured errors. Each limit is a small margin over the
//! figure the root README states ("Fixed point"), so that a regression fails: see the
//! constants below.

use fuzzy_core::{
    AndOr, Crisp, Defuzz, Engine, Literal, Mamdani, Max, Mf, Min, NoMath, Ops, Options, ProbOr,
    Product, Q16, Rule, Status, Sugeno, SugenoOptions, SugenoOutput, SugenoTerm, Sum, Term,
    Variable,
};
use fuzzydrive::controllers::{PAPER, PaperController, SEED};
use fuzzydrive::fixed_point::{PAPER_Q16, PAPER_Q16_SAMPLED};
use proptest::prelude::*;

/// One Q16 step, 2⁻¹⁶.
const ULP: f64 = 1.0 / 65536.0;

/// `PAPER_Q16` vs `PAPER` and `PAPER_Q16_SAMPLED` vs its `f64` twin on the 134 × 134 grid:
/// README 2.1e-3 rad/s (measured 2.107e-3 exact, 2.022e-3 101-point; the design target was
/// 1e-3 of the 12.5 rad/s range, 1.25e-2). A grid's figure depends on how near a point falls
/// to the worst place (402 × 402: 1.705e-3; 200 × 200: 2.0e-4), which
/// [`PAPER_ANYWHERE_MAX`] bounds.
const PAPER_GRID_MAX: f64 = 2.1e-3 + 3.0 * ULP;
/// The same with the `f64` controller on unrounded inputs: README 6.1e-4 (measured 6.055e-4).
const PAPER_INPUT_ROUNDING_MAX: f64 = 6.1e-4 + 3.0 * ULP;
/// `PAPER_Q16` vs `PAPER` anywhere (same rounded inputs, away from the shoulder jumps): README
/// 3.3e-3 rad/s, next to the rounded vertex of the angle-Zero set (measured 3.314e-3 at angle
/// Q16(0.2) = 0.19999695, distance 1.1e-4 m, by a search of every Q16 input within 4 steps of
/// a set vertex; the grids miss it).
const PAPER_ANYWHERE_MAX: f64 = 3.5e-3;
/// `seed.fis`, every implication × aggregation, exact centroid (122 × 122 grid): README
/// ≤ 2.5e-4 (measured 2.457e-4, min/probor).
const SEED_EXACT_MAX: f64 = 2.5e-4 + 3.0 * ULP;
/// The same, 101-point centroid (30 × 30 grid): README ≤ 1.25e-4 (measured 1.245e-4,
/// min/probor).
const SEED_CENTROID_MAX: f64 = 1.25e-4 + 3.0 * ULP;
/// The same, bisector: README 6.1e-6 (measured 6.104e-6 everywhere: 0.4 of a Q16 step).
const SEED_BISECTOR_MAX: f64 = 9e-6;
/// The same, mean/smallest/largest of maximum, 99th percentile: README 6.1e-4 (measured
/// 6.073e-4, mom with min implication).
const SEED_MAXIMUM_P99: f64 = 6.1e-4 + 3.0 * ULP;
/// The same, largest error of the maximum-based methods: README 0.1, one sample, where
/// samples tie for the maximum in one type and not the other (measured 0.1 on this grid; up to
/// 0.4, four samples, on a 122 × 122 grid).
const SEED_MAXIMUM_MAX: f64 = 0.1 + 3.0 * ULP;
/// Output range [0, 20000]: README 5.5e-2 (measured 5.535e-2).
const WIDE_RANGE_MAX: f64 = 5.8e-2;
/// Sugeno, zero and first order, weighted average and sum: README ≤ 5.3e-4 (measured
/// 5.252e-4, zero order, weighted average).
const SUGENO_MAX: f64 = 5.3e-4 + 3.0 * ULP;

/// Largest |Q16 − f64| over an `n` × `n` grid that extends 10 % beyond each input range; the
/// `f64` engine sees the same (rounded) inputs as the Q16 one.
///
/// `n` must be odd and not a multiple of 3: then no grid point falls on a range end or the
/// middle of a range. There the controllers' shoulder sets (`trimf(a, a, b)`) jump from 0 to 1,
/// and rounding the set's vertex to Q16 moves the jump by up to 2⁻¹⁷, so on that measure-zero
/// set of inputs the two engines disagree by a whole rule (tested separately below).
fn grid_error(f: &impl Engine<2, 2, Num = f64>, q: &impl Engine<2, 2, Num = Q16>, n: u32) -> f64 {
    grid_errors(f, q, n).into_iter().fold(0.0, f64::max)
}

/// |Q16 − f64| at every point and output of the grid of [`grid_error`]; checks on the way
/// that both engines' outputs are finite and inside the output range (one evaluation of each
/// engine per point serves both checks).
fn grid_errors(
    f: &impl Engine<2, 2, Num = f64>,
    q: &impl Engine<2, 2, Num = Q16>,
    n: u32,
) -> Vec<f64> {
    let range = |i: usize| {
        let (lo, hi) = f.input_range(i).unwrap();
        let m = 0.1 * (hi - lo);
        (lo - m, hi + m)
    };
    assert!(n % 2 == 1 && n % 3 != 0, "see the doc comment");
    let ((a0, a1), (d0, d1)) = (range(0), range(1));
    let out_f = [f.output_range(0).unwrap(), f.output_range(1).unwrap()];
    let out_q = [q.output_range(0).unwrap(), q.output_range(1).unwrap()];
    let mut errors = Vec::with_capacity(2 * (n as usize + 1).pow(2));
    for i in 0..=n {
        for j in 0..=n {
            let a = Q16::from_f64(a0 + (a1 - a0) * f64::from(i) / f64::from(n));
            let d = Q16::from_f64(d0 + (d1 - d0) * f64::from(j) / f64::from(n));
            let yq = q.eval(&[a, d]);
            let yf = f.eval(&[a.to_f64(), d.to_f64()]);
            for (o, (yq, yf)) in yq.iter().zip(yf).enumerate() {
                let ((lo, hi), (lo_q, hi_q)) = (out_f[o], out_q[o]);
                assert!(
                    yf.is_finite() && yf >= lo && yf <= hi,
                    "f64 output {o} at ({a}, {d}): {yf}"
                );
                assert!(
                    *yq >= lo_q && *yq <= hi_q,
                    "Q16 output {o} at ({a}, {d}): {yq}"
                );
                errors.push((yq.to_f64() - yf).abs());
            }
        }
    }
    errors
}

fn output_range<T: Copy, const NT: usize>(v: &Variable<T, NT>) -> (T, T) {
    v.range()
}

///
/// A 134 × 134 grid, exact and 101-point centroid (the worst place for both, which no grid
/// need hit, is checked by the next test).
#[test]
fn paper_controller_on_a_grid() {
    let (lo, hi) = output_range(&PAPER.outputs()[0]);
    let range = hi - lo;
    let exact = grid_error(&PAPER, &PAPER_Q16, 133);
    let sampled_f64 = PAPER.with_options(Options {
        defuzz: Defuzz::MATLAB,
        ..PAPER.options()
    });
    let sampled = grid_error(&sampled_f64, &PAPER_Q16_SAMPLED, 133);
    println!(
        "paper controller, 134 x 134 grid: max |Q16 - f64| exact {exact:.3e} rad/s ({:.1e} of \
         the range), 101-point centroid {sampled:.3e} rad/s ({:.1e} of the range)",
        exact / range,
        sampled / range
    );
    assert!(exact <= PAPER_GRID_MAX, "{exact}");
    assert!(sampled <= PAPER_GRID_MAX, "{sampled}");
}

/// The worst place the grids miss: within a few Q16 steps of the vertices of the angle sets
/// (where the rounded vertex and the `f64` one disagree on a degree of 2⁻¹⁶ / 0.2), at every
/// distance of a fine grid (denser near the goal), the same rounded inputs for both engines;
/// exact and 101-point centroid.
#[test]
fn paper_controller_next_to_the_angle_vertices() {
    fn worst(
        f: &impl Engine<2, 2, Num = f64>,
        q: &impl Engine<2, 2, Num = Q16>,
    ) -> (f64, f64, f64) {
        let mut worst = (0.0_f64, 0.0, 0.0);
        for v in [-0.2, 0.0, 0.2] {
            let bits = Q16::from_f64(v).to_bits();
            for k in -2..=2 {
                let a = Q16::from_bits(bits + k);
                for j in 1..=400 {
                    let d = Q16::from_f64(f64::from(j) * f64::from(j) / 4_000.0);
                    let (yq, yf) = (q.eval(&[a, d]), f.eval(&[a.to_f64(), d.to_f64()]));
                    for (yq, yf) in yq.iter().zip(yf) {
                        let err = (yq.to_f64() - yf).abs();
                        if err > worst.0 {
                            worst = (err, a.to_f64(), d.to_f64());
                        }
                    }
                }
            }
        }
        worst
    }
    let sampled_f64 = PAPER.with_options(Options {
        defuzz: Defuzz::MATLAB,
        ..PAPER.options()
    });
    for (name, worst) in [
        ("exact", worst(&PAPER, &PAPER_Q16)),
        ("101-point", worst(&sampled_f64, &PAPER_Q16_SAMPLED)),
    ] {
        println!(
            "paper controller next to the angle vertices, {name} centroid: max error {:.3e} \
             rad/s at ({}, {})",
            worst.0, worst.1, worst.2
        );
        assert!(worst.0 <= PAPER_ANYWHERE_MAX, "{name}: {worst:?}");
        // The README's figure is this one: if the worst place moves away, say so there.
        assert!(worst.0 >= 3.2e-3, "{name}: {worst:?}");
    }
}

/// Inputs not pre-rounded: the f64 controller on the exact grid values; the difference then
/// includes the input quantisation (≤ 2⁻¹⁷ per input).
#[test]
fn paper_controller_with_input_rounding() {
    let mut worst: f64 = 0.0;
    let n = 200;
    for i in 0..=n {
        for j in 0..=n {
            let a = -3.5 + 7.0 * f64::from(i) / f64::from(n);
            let d = -1.0 + 35.0 * f64::from(j) / f64::from(n);
            let yq = PAPER_Q16.eval(&[Q16::from_f64(a), Q16::from_f64(d)]);
            let yf = PAPER.eval(&[a, d]);
            for (yq, yf) in yq.iter().zip(yf) {
                worst = worst.max((yq.to_f64() - yf).abs());
            }
        }
    }
    println!("paper controller, inputs rounded to Q16: max error {worst:.3e} rad/s");
    assert!(worst <= PAPER_INPUT_ROUNDING_MAX, "{worst}");
}

/// Every implication × aggregation pair, exact and sampled (all five sampled methods), on the
/// `seed.fis` controller: outputs in range and within the README's figures. The exact centroid
/// runs on a 122 × 122 grid, the sampled methods (each ten times its cost) on 30 × 30.
#[test]
fn every_operator_and_defuzzifier() {
    macro_rules! check {
        ($imp:ty, $agg:ty, $impv:expr, $aggv:expr) => {{
            for defuzz in [
                Defuzz::ExactCentroid,
                Defuzz::Centroid { points: 101 },
                Defuzz::Bisector { points: 101 },
                Defuzz::MeanOfMaximum { points: 101 },
                Defuzz::SmallestOfMaximum { points: 101 },
                Defuzz::LargestOfMaximum { points: 101 },
            ] {
                type F<I, G> = Mamdani<f64, 2, 2, 3, 9, Ops<Min, Max, I, G>>;
                type Q<I, G> = Mamdani<Q16, 2, 2, 3, 9, Ops<Min, Max, I, G>, NoMath>;
                let f = F::<$imp, $agg>::try_new(
                    SEED.inputs().try_into().unwrap(),
                    SEED.outputs().try_into().unwrap(),
                    SEED.rules().try_into().unwrap(),
                    Ops {
                        and: Min,
                        or: Max,
                        imp: $impv,
                        agg: $aggv,
                    },
                    Options::new(defuzz),
                )
                .unwrap();
                let q = Q::<$imp, $agg>::try_quantize(&f).unwrap();
                let n = if matches!(defuzz, Defuzz::ExactCentroid) {
                    121
                } else {
                    29
                };
                let mut errors = grid_errors(&f, &q, n);
                errors.sort_by(f64::total_cmp);
                let err = errors[errors.len() - 1];
                let p99 = errors[errors.len() * 99 / 100];
                println!(
                    "{:>7} {:>7} {defuzz:?}: max error {err:.3e}, 99th percentile {p99:.3e}",
                    stringify!($imp),
                    stringify!($agg)
                );
                match defuzz {
                    Defuzz::ExactCentroid => {
                        assert!(err <= SEED_EXACT_MAX, "{defuzz:?}: {err}");
                    }
                    Defuzz::Centroid { .. } => {
                        assert!(err <= SEED_CENTROID_MAX, "{defuzz:?}: {err}");
                    }
                    Defuzz::Bisector { .. } => {
                        assert!(err <= SEED_BISECTOR_MAX, "{defuzz:?}: {err}");
                    }
                    // The maximum-based methods are discontinuous in μ: where two samples tie
                    // for the maximum in one type and not in the other (flat tops of clipped or
                    // summed sets), the result jumps between them. Require agreement on 99 %
                    // of the grid and no jump beyond the README's.
                    _ => {
                        assert!(p99 <= SEED_MAXIMUM_P99, "{defuzz:?}: p99 {p99}");
                        assert!(err <= SEED_MAXIMUM_MAX, "{defuzz:?}: {err}");
                    }
                }
            }
        }};
    }
    check!(Min, Max, Min, Max);
    check!(Min, Sum, Min, Sum);
    check!(Min, ProbOr, Min, ProbOr);
    check!(Product, Max, Product, Max);
    check!(Product, Sum, Product, Sum);
    check!(Product, ProbOr, Product, ProbOr);
}

/// The reproducer of a defect: the mean of maximum of `SEED` at 101 points in Q16 gave
/// 10.0006 on the range [0, 10] (the top sample `lo + 100 · step` with step rounded up).
#[test]
fn maximum_methods_stay_in_the_output_range() {
    for defuzz in [
        Defuzz::MeanOfMaximum { points: 101 },
        Defuzz::SmallestOfMaximum { points: 101 },
        Defuzz::LargestOfMaximum { points: 101 },
    ] {
        let f = SEED.with_options(Options {
            defuzz,
            ..SEED.options()
        });
        let q = Mamdani::<Q16, 2, 2, 3, 9, _, NoMath>::try_quantize(&f).unwrap();
        let y = q.eval(&[Q16::from_bits(-1235), Q16::from_bits(835_584)]);
        for (o, y) in y.iter().enumerate() {
            let (lo, hi) = q.output_range(o).unwrap();
            assert!(*y >= lo && *y <= hi, "{defuzz:?} output {o}: {y}");
        }
    }
}

/// An output range far beyond what Q16 moments could hold unscaled ([0, 20000]): the exact
/// centroid works in a rescaled coordinate, so it stays accurate.
#[test]
fn wide_output_range() {
    type E<T, M> = Mamdani<T, 1, 1, 2, 2, Ops, M>;
    let f = E::<f64, NoMath>::try_new(
        [Variable::new(
            "x",
            0.0,
            1.0,
            [
                Term::new("lo", Mf::left_shoulder(0.0, 1.0)),
                Term::new("hi", Mf::right_shoulder(0.0, 1.0)),
            ],
        )],
        [Variable::new(
            "y",
            0.0,
            20000.0,
            [
                Term::new("small", Mf::triangle(0.0, 0.0, 12000.0)),
                Term::new("large", Mf::trapezoid(8000.0, 15000.0, 20000.0, 20000.0)),
            ],
        )],
        [
            Rule::new([Literal::Is(0)], [Literal::Is(0)]),
            Rule::new([Literal::Is(1)], [Literal::Is(1)]),
        ],
        Ops::MIN_MAX,
        Options::exact(),
    )
    .unwrap();
    let q = E::<Q16, NoMath>::quantize(&f);
    let mut worst: f64 = 0.0;
    for i in 0..=1000 {
        let x = Q16::from_f64(f64::from(i) / 1000.0);
        let err = (q.eval(&[x])[0].to_f64() - f.eval(&[x.to_f64()])[0]).abs();
        worst = worst.max(err);
    }
    println!(
        "output range [0, 20000]: max error {worst:.3e} ({:.1e} of the range)",
        worst / 2e4
    );
    assert!(worst <= WIDE_RANGE_MAX, "{worst}");
}

/// Zero- and first-order Sugeno, weighted average and weighted sum.
#[test]
fn sugeno_weighted_average() {
    type S<T> = Sugeno<f64, 2, 1, 3, 9, AndOr<Product, ProbOr>, T>;
    let paper: PaperController<f64> = PAPER;
    let consequents = |first_order: bool| {
        let c = |z: f64, k: f64| {
            if first_order {
                Crisp::Linear {
                    coeffs: [k, 0.1],
                    offset: z,
                }
            } else {
                Crisp::Constant(z)
            }
        };
        SugenoOutput::new(
            "speed",
            0.0,
            10.0,
            [
                SugenoTerm::new("S", c(0.0, 0.5)),
                SugenoTerm::new("M", c(5.0, -0.3)),
                SugenoTerm::new("F", c(8.7, 0.2)),
            ],
        )
    };
    for first_order in [false, true] {
        for method in [
            fuzzy_core::SugenoMethod::WeightedAverage,
            fuzzy_core::SugenoMethod::WeightedSum,
        ] {
            let rules: [Rule<f64, 2, 1>; 9] = core::array::from_fn(|r| {
                let rule = paper.rules()[r];
                Rule::new(*rule.antecedent(), [rule.consequent()[0]])
            });
            let f = S::<fuzzy_core::DefaultMath>::try_new(
                paper.inputs().try_into().unwrap(),
                [consequents(first_order)],
                rules,
                AndOr {
                    and: Product,
                    or: ProbOr,
                },
                SugenoOptions::matlab().with_method(method),
            )
            .unwrap();
            let q = Sugeno::<Q16, 2, 1, 3, 9, AndOr<Product, ProbOr>, NoMath>::try_quantize(&f)
                .unwrap();
            let mut worst: f64 = 0.0;
            for i in 0..=100 {
                for j in 0..=100 {
                    let a = Q16::from_f64(-3.5 + 7.0 * f64::from(i) / 100.0);
                    let d = Q16::from_f64(-1.0 + 35.0 * f64::from(j) / 100.0);
                    let yq = q.eval(&[a, d])[0].to_f64();
                    let yf = f.eval(&[a.to_f64(), d.to_f64()])[0];
                    worst = worst.max((yq - yf).abs());
                }
            }
            println!("Sugeno first order {first_order} {method:?}: max error {worst:.3e}");
            assert!(worst <= SUGENO_MAX, "{worst}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    /// Any bit patterns of both inputs (−32768 ..= 32768 − 2⁻¹⁶): no panic, outputs inside the
    /// output range, never `NonFinite`, and the same status and (within the README's worst
    /// case, [`PAPER_ANYWHERE_MAX`]) the same outputs as the `f64` controller on the same values.
    /// Inputs outside the ranges are clamped in both types (a distance below 0 reads as 0); the
    /// comparison leaves out inputs within
    /// 2⁻¹⁵ of the shoulder sets' jumps (angle ±π, distance 0), where rounding the jump's
    /// vertex to Q16 decides whether a rule fires at all.
    #[test]
    fn any_q16_inputs(a in any::<i32>(), d in any::<i32>()) {
        let x = [Q16::from_bits(a), Q16::from_bits(d)];
        let near_jump = {
            let (a, d) = (x[0].to_f64(), x[1].to_f64());
            (a.abs() - core::f64::consts::PI).abs() < 1.0 / 32768.0 || d.abs() < 1.0 / 32768.0
        };
        for e in [&PAPER_Q16, &PAPER_Q16_SAMPLED] {
            let out = e.infer(&x);
            for (v, var) in out.outputs.iter().zip(e.outputs()) {
                let (lo, hi) = var.range();
                prop_assert!(*v >= lo && *v <= hi, "{x:?} -> {v}");
            }
            prop_assert!(!out.status.contains(&Status::NonFinite), "{x:?}");
            if core::ptr::eq(e, &PAPER_Q16) && !near_jump {
                let f = PAPER.infer(&[x[0].to_f64(), x[1].to_f64()]);
                prop_assert_eq!(out.status, f.status, "{:?}", x);
                for (q, f) in out.outputs.iter().zip(f.outputs) {
                    prop_assert!((q.to_f64() - f).abs() <= PAPER_ANYWHERE_MAX, "{x:?}: {q} vs {f}");
                }
            }
        }
    }

    /// Inputs near the shoulder jumps: outputs stay in range and finite (the one place where
    /// Q16 and f64 may disagree by a rule, see [`any_q16_inputs`]).
    #[test]
    fn q16_inputs_near_jumps(da in -4i32..=4, dd in -4i32..=4, d in any::<u16>(), a in any::<u16>()) {
        let pi = Q16::PI.to_bits();
        for x in [
            [Q16::from_bits(pi + da), Q16::from_bits(i32::from(d))],
            [Q16::from_bits(-pi + da), Q16::from_bits(i32::from(d))],
            [Q16::from_bits(i32::from(a as i16)), Q16::from_bits(dd)],
        ] {
            let out = PAPER_Q16.infer(&x);
            for (v, var) in out.outputs.iter().zip(PAPER_Q16.outputs()) {
                let (lo, hi) = var.range();
                prop_assert!(*v >= lo && *v <= hi, "{x:?} -> {v}");
            }
            prop_assert!(!out.status.contains(&Status::NonFinite), "{x:?}");
        }
    }

    /// Arithmetic on any operands: saturating, rounded to nearest, never panicking.
    #[test]
    fn q16_arithmetic_matches_i128(a in any::<i32>(), b in any::<i32>()) {
        let (x, y) = (Q16::from_bits(a), Q16::from_bits(b));
        let sat = |v: i128| v.clamp(i128::from(i32::MIN), i128::from(i32::MAX)) as i32;
        let (a, b) = (i128::from(a), i128::from(b));
        prop_assert_eq!((x + y).to_bits(), sat(a + b));
        prop_assert_eq!((x - y).to_bits(), sat(a - b));
        prop_assert_eq!((-x).to_bits(), sat(-a));
        let round_div = |n: i128, d: i128| {
            // Nearest, ties away from zero.
            let q = (2 * n.abs() + d.abs()) / (2 * d.abs());
            if (n < 0) != (d < 0) { -q } else { q }
        };
        prop_assert_eq!((x * y).to_bits(), sat(round_div(a * b, 1 << 16)));
        // x ÷ 0: MAX for x > 0, MIN for x < 0, 0 for 0.
        let want = match (b, a.signum()) {
            (0, 1) => i32::MAX,
            (0, -1) => i32::MIN,
            (0, _) => 0,
            _ => sat(round_div(a << 16, b)),
        };
        prop_assert_eq!((x / y).to_bits(), want);
    }
}
