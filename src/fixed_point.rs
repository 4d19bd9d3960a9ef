//! The paper's controller, and [`AGILE`], in Q16.16 fixed point (feature `fixed`, on by
//! default), for cores without an FPU.
//!
//! [`AGILE_Q16`] is [`AGILE`] quantised the same way (its accuracy is measured in
//! `tests/agile.rs`, not in the figures below, which are the paper's controller's).
//!
//! [`PAPER_Q16`] is [`PAPER`] with every parameter rounded to the nearest [`Q16`]
//! ([`Mamdani::quantize`]), so it follows any change to the `f64` controller. Its math backend
//! is [`NoMath`]: the controller has piecewise-linear shapes only, and nothing that needs
//! `exp` can be linked in.
//!
//! # Accuracy
//!
//! Against [`PAPER`] in `f64`, on the same (rounded) inputs, the wheel speeds of [`PAPER_Q16`]
//! differ by at most **3.3·10⁻³ rad/s**, 2.7·10⁻⁴ of the 12.5 rad/s output range, with the
//! exact centroid, and by as much with the 101-point centroid of [`PAPER_Q16_SAMPLED`] against
//! its `f64` twin; on a 134 × 134 grid of the input ranges (and 10 % beyond them) by
//! 2.1·10⁻³ rad/s (test `tests/fixed_point.rs`, which asserts these figures with a margin of a
//! few 2⁻¹⁶ steps). The largest differences are next to the vertices of the narrow angle-Zero
//! set (±0.2 rad): rounded to 2⁻¹⁶, the vertex 0.2 becomes 0.19999695, where the `f64` set
//! still has a degree of 1.5·10⁻⁵ and the Q16 one none. Inputs are rounded to 2⁻¹⁶
//! (1.5·10⁻⁵ rad, 1.5·10⁻⁵ m) first.
//!
//! # In the closed loop
//!
//! [`Fuzzy`]`<PaperControllerQ16>` is a [`Controller`] for `f32` and `f64` plants: the goal
//! errors are rounded to `Q16` ([`Q16::from_f32`], [`Q16::from_f64`]), the wheel speeds come
//! back as floats. The firmware runs it on a Cortex-M0 (see `examples/firmware`).
//!
//! [`Fuzzy`]: crate::controllers::Fuzzy
//! [`Controller`]: crate::navigator::Controller

use fuzzy_core::{Defuzz, Mamdani, Max, NoMath, Ops, Options, Product, Q16, Sum};

use crate::controllers::{AGILE, PAPER, TRACKER, TrackerEngine};

/// The shape of [`PAPER_Q16`]: as [`PaperController`](crate::controllers::PaperController),
/// in [`Q16`], without a math backend.
pub type PaperControllerQ16 = Mamdani<Q16, 2, 2, 3, 9, Ops, NoMath>;

/// The paper's controller in [`Q16`] with the exact centroid.
pub const PAPER_Q16: PaperControllerQ16 = PaperControllerQ16::quantize(&PAPER);

/// [`PAPER_Q16`] with MATLAB's 101-point centroid instead of the exact one.
pub const PAPER_Q16_SAMPLED: PaperControllerQ16 = PAPER_Q16.with_options(Options {
    defuzz: Defuzz::MATLAB,
    ..PAPER_Q16.options()
});

/// The shape of [`AGILE_Q16`]: as [`AgileController`](crate::controllers::AgileController),
/// in [`Q16`].
pub type AgileControllerQ16 = Mamdani<Q16, 2, 2, 7, 20, Ops<Product, Max, Product, Sum>, NoMath>;

/// [`AGILE`] in [`Q16`] (every parameter rounded to the nearest step), exact centroid.
pub const AGILE_Q16: AgileControllerQ16 = AgileControllerQ16::quantize(&AGILE);

/// The fuzzy tracker's engine [`TRACKER`] quantised to [`Q16`] (for a core without an FPU);
/// [`Tracker`](crate::controllers::Tracker) feeds it the tracking errors rounded to Q16.
pub const TRACKER_Q16: TrackerEngine<Q16> = TrackerEngine::<Q16>::quantize(&TRACKER);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_go_to_zero_at_the_goal() {
        let [r, l] = PAPER_Q16.eval(&[Q16::ZERO, Q16::ZERO]);
        assert!(
            r.to_f64().abs() < 1e-4 && l.to_f64().abs() < 1e-4,
            "{r} {l}"
        );
        let [r, l] = AGILE_Q16.eval(&[Q16::ZERO, Q16::ZERO]);
        assert!(
            r.to_f64().abs() < 1e-4 && l.to_f64().abs() < 1e-4,
            "{r} {l}"
        );
    }
}
