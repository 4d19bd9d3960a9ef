//! Faults a robot meets, in closed loop (issue 19, part 4; the navigator's module docs,
//! "Faults"): a stalled or reversed encoder, a stuck wheel, a lost measurement, a pose that
//! teleports 1 m, a control period that overruns.
//!
//! The loop is the one a robot runs: the plant (motors, wheel noise, kinematics) turns the
//! wheels; encoders count ticks ([`Encoders`]); the firmware side reads them into odometry
//! ([`Odometry::read`]) and hands pose and wheel speeds to the navigator
//! ([`Measurement::odometry`]); or, for the pose sensor's faults, the navigator gets the true
//! pose with case B's measurement noise. A fault is injected at [`AT_S`], in the cruise.
//!
//! Each test checks: the fault is detected within its stated latency (or, for a fault within
//! the limits, not at all and the goal is still reached); from detection on the command is
//! zero; the robot comes to rest; nothing is NaN. (Before detection the commands are the
//! controller's own, within the saturation: a fault cannot push them past it.)

use fuzzydrive::controllers::{AGILE, Fuzzy, PAPER};
use fuzzydrive::diffdrive::{Disturbances, Encoders, Motors, Odometry, Pose, WheelSpeeds};
use fuzzydrive::navigator::{
    Fault, Goal, Measurement, Navigator, NavigatorConfig, Supervision, Wheel,
};
use fuzzydrive::scenario::{ROBOT, case_b_disturbance_scaled};

/// When the fault comes, s: the robot is cruising towards (20, 15).
const AT_S: f64 = 5.0;
/// Encoder resolution (after quadrature), ticks per wheel revolution.
const TICKS_PER_REV: u32 = 2048;
/// The run's length, s.
const RUN_S: f64 = 60.0;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Injected {
    None,
    /// The wheel's counter stops counting.
    StalledEncoder(Wheel),
    /// The wheel's counter counts backwards.
    ReversedEncoder(Wheel),
    /// The wheel stops turning (the encoder sees it).
    StuckWheel(Wheel),
    /// No reading for this many control steps.
    Lost(u32),
    /// The pose sensor reads 1 m off in x: for one step, or from then on.
    Jump {
        persistent: bool,
    },
    /// One control step comes this many periods late (the command is held meanwhile).
    Overrun(u32),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Sensing {
    /// Pose and wheel speeds from encoder odometry.
    Encoders,
    /// The true pose with case B's measurement noise; no wheel sensing.
    Pose,
}

/// How a run went.
#[derive(Debug)]
struct Run {
    /// The fault and the time it latched, s.
    fault: Option<(Fault, f64)>,
    /// True distance to the goal at the end (1 s after the arrival latch, 2 s after a fault, or
    /// at [`RUN_S`]), m.
    final_error_m: f64,
    /// Farthest the true position got from where it was at the injection, m.
    travel_after_m: f64,
    /// How far the estimate moved at the injection step, m.
    moved_at_injection_m: f64,
    /// Largest |true wheel speed| at the end, rad/s.
    final_wheels_radps: f64,
    /// Largest |estimate − true position| at a step after the injection without a fault, m.
    max_estimate_error_m: f64,
}

fn run(injected: Injected, sensing: Sensing, noise_scale: f64, seed: u64) -> Run {
    let robot = ROBOT;
    let tc = robot.control_period_s;
    let substeps = robot.plant_substeps;
    let plant_dt = robot.plant_dt_s();
    let mut nav =
        Navigator::new(robot, NavigatorConfig::default(), Fuzzy::new(PAPER)).expect("valid");
    let goal = Goal::new(20.0, 15.0);
    let mut noise = Disturbances::try_new(case_b_disturbance_scaled(noise_scale), seed).unwrap();
    let mut motors = Motors::new(robot.motor);
    let mut encoders = Encoders::<f64>::try_new(TICKS_PER_REV).unwrap();
    let mut odometry = Odometry::try_new(
        robot.geometry,
        TICKS_PER_REV,
        encoders.ticks(),
        Pose::default(),
    )
    .unwrap();
    let mut pose = Pose::default();
    let at_step = (AT_S / tc).round() as u32;
    let mut frozen = None;
    let mut at_injection = None;
    let mut out = Run {
        fault: None,
        final_error_m: f64::NAN,
        travel_after_m: 0.0,
        moved_at_injection_m: 0.0,
        final_wheels_radps: 0.0,
        max_estimate_error_m: 0.0,
    };
    let mut elapsed_periods = 1;
    let (mut arrived_steps, mut faulted_steps) = (0, 0);
    let mut previous_estimate = Pose::<f64>::default();
    let mut t = 0.0;
    for k in 0..(RUN_S / tc) as u32 {
        let after = k >= at_step;
        if k == at_step {
            at_injection = Some(pose);
        }
        // What the sensors read now.
        let mut ticks = encoders.ticks();
        if after {
            let start = *frozen.get_or_insert(ticks);
            let (count, c0) = match injected {
                Injected::StalledEncoder(Wheel::Right)
                | Injected::ReversedEncoder(Wheel::Right) => (&mut ticks.right, start.right),
                _ => (&mut ticks.left, start.left),
            };
            match injected {
                Injected::StalledEncoder(_) => *count = c0,
                Injected::ReversedEncoder(_) => *count = c0.wrapping_sub(count.wrapping_sub(c0)),
                _ => {}
            }
        }
        let elapsed_s = tc * f64::from(elapsed_periods);
        let mut m = match sensing {
            Sensing::Encoders => Measurement::odometry(odometry.read(ticks, elapsed_s), elapsed_s),
            Sensing::Pose => Measurement::pose(noise.measure(pose, tc), elapsed_s),
        };
        match injected {
            Injected::Lost(n) if after && k < at_step + n => m = Measurement::missing(elapsed_s),
            Injected::Jump { persistent } if k == at_step || (after && persistent) => {
                m.pose = m.pose.map(|p| Pose::new(p.x_m + 1.0, p.y_m, p.theta_rad));
            }
            _ => {}
        }
        let d = nav.update_with(m, &goal);
        let c = d.command;
        assert!(c.is_finite() && d.estimate.is_finite(), "step {k}: {d:?}");
        if k == at_step {
            let p = previous_estimate;
            out.moved_at_injection_m = (d.estimate.x_m - p.x_m).hypot(d.estimate.y_m - p.y_m);
        }
        previous_estimate = d.estimate;
        match (d.fault, out.fault) {
            (Some(f), None) => out.fault = Some((f, t)),
            (None, _) if after => {
                let e = (d.estimate.x_m - pose.x_m).hypot(d.estimate.y_m - pose.y_m);
                out.max_estimate_error_m = out.max_estimate_error_m.max(e);
            }
            _ => {}
        }
        if d.fault.is_some() {
            assert_eq!(c, WheelSpeeds::ZERO, "step {k}: a fault stops");
        }
        // The run ends 1 s after arrival, or 2 s after a fault.
        arrived_steps = if d.arrived { arrived_steps + 1 } else { 0 };
        faulted_steps += u32::from(d.fault.is_some());
        if arrived_steps > 100 || faulted_steps > 200 {
            break;
        }
        // The plant holds the command for one period (or several, if this step overran).
        elapsed_periods = match injected {
            Injected::Overrun(n) if k == at_step => n,
            _ => 1,
        };
        for _ in 0..substeps * elapsed_periods {
            let dist = noise.process(plant_dt);
            let mut wheels = dist.apply_to_wheels(motors.step(c, plant_dt));
            if let (true, Injected::StuckWheel(w)) = (after, injected) {
                match w {
                    Wheel::Right => wheels.right_radps = 0.0,
                    Wheel::Left => wheels.left_radps = 0.0,
                }
            }
            encoders.turn(wheels, plant_dt);
            pose = dist.apply_to_pose(pose.step(
                robot.geometry.twist(wheels),
                plant_dt,
                robot.integrator,
            ));
            assert!(pose.is_finite(), "step {k}: {pose:?}");
            if let Some(p) = at_injection {
                let far = (pose.x_m - p.x_m).hypot(pose.y_m - p.y_m);
                out.travel_after_m = out.travel_after_m.max(far);
            }
        }
        t += elapsed_s;
    }
    let w = motors.speeds();
    out.final_wheels_radps = w.right_radps.abs().max(w.left_radps.abs());
    out.final_error_m = (pose.x_m - goal.x_m).hypot(pose.y_m - goal.y_m);
    if injected != Injected::None {
        // The README's figures (`cargo test --test faults -- --nocapture`).
        eprintln!("{injected:?}, {sensing:?}, {noise_scale}×: {out:?}");
    }
    out
}

/// The fault latched `within_s` of the injection; the robot then stopped and stayed stopped.
#[track_caller]
fn stopped_by(r: &Run, fault: Fault, within_s: f64) {
    let Some((f, at)) = r.fault else {
        panic!("no fault detected: {r:?}")
    };
    assert_eq!(f, fault, "{r:?}");
    assert!(
        at >= AT_S - 1e-9 && at - AT_S <= within_s,
        "detected {:.3} s after the injection: {r:?}",
        at - AT_S
    );
    assert!(r.final_wheels_radps < 1e-6, "at rest: {r:?}");
}

/// No false alarm: 16 seeds per noise level (0×, 1×, 3× case B) and sensing, each judged by
/// its true distance 1 s after the arrival latch (at 3× noise the paper's controller may stop
/// outside the tolerance: the README's rare failures; only the absence of a fault is asserted
/// there). A measurement with more seeds: `FAULT_SEEDS=1000 cargo test --release --test faults
/// no_fault -- --nocapture` (2026-12-24: 6,000 runs, no fault, every goal at 0× and 1×
/// reached; 16 s).
#[test]
fn no_fault_without_one_and_the_goal_is_reached() {
    let seeds: u64 = std::env::var("FAULT_SEEDS").map_or(16, |s| s.parse().unwrap());
    for sensing in [Sensing::Encoders, Sensing::Pose] {
        for scale in [0.0, 1.0, 3.0] {
            let failed: Vec<_> = std::thread::scope(|s| {
                let halves: Vec<_> = (0..2u64)
                    .map(|h| {
                        s.spawn(move || {
                            (h * seeds / 2..(h + 1) * seeds / 2)
                                .filter_map(|seed| {
                                    let r = run(Injected::None, sensing, scale, seed);
                                    (r.fault.is_some() || (r.final_error_m >= 0.1 && scale <= 1.0))
                                        .then_some((seed, r))
                                })
                                .collect::<Vec<_>>()
                        })
                    })
                    .collect();
                halves.into_iter().flat_map(|h| h.join().unwrap()).collect()
            });
            let faults = failed.iter().filter(|(_, r)| r.fault.is_some()).count();
            eprintln!(
                "{sensing:?} {scale}×: {faults} faults in {seeds} runs, {} goals missed (judged at 0× and 1×)",
                failed.len() - faults
            );
            assert!(
                failed.is_empty(),
                "{sensing:?} {scale}×: {} of {seeds}: {failed:?}",
                failed.len()
            );
        }
    }
}

/// The wheel windows are 0.1 s: a wheel fault latches within two windows and a step.
const WHEEL_LATENCY_S: f64 = 0.21;

#[test]
fn a_stalled_encoder_stops_the_robot() {
    for w in [Wheel::Right, Wheel::Left] {
        let r = run(Injected::StalledEncoder(w), Sensing::Encoders, 1.0, 3);
        stopped_by(&r, Fault::WheelStalled(w), WHEEL_LATENCY_S);
        // At about 1 m/s: up to 0.15 s to detect, then the motors' run-down (measured 0.32 m).
        assert!(r.travel_after_m < 0.35, "{r:?}");
    }
}

#[test]
fn a_reversed_encoder_stops_the_robot() {
    for w in [Wheel::Right, Wheel::Left] {
        let r = run(Injected::ReversedEncoder(w), Sensing::Encoders, 1.0, 4);
        stopped_by(&r, Fault::WheelReversed(w), WHEEL_LATENCY_S);
        assert!(r.travel_after_m < 0.35, "{r:?}");
    }
}

#[test]
fn a_stuck_wheel_stops_the_robot() {
    for w in [Wheel::Right, Wheel::Left] {
        let r = run(Injected::StuckWheel(w), Sensing::Encoders, 1.0, 5);
        stopped_by(&r, Fault::WheelStalled(w), WHEEL_LATENCY_S);
        assert!(r.travel_after_m < 0.35, "{r:?}");
    }
}

#[test]
fn a_short_loss_is_bridged_and_a_long_one_stops_the_robot() {
    let max_coast_s = Supervision::<f64>::default().max_coast_s;
    for sensing in [Sensing::Encoders, Sensing::Pose] {
        // 0.15 s without a reading: dead reckoning bridges it.
        let r = run(Injected::Lost(15), sensing, 1.0, 6);
        assert!(
            r.fault.is_none() && r.final_error_m < 0.1,
            "{sensing:?}: {r:?}"
        );
        assert!(r.max_estimate_error_m < 0.1, "{sensing:?}: {r:?}");
        // 1 s: stopped once the coast limit is over.
        let r = run(Injected::Lost(100), sensing, 1.0, 6);
        stopped_by(&r, Fault::MeasurementLost, max_coast_s + 0.011);
        // 0.2 s of dead reckoning at about 1 m/s, then the run-down (measured 0.37 m).
        assert!(r.travel_after_m < 0.45, "{r:?}");
    }
}

#[test]
fn a_one_metre_jump_is_rejected_and_a_lasting_one_stops_the_robot() {
    let max_coast_s = Supervision::<f64>::default().max_coast_s;
    for scale in [1.0, 3.0] {
        let r = run(
            Injected::Jump { persistent: false },
            Sensing::Pose,
            scale,
            7,
        );
        assert!(
            r.fault.is_none() && r.final_error_m < 0.1,
            "{scale}×: {r:?}"
        );
        // The estimate did not follow the jump: at that step it moved as the robot did (about
        // 1 cm at 1 m/s), where taking the reading would have moved it 5 cm (5 % of 1 m).
        assert!(r.moved_at_injection_m < 0.02, "{scale}×: {r:?}");
        assert!(r.max_estimate_error_m < 0.05 * scale, "{scale}×: {r:?}");
        let r = run(Injected::Jump { persistent: true }, Sensing::Pose, scale, 7);
        stopped_by(&r, Fault::MeasurementJump, max_coast_s + 0.011);
        assert!(r.travel_after_m < 0.45, "{r:?}");
    }
}

#[test]
fn a_late_step_is_predicted_over_and_a_long_overrun_stops_the_robot() {
    for sensing in [Sensing::Encoders, Sensing::Pose] {
        // Three periods late: the prediction covers the true elapsed time. With encoder
        // odometry the estimate then stays within millimetres of the truth; predicted over
        // one period it would lag by the two missed ones, about 2 cm at 1 m/s.
        let r = run(Injected::Overrun(3), sensing, 1.0, 8);
        assert!(
            r.fault.is_none() && r.final_error_m < 0.1,
            "{sensing:?}: {r:?}"
        );
        if sensing == Sensing::Encoders {
            assert!(r.max_estimate_error_m < 0.01, "{r:?}");
        }
        // Ten: beyond the five of the default.
        let r = run(Injected::Overrun(10), sensing, 1.0, 8);
        stopped_by(&r, Fault::Overrun, 0.11);
    }
}

/// The AGILE controller through the same checks: the navigator's, not the controller's.
#[test]
fn the_checks_belong_to_the_navigator() {
    let mut nav = Navigator::new(ROBOT, NavigatorConfig::default(), Fuzzy::new(AGILE)).unwrap();
    let goal = Goal::new(20.0, 15.0);
    let m = |p| Measurement::pose(p, ROBOT.control_period_s);
    let d = nav.update_with(m(Pose::default()), &goal);
    assert!(d.fault.is_none() && d.command != WheelSpeeds::ZERO);
    // A non-finite pose is no pose; a NaN elapsed time is an overrun.
    let d = nav.update_with(m(Pose::new(f64::NAN, 0.0, 0.0)), &goal);
    assert!(d.fault.is_none() && d.estimate.is_finite(), "{d:?}");
    let d = nav.update_with(Measurement::pose(Pose::default(), f64::NAN), &goal);
    assert_eq!(
        (d.fault, d.command),
        (Some(Fault::Overrun), WheelSpeeds::ZERO)
    );
    // Cleared, it starts afresh from the next pose.
    nav.clear_fault();
    let d = nav.update_with(m(Pose::new(1.0, 1.0, 0.5)), &goal);
    assert_eq!((d.fault, d.estimate), (None, Pose::new(1.0, 1.0, 0.5)));
    assert!(d.command != WheelSpeeds::ZERO);
    // Without any pose yet there is nothing to steer on: zero, no latch and no fault, for as
    // long as it takes (a sensor that starts late); the time since the previous step is not
    // checked until then.
    let mut nav = Navigator::new(ROBOT, NavigatorConfig::default(), Fuzzy::new(AGILE)).unwrap();
    for _ in 0..100 {
        let d = nav.update_with(Measurement::missing(ROBOT.control_period_s), &goal);
        assert_eq!(
            (d.fault, d.command, d.arrived),
            (None, WheelSpeeds::ZERO, false)
        );
    }
    let d = nav.update_with(Measurement::pose(Pose::default(), 3600.0), &goal);
    assert!(d.fault.is_none() && d.command != WheelSpeeds::ZERO, "{d:?}");
    // So after clearing a fault: a pause of any length.
    let d = nav.update_with(Measurement::missing(f64::INFINITY), &goal);
    assert_eq!(d.fault, Some(Fault::Overrun));
    nav.clear_fault();
    let d = nav.update_with(Measurement::pose(Pose::default(), 60.0), &goal);
    assert!(d.fault.is_none() && d.command != WheelSpeeds::ZERO, "{d:?}");
    // Bad limits are configuration errors that name the parameter.
    let mut config = NavigatorConfig::<f64>::default();
    config.supervision.max_elapsed_periods = 0.5;
    let e = Navigator::new(ROBOT, config, Fuzzy::new(AGILE)).err();
    assert_eq!(e.map(|e| e.parameter()), Some("max_elapsed_periods"));
}
