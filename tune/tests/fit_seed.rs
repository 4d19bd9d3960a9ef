//! Data fitting recovers a known system: the target is `conformance/exact/seed.fis` with
//! its membership functions moved; tuning `seed.fis` to samples of the target must lower
//! the validation RMSE by at least 90% of its initial value.

use std::path::Path;

use fuzzy_core::Mf;
use fuzzy_core::fis::Fis;
use fuzzydrive_tune::{Dataset, FisSpace, FitTask, Metric, Optimizer, Settings, Spec, tune};

type Seed = Fis<f64, 2, 2, 3, 9>;

/// `seed.fis` beside the checkout, or `None` with a message.
fn seed_text() -> Option<String> {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/conformance/exact/seed.fis");
    match std::fs::read_to_string(&path) {
        Ok(t) => Some(t),
        Err(e) => {
            eprintln!("skipping: {} not readable ({e})", path.display());
            None
        }
    }
}

/// The target: seed.fis with interior parameters moved.
fn target(seed: &Seed) -> Seed {
    seed.with_mfs(|slot, mf| match (slot.output, slot.variable, slot.term) {
        (false, 0, 1) => Mf::triangle(-0.6, 0.2, 1.4),
        (false, 1, 1) => Mf::triangle(1.0, 2.5, 5.0),
        (false, 1, 2) => Mf::trapezoid(4.0, 7.0, 25.0, 25.0),
        (true, _, 1) => Mf::triangle(2.5, 4.5, 7.0),
        _ => mf,
    })
    .unwrap()
}

/// `n` rows sampled from `fis` (angle in its range, distance in [0, 12]).
fn sample(fis: &Seed, n: usize) -> Dataset {
    let end = fis.inputs()[0].range().1;
    let mut state = 0x9E37_79B9_7F4A_7C15_u64;
    let mut unit = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let rows: Vec<_> = (0..n)
        .map(|_| {
            let x = [(unit() * 2.0 - 1.0) * end, unit() * 12.0];
            (x.to_vec(), fis.eval(&x).to_vec())
        })
        .collect();
    Dataset::from_rows(&rows)
}

#[test]
fn tuning_seed_fis_recovers_moved_membership_functions() {
    let Some(text) = seed_text() else { return };
    let seed = Seed::parse(&text).unwrap();
    let data = sample(&target(&seed), 300);
    let (train, valid) = data.split(0.25, 3).unwrap();
    let space = FisSpace::new(&seed, &Spec::default()).unwrap();
    let fit = FitTask {
        data: &train,
        metric: Metric::Rmse,
    };
    let check = FitTask {
        data: &valid,
        metric: Metric::Rmse,
    };
    let settings = Settings {
        optimizer: Optimizer::De,
        budget: 6000,
        seed: 1,
        ..Settings::default()
    };
    let tuned = tune(&space, &fit, &settings, &mut |_| {}).unwrap();
    let (before, after) = (check.error(&seed), check.error(&tuned.system));
    eprintln!(
        "validation RMSE {before:.4} -> {after:.4} ({:.1}% lower), train {:.4} -> {:.4}, {} evaluations in {:.2} s",
        100.0 * (1.0 - after / before),
        tuned.outcome.initial_cost,
        tuned.outcome.cost,
        tuned.outcome.evaluations,
        tuned.outcome.seconds
    );
    assert!(before > 0.1, "the target differs from the seed: {before}");
    assert!(after <= 0.1 * before, "validation RMSE {before} -> {after}");
    // The tuned system is a valid .fis file.
    assert_eq!(
        Seed::parse(&tuned.system.to_string()).unwrap(),
        tuned.system
    );
}
