//! Closed-loop behaviour of the building blocks together: the saturation stall
//! documented on `Saturation::ClipEach`, seeded reproducibility of a whole
//! noisy run, and encoder odometry against the truth.
#![cfg(feature = "libm")]

use diffdrive::{
    DisturbanceConfig, Disturbances, Encoders, Geometry, Integrator, Odometry, Pose, Push,
    Saturation, Sigma, WheelLimits, WheelSpeeds, goal_errors,
};

const ROBOT: Geometry<f64> = Geometry::<f64>::new(0.05, 0.3);
const LIMITS: WheelLimits<f64> = WheelLimits::<f64>::new(20.0);

/// Proportional go-to-goal; returns the closest distance reached.
fn go_to_goal(policy: Saturation, goal: (f64, f64), start: Pose<f64>, seconds: f64) -> f64 {
    let mut pose = start;
    let mut best = f64::INFINITY;
    let steps = (seconds / 0.01) as usize;
    for _ in 0..steps {
        let e = goal_errors(pose, goal.0, goal.1);
        best = best.min(e.distance_m);
        let (fwd, turn) = (2.0 * e.distance_m, 10.0 * e.angle_error_rad);
        let cmd = LIMITS.saturate(WheelSpeeds::new(fwd + turn, fwd - turn), policy);
        pose = pose.step(ROBOT.twist(cmd), 0.01, Integrator::ExactArc);
    }
    best
}

#[test]
fn clip_each_stalls_a_proportional_controller_far_from_the_goal() {
    // Goal 50 m behind the robot.
    let start = Pose::new(0.0, 0.0, 0.0);
    let clipped = go_to_goal(Saturation::ClipEach, (-50.0, 1.0), start, 120.0);
    let scaled = go_to_goal(Saturation::ScaleBoth, (-50.0, 1.0), start, 120.0);
    let turn = go_to_goal(Saturation::TurnPriority, (-50.0, 1.0), start, 120.0);
    assert!(clipped > 49.0, "ClipEach never turns round: best {clipped}");
    assert!(scaled < 0.05, "ScaleBoth arrives: best {scaled}");
    assert!(turn < 0.05, "TurnPriority arrives: best {turn}");
}

fn noisy_run(seed: u64) -> (Pose<f64>, Pose<f64>) {
    let mut config = DisturbanceConfig::<f64>::none().with_pushes([Push::Impulse {
        at_s: 1.0,
        displacement: Pose::new(0.0, 0.2, 0.3),
    }]);
    config.wheel_noise = Sigma::Intensity(0.3);
    config.wheel_bias_radps = WheelSpeeds::new(0.1, 0.0);
    config.pose_rate_noise.theta = Sigma::Intensity(0.01);
    config.measurement_noise.x = Sigma::PerSample(0.02);
    config.measurement_noise.y = Sigma::PerSample(0.02);
    config.measurement_noise.theta = Sigma::PerSample(0.01);
    let mut d = Disturbances::try_new(config, seed).unwrap();
    let mut pose = Pose::new(0.0, 0.0, 0.0);
    let mut measured = pose;
    for _ in 0..100 {
        measured = d.measure(pose, 0.1);
        let e = goal_errors(measured, 3.0, 2.0);
        let (fwd, turn) = (10.0 * e.distance_m, 10.0 * e.angle_error_rad);
        let cmd = LIMITS.saturate(
            WheelSpeeds::new(fwd + turn, fwd - turn),
            Saturation::ScaleBoth,
        );
        for _ in 0..10 {
            let p = d.process(0.01);
            pose = p.apply_to_pose(pose.step(
                ROBOT.twist(p.apply_to_wheels(cmd)),
                0.01,
                Integrator::ExactArc,
            ));
        }
    }
    (pose, measured)
}

#[test]
fn a_noisy_run_is_reproducible_from_its_seed() {
    let (a, ma) = noisy_run(2024);
    let (b, mb) = noisy_run(2024);
    let (c, _) = noisy_run(2025);
    assert_eq!(
        [
            a.x_m.to_bits(),
            a.y_m.to_bits(),
            a.theta_rad.to_bits(),
            ma.x_m.to_bits()
        ],
        [
            b.x_m.to_bits(),
            b.y_m.to_bits(),
            b.theta_rad.to_bits(),
            mb.x_m.to_bits()
        ]
    );
    assert_ne!(a, c);
    assert!(goal_errors(a, 3.0, 2.0).distance_m < 0.3, "{a:?}");
}

#[test]
fn odometry_drifts_only_under_slip() {
    let run = |slip: f64| {
        let mut config = DisturbanceConfig::<f64>::none();
        config.pose_rate_noise.theta = Sigma::Intensity(slip);
        let mut d = Disturbances::try_new(config, 1).unwrap();
        let mut enc = Encoders::try_new(2048).unwrap();
        let mut odo = Odometry::try_new(ROBOT, 2048, enc.ticks(), Pose::default()).unwrap();
        let mut truth = Pose::default();
        let wheels = WheelSpeeds::new(10.0, 9.0);
        for k in 0..5000 {
            let p = d.process(0.001);
            let w = p.apply_to_wheels(wheels);
            enc.turn(w, 0.001);
            truth = p.apply_to_pose(truth.step(ROBOT.twist(w), 0.001, Integrator::ExactArc));
            if k % 20 == 19 {
                odo.update(enc.ticks());
            }
        }
        let o = odo.pose();
        (o.x_m - truth.x_m).hypot(o.y_m - truth.y_m)
    };
    let clean = run(0.0);
    let slipping = run(0.05);
    assert!(clean < 1e-3, "quantisation only: {clean}");
    assert!(
        slipping > 10.0 * clean,
        "slip is invisible to encoders: {slipping} vs {clean}"
    );
}
