//! `controllers::AGILE` in closed loop, against the move-to-point law through the same
//! navigator and plant: issue 15's "done when", on a smaller battery than the README's
//! (the dev profile is slow). Each limit is a small margin over the figure the README states.
//! The full battery: `cargo run --release --example compare` and `monte_carlo --controller
//! agile` (README, "AGILE").

use fuzzydrive::baselines::MoveToPoint;
use fuzzydrive::controllers::{AGILE, AGILE_F32, Fuzzy};
use fuzzydrive::diffdrive::WheelSpeeds;
use fuzzydrive::navigator::{Controller, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT, ROBOT_F32, Scenario, case_b_disturbance_scaled};
use fuzzydrive::sim::{Record, Simulation, Summary};

fn run<C: Controller<f64>>(scenario: Scenario<f64>, controller: C) -> Summary<f64> {
    Simulation::try_new(ROBOT, scenario, NavigatorConfig::default(), controller)
        .expect("valid configuration")
        .run(|_| {})
}

fn agile(scenario: Scenario<f64>) -> Summary<f64> {
    run(scenario, Fuzzy::new(&AGILE))
}

fn point(scenario: Scenario<f64>) -> Summary<f64> {
    run(scenario, MoveToPoint::corke(ROBOT.geometry))
}

fn time(s: &Summary<f64>) -> f64 {
    s.time_to_goal_s.unwrap_or(f64::INFINITY)
}

/// `f(x)` for every `x` in `items`, on all cores.
fn parallel<I: Sync, T: Send>(items: &[I], f: impl Fn(&I) -> T + Sync) -> Vec<T> {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let chunk = items.len().div_ceil(threads).max(1);
    std::thread::scope(|s| {
        let handles: Vec<_> = items
            .chunks(chunk)
            .map(|part| {
                let f = &f;
                s.spawn(move || part.iter().map(f).collect::<Vec<_>>())
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("no panic"))
            .collect()
    })
}

/// How far the robot's true distance to the goal rises above its running minimum once it is
/// within `from_m` of the goal (0 if it only ever closes in): the overshoot, m.
fn overshoot_m(records: &[Record<f64>], from_m: f64) -> f64 {
    let mut least = f64::INFINITY;
    let mut worst = 0.0f64;
    for r in records {
        let d = r.true_errors.distance_m;
        if least <= from_m {
            worst = worst.max(d - least);
        }
        least = least.min(d);
    }
    worst
}

/// Case A: 25.77 s (move-to-point 29.33 s; issue: at most 0.92×), a path of 0.998 × the
/// straight line (at most 1.01×), at rest 2.5 cm from the goal, and no overshoot.
#[test]
fn case_a_faster_than_move_to_point_straight_and_at_rest() {
    let sc = Scenario::paper_case_a();
    let mut records = Vec::new();
    let s = Simulation::try_new(ROBOT, sc, NavigatorConfig::default(), Fuzzy::new(&AGILE))
        .unwrap()
        .run(|r| records.push(*r));
    let p = point(sc);
    println!("AGILE {s:?}\nmove-to-point {p:?}");
    assert!(s.reached, "{s:?}");
    assert!(time(&s) <= 25.8, "{s:?}");
    assert!(time(&s) <= 0.92 * time(&p), "{s:?} {p:?}");
    assert!(s.path_length_m <= 0.9985 * sc.straight_line_m(), "{s:?}");
    assert_eq!(s.final_command, WheelSpeeds::ZERO);
    assert!(
        s.final_wheels.right_radps.abs() < 1e-3 && s.final_wheels.left_radps.abs() < 1e-3,
        "{s:?}"
    );
    assert!(s.final_error_m <= 0.03, "{s:?}");
    let over = overshoot_m(&records, 1.0);
    println!(
        "overshoot {over} m, bound ratio {}",
        time(&s) / s.time_lower_bound_s
    );
    assert!(over < 1e-3, "overshoot {over} m");
    // The wheel limit is used, not exceeded.
    assert!((s.max_wheel_radps - 10.0).abs() < 1e-9, "{s:?}");
    // Within 3 % of the time-optimal bound (1.028).
    assert!(time(&s) <= 1.03 * s.time_lower_bound_s, "{s:?}");
}

/// Goals close by (0.2–2 m) in the 8 directions from 4 headings, as the README's table
/// (here 0.2 and 1 m): all reached, each in at most 0.5 × move-to-point's time (README: at
/// most 0.497× over all 128; issue: at most 1.1×), with no overshoot beyond 1 cm.
#[test]
fn every_goal_close_by_is_reached_faster_than_move_to_point() {
    // 0.2 m is the first 32 goals, 1 m the third 32.
    let cases: Vec<Scenario<f64>> = (0..32).chain(64..96).map(Scenario::near_goal).collect();
    let results = parallel(&cases, |sc| {
        let mut records = Vec::new();
        let s = Simulation::try_new(ROBOT, *sc, NavigatorConfig::default(), Fuzzy::new(&AGILE))
            .unwrap()
            .run(|r| records.push(*r));
        (s, point(*sc), overshoot_m(&records, 0.1))
    });
    let worst = results
        .iter()
        .map(|(a, p, _)| time(a) / time(p))
        .fold(0.0, f64::max);
    let over = results.iter().map(|r| r.2).fold(0.0, f64::max);
    println!("worst time ratio {worst}, overshoot {over} m");
    for (sc, (a, p, over)) in cases.iter().zip(&results) {
        let what = format!(
            "goal ({:.2}, {:.2}) from heading {:.2}",
            sc.goal_x_m, sc.goal_y_m, sc.start.theta_rad
        );
        assert!(a.reached, "{what}: {a:?}");
        assert!(
            time(a) <= 0.5 * time(p),
            "{what}: {} s against {} s",
            time(a),
            time(p)
        );
        assert!(*over < 0.01, "{what}: overshoot {over} m");
    }
}

/// `monte_carlo --random`'s scenario of `seed`.
fn random(seed: u64) -> Scenario<f64> {
    Scenario::random(seed)
}

/// Random starts and goals (the first 40 of `monte_carlo --random`'s 1000 seeds): every one
/// reached, mean time at most 0.86 × move-to-point's on the same seeds (README: 0.834× on
/// all 1000; issue: at most 0.95×), path at most 1.0 × the straight line (README: ≤ 0.9995).
#[test]
fn random_starts_reach_faster_than_move_to_point_on_a_straight_path() {
    let seeds: Vec<u64> = (0..40).collect();
    let results = parallel(&seeds, |&seed| (agile(random(seed)), point(random(seed))));
    let mut sum = (0.0, 0.0);
    for (seed, (a, p)) in seeds.iter().zip(&results) {
        assert!(a.reached, "seed {seed}: {a:?}");
        let line = random(*seed).straight_line_m();
        assert!(a.path_length_m <= line, "seed {seed}: {a:?}");
        sum = (sum.0 + time(a), sum.1 + time(p));
    }
    let ratio = results
        .iter()
        .map(|(a, _)| a.path_length_m)
        .zip(&seeds)
        .map(|(p, s)| p / random(*s).straight_line_m())
        .fold(0.0, f64::max);
    println!("time ratio {}, path ratio {ratio}", sum.0 / sum.1);
    assert!(
        sum.0 <= 0.86 * sum.1,
        "mean {} s against {} s",
        sum.0 / 40.0,
        sum.1 / 40.0
    );
}

/// Case B at 5 × the default noise (issue: 1000 / 1000 at 1, 3 and 5 ×; here 30 seeds at
/// 5 ×), and the command smoother than move-to-point's under case B (README: 59.5 against
/// 100.4 rad/s; here seeds 0–19, each at most 0.72×).
#[test]
fn noise_and_smoothness() {
    let seeds: Vec<u64> = (0..30).collect();
    let loud = parallel(&seeds, |&seed| {
        let mut sc = Scenario::paper_case_b(seed);
        sc.disturbance = case_b_disturbance_scaled(5.0);
        agile(sc)
    });
    for (seed, s) in seeds.iter().zip(&loud) {
        assert!(s.reached, "seed {seed} at 5 × noise: {s:?}");
    }
    let b = parallel(&seeds[..20], |&seed| {
        let sc = Scenario::paper_case_b(seed);
        (agile(sc), point(sc))
    });
    let cv = b
        .iter()
        .map(|(a, p)| a.command_variation / p.command_variation)
        .fold(0.0, f64::max);
    println!("command variation ratio {cv}");
    for (seed, (a, p)) in seeds.iter().zip(&b) {
        assert!(a.reached, "seed {seed}: {a:?}");
        assert!(
            a.command_variation <= 0.72 * p.command_variation,
            "seed {seed}: {} against {}",
            a.command_variation,
            p.command_variation
        );
    }
}

/// `AGILE_F32` on an `f32` plant, and `AGILE_Q16` (feature `fixed`) on it too, arrive within
/// 0.05 s of the `f64` controller in case A.
#[test]
fn f32_and_q16_agree_with_f64() {
    let sc = Scenario::paper_case_a();
    let a = agile(sc);
    let b = Simulation::try_new(
        ROBOT_F32,
        Scenario::paper_case_a(),
        NavigatorConfig::default(),
        Fuzzy::new(&AGILE_F32),
    )
    .unwrap()
    .run(|_| {});
    assert!(b.reached, "{b:?}");
    assert!(
        (time(&a) - f64::from(time_f32(&b))).abs() < 0.05,
        "{a:?} {b:?}"
    );
    #[cfg(feature = "fixed")]
    {
        let q = Simulation::try_new(
            ROBOT_F32,
            Scenario::paper_case_a(),
            NavigatorConfig::default(),
            Fuzzy::new(&fuzzydrive::fixed_point::AGILE_Q16),
        )
        .unwrap()
        .run(|_| {});
        assert!(q.reached, "{q:?}");
        assert!(
            (time(&a) - f64::from(time_f32(&q))).abs() < 0.05,
            "{a:?} {q:?}"
        );
    }
}

fn time_f32(s: &Summary<f32>) -> f32 {
    s.time_to_goal_s.unwrap_or(f32::INFINITY)
}
