//! A host regression pin: a whole noisy closed-loop run (`f64`, seed 2024, a push, every noise
//! channel) pinned to the bits it produced on the host. Nothing runs this scenario on a device;
//! if it fails, the plant, the disturbances or `libm` now compute different bits than when it
//! was pinned, and a seed no longer gives the run it used to.
//!
//! Host against device is checked by `scripts/firmware.sh` instead, on another run: the paper's
//! case B in `f32` through this crate's plant and disturbances, compared bit for bit with the
//! host on Cortex-M0 and Cortex-M4F under QEMU.
#![cfg(feature = "libm")]

use diffdrive::{
    DisturbanceConfig, Disturbances, Geometry, Integrator, MotorModel, Motors, Pose, Push,
    Saturation, Sigma, WheelLimits, WheelSpeeds, goal_errors,
};

fn run() -> (Pose<f64>, Pose<f64>) {
    let robot = Geometry::<f64>::new(0.05, 0.3);
    let limits = WheelLimits::<f64>::new(20.0);
    let mut config = DisturbanceConfig::<f64>::none().with_pushes([Push::Impulse {
        at_s: 1.0,
        displacement: Pose::new(0.0, 0.2, 0.3),
    }]);
    config.wheel_noise = Sigma::Intensity(0.3);
    config.pose_rate_noise.theta = Sigma::Intensity(0.01);
    config.measurement_noise.x = Sigma::PerSample(0.02);
    config.measurement_noise.theta = Sigma::PerSample(0.01);
    let mut d = Disturbances::try_new(config, 2024).unwrap();
    let mut motors = Motors::new(MotorModel::<f64>::new(0.05, 100.0));
    let mut pose = Pose::new(0.0, 0.0, 0.0);
    let mut measured = pose;
    for _ in 0..100 {
        measured = d.measure(pose, 0.1);
        let e = goal_errors(measured, 3.0, 2.0);
        let (fwd, turn) = (10.0 * e.distance_m, 10.0 * e.angle_error_rad);
        let cmd = limits.saturate(
            WheelSpeeds::new(fwd + turn, fwd - turn),
            Saturation::TurnPriority,
        );
        for _ in 0..10 {
            let p = d.process(0.01);
            let w = p.apply_to_wheels(motors.step(cmd, 0.01));
            pose = p.apply_to_pose(pose.step(robot.twist(w), 0.01, Integrator::Rk4));
        }
    }
    (pose, measured)
}

#[test]
fn run_matches_its_pinned_bits() {
    let (p, m) = run();
    assert_eq!(
        [
            p.x_m.to_bits(),
            p.y_m.to_bits(),
            p.theta_rad.to_bits(),
            m.x_m.to_bits()
        ],
        [
            0x4007_b7d6_a59d_60e0,
            0x3fff_ac6b_01a2_6fab,
            0x3fdf_d6e0_a0bd_c8ca,
            0x4007_9ceb_4be1_281e
        ]
    );
}
