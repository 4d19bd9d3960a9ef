//! Property tests: every candidate the optimiser evaluates, and every decoded vector,
//! meets the constraints, checked on the built system itself (not on the tuner's table):
//! shapes in order, positions inside their ranges, symmetry ties exact, monotone directions
//! kept.

use std::sync::Mutex;

use fuzzy_core::fis::Fis;
use fuzzy_core::monotone::{Direction, check_rule_table, check_surface};
use fuzzy_core::{Mf, MfKind};
use fuzzydrive_tune::task::Task;
use fuzzydrive_tune::{FisSpace, Optimizer, Settings, Spec, tune};
use proptest::prelude::*;

type Seed = Fis<f64, 2, 2, 3, 9>;

const SEED: &str = include_str!("../../cli/tests/fixtures/tune_seed.fis");

fn seed() -> Seed {
    Seed::parse(SEED).unwrap()
}

/// What must hold for every candidate; `Err` says what broke.
fn valid(fis: &Seed, symmetric: bool) -> Result<(), String> {
    let vars = fis.inputs().iter().chain(fis.mamdani_outputs());
    for v in vars {
        let (lo, hi) = v.range();
        for t in v.terms() {
            let p = t.mf.params();
            let positions: &[usize] = match t.mf.kind() {
                MfKind::Triangle => &[0, 1, 2],
                MfKind::Trapezoid => &[0, 1, 2, 3],
                other => return Err(format!("unexpected shape {other:?}")),
            };
            for w in positions.windows(2) {
                if p[w[0]] > p[w[1]] {
                    return Err(format!("{}.{} out of order: {p:?}", v.name(), t.name));
                }
            }
            if positions.iter().any(|&i| p[i] < lo || p[i] > hi) {
                return Err(format!(
                    "{}.{} leaves [{lo}, {hi}]: {p:?}",
                    v.name(),
                    t.name
                ));
            }
        }
    }
    if symmetric {
        let a = fis.inputs()[0].terms();
        let n = a.len();
        for k in 0..n {
            let (p, q) = (a[k].mf.params(), a[n - 1 - k].mf.params());
            for i in 0..3 {
                if (p[i] + q[2 - i]).abs() > 1e-12 {
                    return Err(format!("angle terms {k} and {} do not mirror", n - 1 - k));
                }
            }
        }
        let o = fis.mamdani_outputs();
        if o[0]
            .terms()
            .iter()
            .zip(o[1].terms())
            .any(|(s, t)| s.mf != t.mf)
        {
            return Err("left_speed's sets differ from right_speed's".into());
        }
    }
    Ok(())
}

fn spec(symmetric: bool, monotone: bool) -> Spec {
    let mut spec = Spec {
        monotone,
        ..Spec::default()
    };
    if symmetric {
        (spec.mirror, spec.same) = Spec::detect_symmetry(&seed());
    }
    spec
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Any vector, even far outside the bounds or NaN, decodes to a valid system.
    #[test]
    fn every_decoded_vector_is_valid(
        raw in prop::collection::vec(prop_oneof![-50.0..50.0f64, Just(f64::NAN)], 21),
        symmetric in any::<bool>(),
    ) {
        let space = FisSpace::new(&seed(), &spec(symmetric, false)).unwrap();
        let x: Vec<f64> = raw.iter().take(space.dim()).copied().collect();
        let fis = space.build(&x).expect("without --monotone every vector builds");
        prop_assert_eq!(valid(&fis, symmetric), Ok(()));
        for (p, v) in space.params().iter().zip(space.decode(&x)) {
            prop_assert!(v >= p.lo && v <= p.hi, "{} = {} outside [{}, {}]", p.name, v, p.lo, p.hi);
        }
    }
}

/// A task that checks each system it is asked to score, and scores it by how far its
/// shapes are from a far-away target (so the optimiser roams).
struct Checking {
    symmetric: bool,
    monotone: bool,
    seen: Mutex<(usize, Vec<String>)>,
}

impl Task<Seed> for Checking {
    fn cost(&self, fis: &Seed) -> f64 {
        let mut problems = valid(fis, self.symmetric)
            .err()
            .into_iter()
            .collect::<Vec<_>>();
        if self.monotone {
            let fuzzy_core::fis::FisEngine::Mamdani(m) = &fis.engine else {
                unreachable!()
            };
            for (o, dirs) in [
                (0, [Direction::NonDecreasing, Direction::NonDecreasing]),
                (1, [Direction::NonIncreasing, Direction::NonDecreasing]),
            ] {
                for (i, d) in dirs.into_iter().enumerate() {
                    if !check_rule_table(m, o, i, Some(d), |_, _| {}).is_monotone() {
                        problems.push(format!("output {o} input {i}: rule table not {d:?}"));
                    }
                    // The seed's own surface steps against the direction by at most this.
                    let start = check_surface(&seed(), o, i, d, 9).worst;
                    let worst = check_surface(fis, o, i, d, 9).worst;
                    if worst > start + 1e-6 {
                        problems.push(format!("output {o} input {i}: surface step {worst}"));
                    }
                }
            }
        }
        let mut seen = self.seen.lock().unwrap();
        seen.0 += 1;
        seen.1.extend(problems);
        fis.inputs()
            .iter()
            .chain(fis.mamdani_outputs())
            .flat_map(|v| v.terms())
            .map(|t| match t.mf {
                Mf::Triangle { a, b, c } => (a - 2.0).abs() + (b + 1.0).abs() + (c - 0.5).abs(),
                _ => 0.0,
            })
            .sum()
    }
}

#[test]
fn no_evaluated_candidate_breaks_a_constraint() {
    for (symmetric, monotone) in [(false, false), (true, false), (true, true), (false, true)] {
        for optimizer in Optimizer::ALL {
            let space = FisSpace::new(&seed(), &spec(symmetric, monotone)).unwrap();
            let task = Checking {
                symmetric,
                monotone,
                seen: Mutex::new((0, Vec::new())),
            };
            let settings = Settings {
                optimizer,
                budget: 150,
                seed: 5,
                spread: Some(0.5),
                ..Settings::default()
            };
            let tuned = tune(&space, &task, &settings, &mut |_| {}).unwrap();
            let (count, problems) = task.seen.into_inner().unwrap();
            // Under --monotone most far-flung candidates are rejected before they are built.
            let least = if monotone { 1 } else { 100 };
            assert!(
                count >= least,
                "{optimizer:?}: only {count} candidates built"
            );
            assert!(
                problems.is_empty(),
                "{optimizer:?} {symmetric} {monotone}: {problems:?}"
            );
            assert_eq!(valid(&tuned.system, symmetric), Ok(()));
        }
    }
}
