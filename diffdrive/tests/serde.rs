//! Serde round trips of the configurations and value types (feature `serde`).
#![cfg(feature = "serde")]

use core::fmt::Debug;

use serde::Serialize;
use serde::de::DeserializeOwned;

use diffdrive::{
    DisturbanceConfig, Geometry, GoalErrors, Integrator, MotorModel, Pose, PoseSigma, Push,
    Reference, Saturation, Sigma, Ticks, Twist, WheelLimits, WheelSpeeds,
};

/// `value` written to JSON and read back.
fn round_trip<V: Serialize + DeserializeOwned + PartialEq + Debug>(value: &V) -> V {
    let json = serde_json::to_string(value).unwrap();
    let back: V = serde_json::from_str(&json).unwrap();
    assert_eq!(&back, value, "{json}");
    back
}

#[test]
fn configurations_and_values_round_trip() {
    round_trip(&Geometry::<f64>::new(0.05, 0.3));
    round_trip(&Geometry::<f32>::new(0.05, 0.3));
    round_trip(&WheelLimits::<f64>::new(10.0));
    round_trip(&MotorModel::<f64>::new(0.1, 40.0));
    round_trip(&Pose::new(1.0, -2.0, 0.5));
    round_trip(&WheelSpeeds::new(3.0, -4.0));
    round_trip(&Twist::new(0.4, -0.2));
    round_trip(&GoalErrors::<f64>::default());
    round_trip(&Reference::<f64>::default());
    round_trip(&Ticks { right: 7, left: -3 });
    round_trip(&Saturation::TurnPriority);
    round_trip(&Integrator::default());
    let config = DisturbanceConfig::<f64>::none().with_pushes([
        Push::Step {
            start_s: 1.0,
            end_s: 2.0,
            wheels_radps: WheelSpeeds::new(0.5, -0.5),
        },
        Push::Impulse {
            at_s: 3.0,
            displacement: Pose::new(0.1, 0.0, 0.2),
        },
    ]);
    let config = DisturbanceConfig {
        wheel_noise: Sigma::Intensity(0.2),
        measurement_noise: PoseSigma {
            x: Sigma::PerSample(0.01),
            y: Sigma::PerSample(0.01),
            theta: Sigma::PerSample(0.02),
        },
        ..config
    };
    round_trip(&config);
    let json = serde_json::to_string(&config).unwrap();
    let err = serde_json::from_str::<DisturbanceConfig<f64, 3>>(&json).unwrap_err();
    assert!(err.to_string().contains("an array of length 3"), "{err}");
}

#[test]
fn deserialising_checks_what_the_constructors_check() {
    let err =
        serde_json::from_str::<Geometry<f64>>(r#"{"wheel_radius_m":0.0,"track_width_m":0.3}"#)
            .unwrap_err();
    assert!(err.to_string().contains("wheel_radius_m"), "{err}");
    let err = serde_json::from_str::<WheelLimits<f32>>(r#"{"max_radps":-1.0}"#).unwrap_err();
    assert!(err.to_string().contains("max_radps"), "{err}");
    let err = serde_json::from_str::<MotorModel<f64>>(
        r#"{"time_constant_s":-0.1,"max_accel_radps2":1.0}"#,
    )
    .unwrap_err();
    assert!(err.to_string().contains("time_constant_s"), "{err}");
}
