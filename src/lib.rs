#![doc = include_str!("../README.md")]
#![no_std]
// docs.rs: each item shows the features it needs.
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]

pub use diffdrive;
pub use fuzzy_core;

pub mod baselines;
#[cfg(feature = "libm")]
pub mod battery;
pub mod control_loop;
pub mod controllers;
pub mod error;
#[cfg(feature = "fixed")]
pub mod fixed_point;
pub mod motor_driver;
pub mod navigator;
pub mod scenario;
pub mod sim;
pub mod tracking;
