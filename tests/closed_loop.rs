//! The paper's scenario in closed loop (`fuzzydrive::sim`): case A, 1000 seeds of case B,
//! every start heading, seeded determinism, the arrival latch under a push, and the classical
//! baselines through the same harness.

use std::f64::consts::PI;

use fuzzydrive::baselines::{MoveToPoint, MoveToPose};
use fuzzydrive::controllers::{Fuzzy, PAPER};
use fuzzydrive::diffdrive::{Pose, Push};
use fuzzydrive::navigator::{Controller, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT, Scenario};
use fuzzydrive::sim::{Record, Simulation, Summary};

fn run<C: Controller<f64>, const P: usize>(
    scenario: Scenario<f64, P>,
    controller: C,
) -> Summary<f64> {
    Simulation::try_new(ROBOT, scenario, NavigatorConfig::default(), controller)
        .expect("valid configuration")
        .run(|_| {})
}

fn fuzzy<const P: usize>(scenario: Scenario<f64, P>) -> Summary<f64> {
    run(scenario, Fuzzy::new(PAPER))
}

/// `f(seed)` for every seed in `seeds`, on all cores.
fn parallel<T: Send>(seeds: std::ops::Range<u64>, f: impl Fn(u64) -> T + Sync) -> Vec<T> {
    let threads = std::thread::available_parallelism().map_or(1, usize::from) as u64;
    let (start, n) = (seeds.start, seeds.end - seeds.start);
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let f = &f;
                s.spawn(move || {
                    (start + t * n / threads..start + (t + 1) * n / threads)
                        .map(f)
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("no panic"))
            .collect()
    })
}

#[test]
fn case_a_reaches_comes_to_rest_and_keeps_to_the_line() {
    let sc = Scenario::paper_case_a();
    let mut last: Option<Record<f64>> = None;
    let s = Simulation::try_new(ROBOT, sc, NavigatorConfig::default(), Fuzzy::new(PAPER))
        .unwrap()
        .run(|r| last = Some(*r));
    println!("case A: {s:?}");
    assert!(s.reached, "{s:?}");
    assert!(s.final_error_m <= 0.1, "{s:?}");
    assert!(s.path_length_m <= 1.03 * sc.straight_line_m(), "{s:?}");
    // At rest: zero command, and the motors have spun down.
    assert_eq!(s.final_command, fuzzydrive::diffdrive::WheelSpeeds::ZERO);
    assert!(
        s.final_wheels.right_radps.abs() < 1e-3 && s.final_wheels.left_radps.abs() < 1e-3,
        "{s:?}"
    );
    assert!(last.is_some_and(|r| r.decision.arrived));
    // Never faster than the controller's F (the wheel limit is not needed).
    assert!(s.max_wheel_radps < 8.7, "{s:?}");
}

/// Case B at the default disturbance, 200 seeds here (the dev profile is slow); CI runs all
/// 1000 in release: `cargo run --release --example monte_carlo -- --check`.
#[test]
fn case_b_every_seed_reaches_the_goal() {
    let results = parallel(0..200, |seed| (seed, fuzzy(Scenario::paper_case_b(seed))));
    let failed: Vec<u64> = results
        .iter()
        .filter(|(_, s)| !s.reached)
        .map(|(k, _)| *k)
        .collect();
    assert!(failed.is_empty(), "failed seeds: {failed:?}");
    let worst = results
        .iter()
        .map(|(_, s)| s.final_error_m)
        .fold(0.0, f64::max);
    assert!(worst <= 0.1, "worst final error {worst}");
    let longest = results
        .iter()
        .map(|(_, s)| s.path_length_m)
        .fold(0.0, f64::max);
    assert!(longest <= 1.03 * 25.0, "longest path {longest}");
    println!("200/200 reached; worst final error {worst:.4} m, longest path {longest:.3} m");
}

/// Every start heading (including both sides of the ±π seam and facing exactly away from the
/// goal): reaches the goal, without circling or turning on the spot for long.
#[test]
fn every_start_heading_reaches_the_goal_without_limit_cycles() {
    let sc0 = Scenario::<f64>::paper_case_a();
    let towards = (sc0.goal_y_m).atan2(sc0.goal_x_m);
    let away = fuzzydrive::diffdrive::wrap_angle(towards + PI);
    let mut headings: Vec<f64> = (0..72)
        .map(|k| -PI + f64::from(k + 1) * 2.0 * PI / 72.0)
        .collect();
    headings.extend([PI, -PI + 1e-9, away, away + 1e-9, away - 1e-9]);
    for theta in headings {
        let mut sc = sc0;
        sc.start.theta_rad = theta;
        let s = fuzzy(sc);
        let alpha0 = fuzzydrive::diffdrive::wrap_angle(towards - theta).abs();
        assert!(s.reached, "θ0 = {theta}: {s:?}");
        // Turning: the initial heading error plus a little; no full circles.
        assert!(
            s.turned_rad <= alpha0 + 1.0,
            "θ0 = {theta}: turned {} rad",
            s.turned_rad
        );
        // Time: the straight run plus turning round at most.
        assert!(s.time_to_goal_s.unwrap() <= 45.0, "θ0 = {theta}: {s:?}");
        // Path: turning round on a ~0.9 m radius costs a few metres at most.
        assert!(
            s.path_length_m <= 1.2 * sc.straight_line_m(),
            "θ0 = {theta}: {s:?}"
        );
    }
}

fn records(seed: u64) -> Vec<Record<f64>> {
    Simulation::try_new(
        ROBOT,
        Scenario::paper_case_b(seed),
        NavigatorConfig::default(),
        Fuzzy::new(PAPER),
    )
    .unwrap()
    .collect()
}

fn bits(r: &Record<f64>) -> Vec<u64> {
    let p = |p: &Pose<f64>| [p.x_m.to_bits(), p.y_m.to_bits(), p.theta_rad.to_bits()];
    let d = &r.decision;
    [
        p(&r.pose).to_vec(),
        p(&r.measured).to_vec(),
        p(&d.estimate).to_vec(),
        vec![
            r.time_s.to_bits(),
            d.command.right_radps.to_bits(),
            d.command.left_radps.to_bits(),
            r.wheels.right_radps.to_bits(),
            r.wheels.left_radps.to_bits(),
            d.errors.angle_error_rad.to_bits(),
            u64::from(d.arrived),
        ],
    ]
    .concat()
}

#[test]
fn the_same_seed_gives_the_same_run_bit_for_bit() {
    let a = records(42);
    let b = records(42);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(bits(x), bits(y), "step {}", x.step);
    }
    let c = records(43);
    assert!(
        a.iter().zip(&c).any(|(x, y)| bits(x) != bits(y)),
        "another seed, another run"
    );
}

/// Pushed 0.5 m back along its approach after it has stopped, the robot leaves the latch,
/// comes back and stops again. (A push that puts the goal abeam within about half a metre is
/// not recovered: there the paper's tables circle the goal; see docs/simulation.md.)
#[test]
fn a_push_after_arrival_is_recovered() {
    let base = Scenario::<f64>::paper_case_b(5);
    let mut sc = base.with_disturbance(base.disturbance.with_pushes([Push::Impulse {
        at_s: 40.0,
        displacement: Pose::new(-0.4, -0.3, 0.0),
    }]));
    // A long dwell, so that the run is still going when the push comes at 40 s.
    sc.dwell_s = 8.0;
    let mut pushed_far = 0.0_f64;
    let s = Simulation::try_new(ROBOT, sc, NavigatorConfig::default(), Fuzzy::new(PAPER))
        .unwrap()
        .run(|r| {
            if r.time_s > 40.0 {
                pushed_far = pushed_far.max(r.true_errors.distance_m);
            }
        });
    assert!(pushed_far > 0.45, "the push moved it: {pushed_far}");
    assert!(s.reached && s.final_error_m <= 0.1, "{s:?}");
    assert!(
        s.time_to_goal_s.unwrap() > 40.0,
        "the run ends after the recovery: {s:?}"
    );
}

#[test]
fn the_baselines_reach_the_goal_through_the_same_harness() {
    let g = ROBOT.geometry;
    let heading = 15.0_f64.atan2(20.0);
    for sc in [Scenario::paper_case_a(), Scenario::paper_case_b(3)] {
        let p = run(sc, MoveToPoint::corke(g));
        let q = run(sc, MoveToPose::standard(g, heading).unwrap());
        for s in [p, q] {
            assert!(s.reached && s.final_error_m <= 0.1, "{s:?}");
            assert!(s.path_length_m <= 1.03 * sc.straight_line_m(), "{s:?}");
            assert!(s.max_wheel_radps <= 10.0, "saturated to the limit: {s:?}");
        }
    }
    // Facing away: move-to-point turns round (turn priority), move-to-pose backs up.
    let mut sc = Scenario::paper_case_a();
    sc.start.theta_rad = heading + PI;
    assert!(run(sc, MoveToPoint::corke(g)).reached);
    assert!(run(sc, MoveToPose::standard(g, heading).unwrap()).reached);
}

/// The README's figures for case A and case B (seed 1), the runs of
/// `cargo run --release --example go_to_goal [-- --disturbance --seed 1]`, to the digits the
/// README prints (each within half its last digit).
#[test]
fn readme_figures_of_cases_a_and_b() {
    // (case, summary, time to goal s, final error m, path m, effort rad²/s)
    for (case, s, time_s, error_m, path_m, effort) in [
        (
            "A",
            fuzzy(Scenario::paper_case_a()),
            37.06,
            0.049,
            24.97,
            3872.0,
        ),
        (
            "B",
            fuzzy(Scenario::paper_case_b(1)),
            34.78,
            0.001,
            24.99,
            3892.0,
        ),
    ] {
        println!("case {case}: {s:?}");
        let near = |x: f64, want: f64, half_digit: f64| (x - want).abs() <= half_digit;
        assert!(s.reached, "case {case}: {s:?}");
        let t = s.time_to_goal_s.expect("reached");
        assert!(
            near(t, time_s, 0.005),
            "case {case}: time to goal {t} s, README {time_s}"
        );
        assert!(
            near(s.final_error_m, error_m, 5e-4),
            "case {case}: final error {} m, README {error_m}",
            s.final_error_m
        );
        assert!(
            near(s.path_length_m, path_m, 5e-3),
            "case {case}: path {} m, README {path_m}",
            s.path_length_m
        );
        assert!(
            near(s.control_effort, effort, 0.5),
            "case {case}: effort {}, README {effort}",
            s.control_effort
        );
        // "wheel speeds ≤ 8.67 rad/s": F alone.
        assert!(
            s.max_wheel_radps <= 8.67 + 5e-3,
            "case {case}: {}",
            s.max_wheel_radps
        );
    }
}
