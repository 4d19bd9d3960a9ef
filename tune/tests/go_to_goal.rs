//! The closed-loop task: tuning the paper's controller (rules kept, symmetric, monotone)
//! lowers the battery cost; the classical laws' gains tune on the same cost; rejected
//! candidates cost +∞. Small batteries and budgets (the README shows the full runs).

use fuzzy_core::fis::Fis;
use fuzzy_core::monotone::{Direction, check_surface};
use fuzzydrive::battery::Battery;
use fuzzydrive::controllers::PAPER;
use fuzzydrive_tune::goal::{GoToGoal, Law};
use fuzzydrive_tune::task::Space;
use fuzzydrive_tune::{FisSpace, Settings, Spec, Task, tune};

type Paper = Fis<f64, 2, 2, 3, 9>;

/// PAPER as a run-time system with its `const` semantics (clamped inputs, exact centroid).
fn paper() -> Paper {
    fuzzydrive_tune::fis_of("paper", &PAPER).unwrap()
}

/// 12 runs: 2 of case B, 6 goals close by, 4 random.
fn task() -> GoToGoal {
    GoToGoal {
        battery: Battery {
            case_b: 2,
            near: 6,
            random: 4,
            ..Battery::TUNING
        },
        ..GoToGoal::default()
    }
}

#[test]
fn the_run_time_copy_of_paper_scores_as_the_const_one() {
    let task = task();
    assert_eq!(task.score_engine(&paper()), task.score_engine(&PAPER));
}

#[test]
fn tuning_the_paper_controller_lowers_the_battery_cost_and_keeps_it_symmetric_and_monotone() {
    let start = paper();
    let (mirror, same) = Spec::detect_symmetry(&start);
    assert_eq!(
        (mirror.len(), same.len()),
        (1, 1),
        "angle mirrors, left = right"
    );
    let spec = Spec {
        mirror,
        same,
        monotone: true,
        ..Spec::default()
    };
    let space = FisSpace::new(&start, &spec).unwrap();
    let task = task();
    let settings = Settings {
        budget: 120,
        seed: 3,
        ..Settings::default()
    };
    let tuned = tune(&space, &task, &settings, &mut |_| {}).unwrap();
    let before = task.cost(&start);
    println!(
        "cost {before} -> {} in {} evaluations",
        tuned.outcome.cost, tuned.outcome.evaluations
    );
    assert!(
        tuned.outcome.cost < 0.9 * before,
        "{before} -> {:?}",
        tuned.outcome
    );
    // The reported cost is the tuned system's, bit for bit (the battery is deterministic).
    assert_eq!(
        task.cost(&tuned.system).to_bits(),
        tuned.outcome.cost.to_bits()
    );
    // The rules are kept; the surface keeps the table's directions; left mirrors right.
    let f = &tuned.system;
    for (o, d) in [(0, Direction::NonDecreasing), (1, Direction::NonIncreasing)] {
        // On the grid the constraint checks (`Spec::monotone_points`, 9 per input).
        let (was, is) = (
            check_surface(&start, o, 0, d, 9).worst,
            check_surface(f, o, 0, d, 9).worst,
        );
        assert!(
            is <= was + 1e-6,
            "output {o}: steps {is} against the angle error (was {was})"
        );
    }
    // The sets are symmetric: the angle error's mirror about 0, the wheels share theirs.
    // (Tables II and III themselves are not quite mirror images: at distance Z the right
    // wheel's row P is F, the left wheel's row N is M; the rules are kept as they are.)
    let angle = f.inputs()[0].terms();
    for (t, u) in angle.iter().zip(angle.iter().rev()) {
        let (p, q) = (t.mf.params(), u.mf.params());
        for i in 0..3 {
            assert!((p[i] + q[2 - i]).abs() < 1e-12, "{t:?} / {u:?}");
        }
    }
    let [right, left] = f.mamdani_outputs() else {
        panic!("two outputs")
    };
    assert_eq!(right.terms(), left.terms());
    assert_ne!(f.inputs(), start.inputs(), "the sets moved");
}

#[test]
fn classical_gains_tune_on_the_same_cost() {
    let task = task();
    let settings = Settings {
        budget: 60,
        seed: 3,
        ..Settings::default()
    };
    for law in [Law::CORKE, Law::STANDARD_POSE] {
        let space = law.space();
        assert_eq!(space.start(), law.gains());
        let tuned = tune(&space, &task, &settings, &mut |_| {}).unwrap();
        let before = task.cost(&law);
        println!("{}: {before} -> {:?}", law.name(), tuned.system);
        assert!(tuned.outcome.cost <= before, "{}", law.name());
        assert!(tuned.outcome.cost.is_finite());
    }
}

#[test]
fn rejected_gains_are_infeasible() {
    // Move-to-pose with k_alpha < k_rho breaks the stability condition.
    assert_eq!(Law::STANDARD_POSE.with_gains(&[2.0, 1.0, -1.0]), None);
    assert_eq!(Law::CORKE.with_gains(&[0.5]), None);
    assert!(
        Law::STANDARD_POSE
            .space()
            .build(&[2.0, 1.0, -1.0])
            .is_none()
    );
    assert_eq!(
        Law::CORKE.with_gains(&[1.0, 2.0]),
        Some(Law::MoveToPoint { k_v: 1.0, k_h: 2.0 })
    );
}

/// AGILE's hand design (strong partitions) with its inputs kept strong partitions, mirrored:
/// every decoded candidate (here 2000 random vectors, bounds' corners included) keeps
/// memberships summing to 1, the angle sets mirrored, and the free parameters are the left
/// half's peaks. The shipped (tuned) AGILE is no strong partition: refused, the term named.
#[test]
fn strong_partitions_stay_strong() {
    use fuzzydrive::controllers::AGILE;
    let hand = include_str!("../../docs/figures/tuning/agile_start.fis");
    let start = Fis::<f64, 2, 2, 7, 20>::parse(hand)
        .unwrap()
        .with_options(AGILE.options())
        .unwrap();
    let shipped = fuzzydrive_tune::fis_of("agile", &AGILE).unwrap();
    let (mirror, same) = Spec::detect_symmetry(&start);
    let spec = Spec {
        free: Some(vec!["angle_error".into(), "distance".into()]),
        partition: vec!["angle_error".into(), "distance".into()],
        mirror,
        same,
        ..Spec::default()
    };
    let err = FisSpace::new(&shipped, &spec).unwrap_err().to_string();
    assert!(
        err.contains("'angle_error' is not a strong partition: angle_error.NB.2"),
        "{err}"
    );
    let space = FisSpace::new(&start, &spec).unwrap();
    // Angle: the peaks of NB (its shoulder's end) and NS; distance: N, M and F's peaks.
    assert_eq!(
        space.names(),
        [
            "angle_error.NB.1",
            "angle_error.NS.2",
            "distance.N.2",
            "distance.M.2",
            "distance.F.2"
        ]
    );
    let bounds = space.bounds().clone();
    let mut state = 7u64;
    let mut u = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for n in 0..2000 {
        let x: Vec<f64> = (0..bounds.dim())
            .map(|i| {
                let (lo, hi) = bounds.get(i).unwrap();
                match n % 4 {
                    0 => lo,
                    1 => hi,
                    _ => lo + (hi - lo) * u(),
                }
            })
            .collect();
        let f = space.build(&x).expect("a strong partition is always valid");
        for v in f.inputs() {
            let (lo, hi) = v.range();
            for k in 0..=300 {
                let x = lo + (hi - lo) * f64::from(k) / 300.0;
                let mu: Vec<f64> = v
                    .terms()
                    .iter()
                    .map(|t| t.mf.eval::<fuzzy_core::DefaultMath>(x))
                    .collect();
                let sum: f64 = mu.iter().sum();
                // Where two peaks meet (a bound reached by both), both are 1 at that point.
                #[expect(clippy::float_cmp, reason = "a peak's degree is exactly 1")]
                let met = mu.iter().filter(|&&m| m == 1.0).count() > 1;
                assert!(
                    met || (sum - 1.0).abs() < 1e-9,
                    "{}: sum {sum} at {x} for {:?}",
                    v.name(),
                    v.terms()
                );
            }
        }
        let a = f.inputs()[0].terms();
        assert!(
            (a[0].mf.params()[0] + a[4].mf.params()[1]).abs() < 1e-15,
            "NB mirrors PB"
        );
    }
}

/// The tuner's parallel battery scores as the facade's sequential one, bit for bit.
#[test]
fn the_parallel_score_is_the_sequential_one() {
    use fuzzydrive::controllers::{AGILE, Fuzzy};
    let task = task();
    let seq = task
        .battery
        .score(&task.robot, &task.nav, &task.weights, |_| {
            Fuzzy::new(&AGILE)
        });
    let par = task.score_engine(&AGILE);
    assert_eq!(format!("{seq:?}"), format!("{par:?}"));
    assert_eq!(seq.cost.to_bits(), par.cost.to_bits());
}
