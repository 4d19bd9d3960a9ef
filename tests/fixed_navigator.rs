//! The whole loop in Q16.16 fixed point (issue 17, part 4): plant, disturbances, navigator,
//! goal errors, encoder odometry and the paper's controller all in `Q16` (integer arithmetic
//! only: CORDIC `sin`/`cos`/`atan2`, `diffdrive`'s `Float` for `Q16`), against the same loop in
//! `f64` on the same scenarios and seeds.
#![cfg(all(feature = "fixed", feature = "libm"))]

use fuzzydrive::controllers::{Fuzzy, PAPER};
use fuzzydrive::diffdrive::{Encoders, Motors, Odometry, Pose, Ticks, WheelSpeeds};
use fuzzydrive::fixed_point::PAPER_Q16;
use fuzzydrive::fuzzy_core::Q16;
use fuzzydrive::navigator::{Fault, Goal, Measurement, Navigator, NavigatorConfig, Wheel};
use fuzzydrive::scenario::{ROBOT, ROBOT_Q16, Scenario};
use fuzzydrive::sim::{Simulation, Summary};

fn q16(scenario: Scenario<Q16>) -> Summary<Q16> {
    Simulation::try_new(
        ROBOT_Q16,
        scenario,
        NavigatorConfig::default(),
        Fuzzy::new(PAPER_Q16),
    )
    .unwrap()
    .run(|record| {
        let c = record.decision.command;
        let limit = ROBOT_Q16.limits.max_radps();
        assert!(
            c.right_radps.abs() <= limit && c.left_radps.abs() <= limit,
            "{c:?}"
        );
    })
}

fn f64_run(scenario: Scenario<f64>) -> Summary<f64> {
    Simulation::try_new(
        ROBOT,
        scenario,
        NavigatorConfig::default(),
        Fuzzy::new(PAPER),
    )
    .unwrap()
    .run(|_| {})
}

/// Case A: the Q16 loop arrives within 0.1 s of the `f64` one (its clock is the Q16 control
/// period, 0.0099945 s: the step counts are compared) and as close to the goal.
#[test]
fn case_a_in_q16_as_in_f64() {
    let a = q16(Scenario::paper_case_a());
    let b = f64_run(Scenario::paper_case_a());
    println!("Q16: {a:?}\nf64: {b:?}");
    assert!(a.reached && b.reached);
    // Steps until the arrival latch (the run ends a fixed time after it).
    let arrival = |time_to_goal_s: f64, period_s: f64| (time_to_goal_s / period_s).round();
    let qa = arrival(
        a.time_to_goal_s.unwrap().to_f64(),
        ROBOT_Q16.control_period_s.to_f64(),
    );
    let fa = arrival(b.time_to_goal_s.unwrap(), ROBOT.control_period_s);
    assert!((qa - fa).abs() <= 10.0, "Q16 {qa} steps, f64 {fa}");
    assert!((a.final_error_m.to_f64() - b.final_error_m).abs() < 0.01);
    assert!((a.path_length_m.to_f64() - b.path_length_m).abs() < 0.05);
}

/// Case B: every one of 100 seeds reaches the goal in Q16 as in `f64` (the noise is drawn in
/// each type, so the runs differ seed by seed), and the mean time to the goal agrees within
/// 0.2 s.
#[test]
fn case_b_in_q16_as_in_f64() {
    let (mut n_q, mut n_f, mut t_q, mut t_f) = (0, 0, 0.0, 0.0);
    let seeds = 100;
    for seed in 0..seeds {
        let a = q16(Scenario::paper_case_b(seed));
        let b = f64_run(Scenario::paper_case_b(seed));
        n_q += usize::from(a.reached);
        n_f += usize::from(b.reached);
        t_q += a.time_to_goal_s.map_or(0.0, Q16::to_f64);
        t_f += b.time_to_goal_s.unwrap_or(0.0);
    }
    let (t_q, t_f) = (t_q / seeds as f64, t_f / seeds as f64);
    println!("reached: Q16 {n_q}, f64 {n_f}; mean time to goal: Q16 {t_q:.3} s, f64 {t_f:.3} s");
    assert_eq!((n_q, n_f), (100, 100));
    assert!((t_q - t_f).abs() < 0.2, "{t_q} {t_f}");
}

/// A robot with wheel encoders, everything in Q16: encoders → odometry → navigator. The right
/// encoder stops counting at 5 s: the wheel check stops the robot within 0.15 s, as in `f64`
/// (`tests/faults.rs`); a lost pose stops it 0.2 s after the last reading.
#[test]
fn faults_are_caught_in_q16() {
    let robot = ROBOT_Q16;
    let tc = robot.control_period_s;
    let goal = Goal::new(Q16::from_int(20), Q16::from_int(15));
    let run = |stall: bool| -> (Option<Fault>, u32) {
        let mut nav =
            Navigator::new(robot, NavigatorConfig::default(), Fuzzy::new(PAPER_Q16)).unwrap();
        let mut motors = Motors::new(robot.motor);
        let mut encoders = Encoders::<Q16>::try_new(2048).unwrap();
        let mut odometry =
            Odometry::try_new(robot.geometry, 2048, encoders.ticks(), Pose::default()).unwrap();
        let mut pose = Pose::default();
        let mut frozen: Option<Ticks> = None;
        let mut command = WheelSpeeds::ZERO;
        for k in 0..1000u32 {
            let mut ticks = encoders.ticks();
            let m = if k >= 500 {
                if stall {
                    ticks.right = frozen.get_or_insert(ticks).right;
                    Measurement::odometry(odometry.read(ticks, tc), tc)
                } else {
                    Measurement::missing(tc)
                }
            } else {
                Measurement::odometry(odometry.read(ticks, tc), tc)
            };
            let d = nav.update_with(m, &goal);
            if let Some(f) = d.fault {
                assert_eq!(d.command, WheelSpeeds::ZERO);
                return (Some(f), k - 500);
            }
            command = d.command;
            let wheels = motors.step(command, tc);
            encoders.turn(wheels, tc);
            pose = pose.step(
                robot.geometry.twist(wheels),
                tc,
                fuzzydrive::diffdrive::Integrator::ExactArc,
            );
        }
        let _ = (pose, command);
        (None, 0)
    };
    let (fault, steps) = run(true);
    println!("stalled encoder: {fault:?} after {steps} steps");
    assert_eq!(fault, Some(Fault::WheelStalled(Wheel::Right)));
    assert!(steps <= 15, "{steps} steps");
    let (fault, steps) = run(false);
    println!("lost pose: {fault:?} after {steps} steps");
    assert_eq!(fault, Some(Fault::MeasurementLost));
    assert!((19..=21).contains(&steps), "{steps} steps");
}

/// `Q16` counts time up to 32,768 s·2⁰, and a run's clock is control periods: a run longer
/// than 327 s at 10 ms could never end, and is refused when it is built.
#[test]
fn a_run_beyond_q16_time_is_refused() {
    let mut scenario = Scenario::<Q16>::paper_case_a();
    let build = |s| {
        Simulation::try_new(
            ROBOT_Q16,
            s,
            NavigatorConfig::default(),
            Fuzzy::new(PAPER_Q16),
        )
        .map(|_| ())
    };
    scenario.max_time_s = Q16::from_int(400);
    assert_eq!(build(scenario).unwrap_err().parameter(), "max_time_s");
    scenario.max_time_s = Q16::from_int(300);
    assert!(build(scenario).is_ok());
}
