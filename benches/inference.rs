//! Per-step inference time of the paper's controller (both outputs): exact and 101-point
//! centroid, f32, f64 and Q16.16 fixed point; fuzzification alone; a Sugeno controller; and the
//! cost against the number of terms and rules. Run: `cargo bench --bench inference`.
#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzy_core::Q16;
use fuzzy_core::{
    AndOr, Crisp, DefaultMath, Defuzz, Mamdani, Max, Mf, Min, Ops, Options, Real, Sugeno,
    SugenoOptions, SugenoOutput, SugenoTerm, Term, Variable, grid,
};
use fuzzydrive::controllers::{PAPER, PAPER_F32};
use fuzzydrive::fixed_point::{PAPER_Q16, PAPER_Q16_SAMPLED};

/// 1024 fixed inputs spread over the input space (a deterministic low-discrepancy sequence),
/// so that branch prediction sees the mix of rule patterns a real run sees.
fn inputs<T: Real>() -> Vec<[T; 2]> {
    (0..1024u32)
        .map(|i| {
            let u = (f64::from(i) * 0.618_033_988_749_894_9).fract();
            let v = (f64::from(i) * 0.754_877_666_246_692_8).fract();
            [
                T::from_f64((u * 2.0 - 1.0) * std::f64::consts::PI),
                T::from_f64(v * 30.0),
            ]
        })
        .collect()
}

fn paper(c: &mut Criterion) {
    let mut g = c.benchmark_group("paper_controller");
    macro_rules! bench {
        ($name:literal, $engine:expr, $t:ty) => {{
            let engine = $engine;
            let xs = inputs::<$t>();
            let mut i = 0;
            g.bench_function($name, |b| {
                b.iter(|| {
                    i = (i + 1) & 1023;
                    black_box(engine.eval(black_box(&xs[i])))
                })
            });
        }};
    }
    let sampled = |d| Options {
        defuzz: d,
        ..PAPER.options()
    };
    let sampled32 = |d| Options {
        defuzz: d,
        ..PAPER_F32.options()
    };
    bench!("exact_f64", PAPER, f64);
    bench!("exact_f32", PAPER_F32, f32);
    bench!(
        "centroid101_f64",
        PAPER.with_options(sampled(Defuzz::MATLAB)),
        f64
    );
    bench!(
        "centroid101_f32",
        PAPER_F32.with_options(sampled32(Defuzz::MATLAB)),
        f32
    );
    bench!("exact_q16", PAPER_Q16, Q16);
    bench!("centroid101_q16", PAPER_Q16_SAMPLED, Q16);
    g.finish();
}

/// Fuzzification of both inputs alone (6 membership evaluations).
fn fuzzification(c: &mut Criterion) {
    let xs = inputs::<f64>();
    let [angle, distance] = [PAPER.inputs()[0], PAPER.inputs()[1]];
    let mut i = 0;
    c.bench_function("fuzzification_f64", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let x = black_box(&xs[i]);
            black_box((
                angle.fuzzify::<DefaultMath>(x[0]),
                distance.fuzzify::<DefaultMath>(x[1]),
            ))
        })
    });
}

/// A zero-order Sugeno controller with the paper's inputs and rules; each wheel term is the
/// constant its Mamdani set's centroid would give alone (S 0, M 5, F 8.67 rad/s).
fn sugeno(c: &mut Criterion) {
    type Paper = Sugeno<f64, 2, 2, 3, 9, AndOr<Min, Max>>;
    let wheel = |name| {
        SugenoOutput::new(
            name,
            -2.5,
            10.0,
            [
                SugenoTerm::new("S", Crisp::Constant(0.0)),
                SugenoTerm::new("M", Crisp::Constant(5.0)),
                SugenoTerm::new("F", Crisp::Constant(26.0 / 3.0)),
            ],
        )
    };
    let engine = Paper::try_new(
        [PAPER.inputs()[0], PAPER.inputs()[1]],
        [wheel("right"), wheel("left")],
        PAPER.rules().try_into().unwrap(),
        AndOr { and: Min, or: Max },
        SugenoOptions::matlab(),
    )
    .unwrap();
    let xs = inputs::<f64>();
    let mut i = 0;
    c.bench_function("sugeno_f64", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(engine.eval(black_box(&xs[i])))
        })
    });
}

/// How the cost grows with terms per input (n) and rules (n²): two inputs with n evenly spaced
/// triangles, one output with n triangles, a full grid table (cell = row + column, scaled).
fn sizes(c: &mut Criterion) {
    let mut g = c.benchmark_group("size");
    macro_rules! size {
        ($n:literal, $nr:literal) => {{
            const N: usize = $n;
            let tri = |lo: f64, hi: f64, k: usize| {
                let step = (hi - lo) / (N - 1) as f64;
                let p = lo + step * k as f64;
                Mf::triangle(p - step, p, p + step)
            };
            let var = |name, lo, hi| {
                Variable::<f64, N>::new(
                    name,
                    lo,
                    hi,
                    core::array::from_fn::<_, N, _>(|k| Term::new("t", tri(lo, hi, k))),
                )
            };
            let mut table = [[[0u8; N]; N]; 1];
            for (r, row) in table[0].iter_mut().enumerate() {
                for (col, cell) in row.iter_mut().enumerate() {
                    *cell = ((r + col) / 2) as u8;
                }
            }
            let rules = grid::<f64, 2, 1, N, N, $nr>(
                0,
                core::array::from_fn(|k| k as u8),
                1,
                core::array::from_fn(|k| k as u8),
                table,
            );
            let engine = Mamdani::<f64, 2, 1, N, $nr>::try_new(
                [var("x", -1.0, 1.0), var("y", 0.0, 30.0)],
                [var("z", 0.0, 10.0)],
                rules,
                Ops::MIN_MAX,
                Options::exact(),
            )
            .unwrap();
            let xs: Vec<[f64; 2]> = inputs::<f64>()
                .iter()
                .map(|x| [x[0] / std::f64::consts::PI, x[1]])
                .collect();
            let mut i = 0;
            g.bench_function(concat!("exact_", $n, "_terms_", $nr, "_rules"), |b| {
                b.iter(|| {
                    i = (i + 1) & 1023;
                    black_box(engine.eval(black_box(&xs[i])))
                })
            });
        }};
    }
    size!(3, 9);
    size!(5, 25);
    size!(7, 49);
    size!(9, 81);
    g.finish();
}

criterion_group!(benches, paper, fuzzification, sugeno, sizes);
criterion_main!(benches);
