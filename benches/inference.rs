//! Per-step inference time of the paper's controller (both outputs): exact and 101-point
//! centroid, f32 and f64. Run: `cargo bench --bench inference`.
#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzy_core::{Defuzz, Options, Real};
use fuzzydrive::controllers::{PAPER, PAPER_F32};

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
        PAPER.with_options(sampled(Defuzz::MATLAB)).unwrap(),
        f64
    );
    bench!(
        "centroid101_f32",
        PAPER_F32.with_options(sampled32(Defuzz::MATLAB)).unwrap(),
        f32
    );
    g.finish();
}

criterion_group!(benches, paper);
criterion_main!(benches);
