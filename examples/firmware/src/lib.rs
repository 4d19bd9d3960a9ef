//! The paper's go-to-goal controller on emulated Cortex-M boards: the closed loop of case B,
//! the cost of one inference and the panic-freedom of the control step. See `README.md`.
//!
//! | target | QEMU board | core | controller |
//! |---|---|---|---|
//! | `thumbv7em-none-eabihf` (default) | `mps2-an386` | Cortex-M4F | `f32` ([`Controller::F32`]) |
//! | `thumbv6m-none-eabi` | `microbit` | Cortex-M0, no FPU | Q16.16 ([`Controller::Q16`]) |
//!
//! The features `f32` and `q16` force a number type on either target; the feature `agile` runs
//! [`AGILE`](fuzzydrive::controllers::AGILE) (`AGILE_F32` or `AGILE_Q16`) instead of the
//! paper's controller, the feature `track` the fuzzy tracker on the figure-eight
//! (`TRACKER_F32` or `TRACKER_Q16`), and the feature `fixed` the paper's controller with the
//! navigator, plant and noise in Q16.16 as well ([`Controller::Fixed`]: no floating point).
#![no_std]

pub mod board;
pub mod line_follower;
pub mod mission;

pub use mission::Controller;

/// The controller of this build: the `f32` or `q16` feature, else `f32` with an FPU and Q16
/// without.
pub const CONTROLLER: Controller = {
    let q16 = if cfg!(feature = "q16") {
        true
    } else {
        !(cfg!(feature = "f32") || cfg!(target_abi = "eabihf"))
    };
    match (cfg!(feature = "track"), cfg!(feature = "agile"), q16) {
        _ if cfg!(feature = "fixed") => Controller::Fixed,
        (true, _, false) => Controller::TrackF32,
        (true, _, true) => Controller::TrackQ16,
        (false, false, false) => Controller::F32,
        (false, false, true) => Controller::Q16,
        (false, true, false) => Controller::AgileF32,
        (false, true, true) => Controller::AgileQ16,
    }
};

#[cfg(all(feature = "f32", feature = "q16"))]
compile_error!("choose one controller: the features `f32` and `q16` exclude each other");
