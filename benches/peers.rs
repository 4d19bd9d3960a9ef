//! Our side of the peer comparison (`benches/peers/run.sh`): the controller of
//! `conformance/exact/seed.fis` (`controllers::SEED`) over the same 1024 fixed inputs as the
//! fuzzylite and scikit-fuzzy programs. Run alone: `cargo bench --bench peers`.
#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzy_core::{Defuzz, Options};
use fuzzydrive::controllers::SEED;

/// π as `seed.fis` rounds it (its angle range).
#[expect(clippy::approx_constant, reason = "seed.fis rounds π to 3.1416")]
const SEED_PI: f64 = 3.1416;

/// The golden-ratio (R2) sequence over the seed controller's input ranges, as in
/// `benches/peers/fuzzylite_bench.cpp`.
fn inputs() -> Vec<[f64; 2]> {
    (0..1024u32)
        .map(|i| {
            let u = (f64::from(i) * 0.618_033_988_749_894_9) % 1.0;
            let v = (f64::from(i) * 0.754_877_666_246_692_8) % 1.0;
            [(u * 2.0 - 1.0) * SEED_PI, v * 25.0]
        })
        .collect()
}

fn peers(c: &mut Criterion) {
    let xs = inputs();
    let mut g = c.benchmark_group("seed_controller");
    for (name, defuzz) in [
        ("exact", Defuzz::ExactCentroid),
        ("centroid101", Defuzz::Centroid { points: 101 }),
        ("centroid1000", Defuzz::Centroid { points: 1000 }),
    ] {
        let engine = SEED.with_options(Options {
            defuzz,
            ..SEED.options()
        });
        let mut i = 0;
        g.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) & 1023;
                black_box(engine.eval(black_box(&xs[i])))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, peers);
criterion_main!(benches);
