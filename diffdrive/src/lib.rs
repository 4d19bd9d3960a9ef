#![doc = include_str!("../README.md")]
#![no_std]
// docs.rs: each item shows the features it needs.
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]

mod encoder;
mod error;
mod float;
mod goal;
mod kinematics;
mod limits;
mod motor;
mod noise;
mod tracking;
mod trajectory;

pub use encoder::{Encoders, Odometry, OdometryReading, Ticks};
pub use error::Error;
pub use float::{Float, wrap_angle};
pub use goal::{GoalErrors, goal_errors};
pub use kinematics::{Geometry, Integrator, Pose, PoseRate, Twist, WheelSpeeds};
pub use limits::{Saturation, WheelLimits};
pub use motor::{MotorModel, Motors};
pub use noise::{
    DisturbanceConfig, Disturbances, Gaussian, PoseSigma, ProcessDisturbance, Push, Sigma,
};
pub use tracking::{TrackingErrors, tracking_errors};
pub use trajectory::{Circle, FigureEight, Line, Reference, Trajectory};
