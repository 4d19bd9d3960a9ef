//! The number type the engine computes in, and the math backend for smooth shapes.
//!
//! The engine itself needs only `+ − × ÷`, comparisons and a few constants ([`Real`]): that is
//! all that piecewise-linear shapes, the operators, the exact and sampled centroid and the
//! Sugeno weighted average use, so a fixed-point type fits without touching the engine.
//! Shapes that need `exp` or `pow` (gaussmf, gbellmf, sigmf, ...) go through a separate,
//! explicit [`Math`] backend chosen as a type parameter of the engine. Nothing is chosen by
//! method-name shadowing: host tests run exactly the maths the firmware runs.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// A number the fuzzy engine can compute with.
///
/// Implemented for `f32` and `f64`. Every operation the engine's hot path performs is listed
/// here; none of them needs `exp`, `pow` or square roots.
pub trait Real:
    Copy
    + PartialOrd
    + Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 0.5.
    const HALF: Self;

    /// The nearest representable value (saturating for bounded types). Used for constants
    /// such as quadrature nodes, never on values that came from the caller.
    fn from_f64(x: f64) -> Self;
    /// The value as `f64` (for logging, tests and error reports).
    fn to_f64(self) -> f64;
    /// `n` as this type (saturating for bounded types).
    fn from_u32(n: u32) -> Self;
    /// Whether the value is NaN. Always `false` for types without NaN.
    fn is_nan(self) -> bool;
    /// Whether the value is neither NaN nor infinite.
    fn is_finite(self) -> bool;

    /// `self × 0.5`.
    #[inline]
    fn half(self) -> Self {
        self * Self::HALF
    }
    /// The smaller of the two (`self` if they compare equal or either is NaN; the engine
    /// never passes NaN here).
    #[inline]
    fn min(self, other: Self) -> Self {
        if other < self { other } else { self }
    }
    /// The larger of the two (`self` if they compare equal or either is NaN; the engine never
    /// passes NaN here).
    #[inline]
    fn max(self, other: Self) -> Self {
        if other > self { other } else { self }
    }
    /// The absolute value.
    #[inline]
    fn abs(self) -> Self {
        if self < Self::ZERO { -self } else { self }
    }
    /// Sample `i` of `n + 1` equally spaced points from `lo` to `hi` (`step` = (hi − lo)/n):
    /// `lo + step·i`, the way MATLAB places a sampled defuzzifier's points. Fixed-point types
    /// override it to round once from the exact position, so a rounded `step` does not drift
    /// across the range (the last sample is then `hi` exactly).
    ///
    /// An override must not decrease as `i` grows, nor give NaN for a valid range: the sampled
    /// defuzzifiers take the samples where a set can be non-zero as one stretch.
    #[inline]
    fn grid_point(lo: Self, hi: Self, step: Self, i: u32, n: u32) -> Self {
        let _ = (hi, n);
        lo + step * Self::from_u32(i)
    }
    /// `self` limited to `[lo, hi]`; NaN stays NaN (±∞ become the range ends).
    ///
    /// NaN is not mapped to a range end on purpose: a defuzzifier's result passes through
    /// here, and a NaN that reaches the engine's last step is replaced by the output's
    /// [`NoFire`](crate::NoFire) value with [`Status::NonFinite`](crate::Status::NonFinite),
    /// not turned into `lo` (for a wheel speed on [−2.5, 10] rad/s, a reverse command).
    #[inline]
    fn clamp_to(self, lo: Self, hi: Self) -> Self {
        if self < lo {
            lo
        } else if self > hi {
            hi
        } else {
            self
        }
    }
}

macro_rules! impl_real_float {
    ($t:ty) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const HALF: Self = 0.5;
            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn from_u32(n: u32) -> Self {
                n as $t
            }
            #[inline]
            fn is_nan(self) -> bool {
                <$t>::is_nan(self)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
        }
    };
}
impl_real_float!(f32);
impl_real_float!(f64);

/// The transcendental functions that smooth membership functions need.
///
/// A backend is a zero-sized type chosen explicitly as the engine's `M` parameter:
/// [`Libm`] (feature `libm`, the default), `Micromath` (feature `micromath`, `f32` only, fast
/// approximations) or [`NoMath`] (no smooth shapes; an engine that uses one fails to build).
pub trait Math<T> {
    /// `false` only for [`NoMath`]: configurations with smooth shapes are then rejected.
    const AVAILABLE: bool = true;
    /// eˣ.
    fn exp(x: T) -> T;
    /// xʸ for x ≥ 0.
    fn powf(x: T, y: T) -> T;
    /// cos x (radians).
    fn cos(x: T) -> T;
    /// ln x for x > 0 (the Tsukamoto inverse of a sigmoid); by default from `exp` by Newton's
    /// method (a backend should give its own).
    #[inline]
    fn ln(x: T) -> T
    where
        T: Real,
    {
        // Halley's iteration on eʸ = x from y = 0: cubic convergence; 40 steps reach any
        // x in the range of an f64 (|ln x| < 710) to rounding.
        let two = T::ONE + T::ONE;
        let mut y = T::ZERO;
        for _ in 0..40 {
            let e = Self::exp(y);
            let step = two * (x - e) / (x + e);
            y = y + step;
            if step.abs() <= T::from_f64(1e-15) * (T::ONE + y.abs()) {
                break;
            }
        }
        y
    }
    /// √x for x ≥ 0 (the hedges `somewhat` and `seldom`); by default `powf(x, ½)`.
    #[inline]
    fn sqrt(x: T) -> T
    where
        T: Real,
    {
        Self::powf(x, T::ONE.half())
    }
}

/// No transcendental functions: only piecewise-linear shapes can be used.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NoMath;

impl<T: Real> Math<T> for NoMath {
    const AVAILABLE: bool = false;
    /// Never called: configurations that would need it are rejected. Returns 0.
    #[inline]
    fn exp(_: T) -> T {
        T::ZERO
    }
    /// Never called: configurations that would need it are rejected. Returns 0.
    #[inline]
    fn powf(_: T, _: T) -> T {
        T::ZERO
    }
    /// Never called: configurations that would need it are rejected. Returns 0.
    #[inline]
    fn cos(_: T) -> T {
        T::ZERO
    }
}

/// The `libm` crate: correctly rounded to within 1 ulp, pure Rust, identical on every target.
#[cfg(feature = "libm")]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Libm;

#[cfg(feature = "libm")]
impl Math<f64> for Libm {
    #[inline]
    fn exp(x: f64) -> f64 {
        libm::exp(x)
    }
    #[inline]
    fn powf(x: f64, y: f64) -> f64 {
        libm::pow(x, y)
    }
    #[inline]
    fn cos(x: f64) -> f64 {
        libm::cos(x)
    }
    #[inline]
    fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    #[inline]
    fn ln(x: f64) -> f64 {
        libm::log(x)
    }
}

#[cfg(feature = "libm")]
impl Math<f32> for Libm {
    #[inline]
    fn exp(x: f32) -> f32 {
        libm::expf(x)
    }
    #[inline]
    fn powf(x: f32, y: f32) -> f32 {
        libm::powf(x, y)
    }
    #[inline]
    fn cos(x: f32) -> f32 {
        libm::cosf(x)
    }
    #[inline]
    fn sqrt(x: f32) -> f32 {
        libm::sqrtf(x)
    }
    #[inline]
    fn ln(x: f32) -> f32 {
        libm::logf(x)
    }
}

/// The `micromath` crate: fast `f32` approximations (relative error of `exp` and `powf` about
/// 1e-3 to 1e-2, see micromath's docs); much cheaper than `libm` on cores without an FPU for
/// `f64`. For `f64` it computes in `f32`.
#[cfg(feature = "micromath")]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Micromath;

/// `f64` through `f32`: the smooth shapes then have `f32` (micromath) accuracy.
#[cfg(feature = "micromath")]
impl Math<f64> for Micromath {
    #[inline]
    fn exp(x: f64) -> f64 {
        f64::from(<Self as Math<f32>>::exp(x as f32))
    }
    #[inline]
    fn powf(x: f64, y: f64) -> f64 {
        f64::from(<Self as Math<f32>>::powf(x as f32, y as f32))
    }
    #[inline]
    fn cos(x: f64) -> f64 {
        f64::from(<Self as Math<f32>>::cos(x as f32))
    }
    #[inline]
    fn sqrt(x: f64) -> f64 {
        f64::from(<Self as Math<f32>>::sqrt(x as f32))
    }
    #[inline]
    fn ln(x: f64) -> f64 {
        f64::from(<Self as Math<f32>>::ln(x as f32))
    }
}

/// micromath's `exp` sets the result's exponent bits directly and does not handle results
/// near the ends of the `f32` range (a debug assertion fires, and a release build returns a
/// wrong value, NaN included, for arguments near 88.7). The arguments are therefore limited:
/// beyond ±87 the result is `∞` or 0 (e⁸⁷ ≈ 6·10³⁷; every membership function then has
/// its limit value to far better than micromath's accuracy).
#[cfg(feature = "micromath")]
impl Math<f32> for Micromath {
    #[inline]
    fn exp(x: f32) -> f32 {
        if x > 87.0 {
            f32::INFINITY
        } else if x < -87.0 {
            0.0
        } else if x.is_nan() {
            x
        } else {
            micromath::F32(x).exp().0
        }
    }
    /// xʸ = e^(y·ln x) (as micromath computes it), with the same limits as [`Self::exp`];
    /// 0ʸ is 0 for y > 0, 1 for y = 0 and ∞ for y < 0.
    #[inline]
    fn powf(x: f32, y: f32) -> f32 {
        if x > 0.0 {
            <Self as Math<f32>>::exp(y * micromath::F32(x).ln().0)
        } else if x == 0.0 {
            if y > 0.0 {
                0.0
            } else if y == 0.0 {
                1.0
            } else {
                f32::INFINITY
            }
        } else {
            f32::NAN
        }
    }
    #[inline]
    fn cos(x: f32) -> f32 {
        micromath::F32(x).cos().0
    }
    /// micromath's approximate square root (a bit trick, within about 6 %) and one Newton
    /// step (within about 0.2 %); 0 below 0.
    #[inline]
    fn sqrt(x: f32) -> f32 {
        if x > 0.0 {
            let y = micromath::F32(x).sqrt().0;
            0.5 * (y + x / y)
        } else {
            0.0
        }
    }
    /// micromath's approximate natural logarithm.
    #[inline]
    fn ln(x: f32) -> f32 {
        micromath::F32(x).ln().0
    }
}

/// The backend an engine uses when none is named: [`Libm`] with feature `libm` (the default),
/// else `Micromath` with feature `micromath`, else [`NoMath`].
#[cfg(feature = "libm")]
pub type DefaultMath = Libm;
/// The backend an engine uses when none is named: [`Libm`] with feature `libm` (the default),
/// else `Micromath` with feature `micromath`, else [`NoMath`].
#[cfg(all(not(feature = "libm"), feature = "micromath"))]
pub type DefaultMath = Micromath;
/// The backend an engine uses when none is named: [`Libm`] with feature `libm` (the default),
/// else `Micromath` with feature `micromath`, else [`NoMath`].
#[cfg(not(any(feature = "libm", feature = "micromath")))]
pub type DefaultMath = NoMath;

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;

    #[test]
    fn min_max_clamp() {
        assert_eq!(Real::min(2.0f64, 1.0), 1.0);
        assert_eq!(Real::max(2.0f32, 3.0), 3.0);
        assert!(Real::clamp_to(f64::NAN, 0.0, 1.0).is_nan());
        assert!(Real::clamp_to(f32::NAN, 0.0, 1.0).is_nan());
        assert_eq!(Real::clamp_to(f64::INFINITY, 0.0, 1.0), 1.0);
        assert_eq!(Real::clamp_to(f64::NEG_INFINITY, 0.0, 1.0), 0.0);
        assert_eq!(Real::clamp_to(-0.5f64, 0.0, 1.0), 0.0);
        assert_eq!(Real::clamp_to(0.25f64, 0.0, 1.0), 0.25);
        assert_eq!(Real::abs(-2.5f64), 2.5);
    }

    #[cfg(feature = "libm")]
    #[test]
    fn libm_backend() {
        assert!((<Libm as Math<f64>>::exp(1.0) - core::f64::consts::E).abs() < 1e-15);
        assert!((<Libm as Math<f32>>::powf(2.0, 10.0) - 1024.0).abs() < 1e-3);
    }

    #[cfg(feature = "micromath")]
    #[test]
    fn micromath_backend() {
        let e = <Micromath as Math<f32>>::exp(1.0);
        assert!((e - core::f32::consts::E).abs() < 0.02, "{e}");
        let p = <Micromath as Math<f32>>::powf(2.0, 3.0);
        assert!((p - 8.0).abs() < 0.1, "{p}");
        // Over the whole argument range: no assertion, no NaN, never decreasing.
        let mut last = 0.0f32;
        for i in -40_000..=40_000 {
            let x = i as f32 * 0.005;
            let e = <Micromath as Math<f32>>::exp(x);
            assert!(!e.is_nan() && e >= last, "exp({x}) = {e} after {last}");
            last = e;
        }
        assert_eq!(<Micromath as Math<f32>>::exp(f32::INFINITY), f32::INFINITY);
        assert_eq!(<Micromath as Math<f32>>::exp(f32::NEG_INFINITY), 0.0);
        assert_eq!(<Micromath as Math<f32>>::powf(0.0, 2.0), 0.0);
        assert_eq!(<Micromath as Math<f32>>::powf(0.0, 0.0), 1.0);
        assert_eq!(<Micromath as Math<f32>>::powf(1e30, 10.0), f32::INFINITY);
        assert_eq!(<Micromath as Math<f32>>::powf(1e-30, 10.0), 0.0);
    }
}
