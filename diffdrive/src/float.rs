//! The number trait [`Float`] and its explicit math backend.
//!
//! Every transcendental function this crate uses goes through [`Float`], which is
//! implemented for `f32` and `f64` with the pure-Rust [`libm`](https://docs.rs/libm)
//! crate (feature `libm`, on by default). There is no method-name shadowing: host
//! tests and firmware run the very same code, so a seeded run is bit-identical on
//! both. Without the `libm` feature `Float` has no implementations; the data types
//! and the `const` constructors still compile.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

pub(crate) mod sealed {
    /// Keeps [`Float`](super::Float) closed, so methods can be added without a
    /// breaking change, and carries the crate-internal helpers.
    pub trait Sealed: Sized {
        /// A uniform sample in (0, 1] from the generator: 24 random bits for
        /// `f32`, 53 for `f64`. Never 0, so `ln` of it is finite.
        fn unit_open_closed(rng: &mut rand_xoshiro::Xoshiro128PlusPlus) -> Self;
    }
}

/// A floating-point number type (`f32` or `f64`) with the math this crate needs.
///
/// Sealed: implemented for `f32` and `f64` when the `libm` feature is on. All
/// functions are `libm`'s, which are pure Rust and give the same bits on every
/// target; see the README's accuracy notes.
pub trait Float:
    sealed::Sealed
    + Copy
    + PartialEq
    + PartialOrd
    + Default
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
    /// 2.
    const TWO: Self;
    /// 0.5.
    const HALF: Self;
    /// π (the float nearest to it).
    const PI: Self;
    /// 2π, exactly twice [`Float::PI`].
    const TAU: Self;
    /// Positive infinity.
    const INFINITY: Self;

    /// Converts an `f32` constant (exact for both types).
    fn from_f32(x: f32) -> Self;
    /// Converts an integer (exact for `f64`; rounded to 24 bits for `f32`).
    fn from_i32(x: i32) -> Self;
    /// Truncates towards zero, saturating at the `i32` range; NaN gives 0.
    fn to_i32(self) -> i32;
    /// `true` unless NaN or ±∞.
    fn is_finite(self) -> bool;
    /// |x|.
    fn abs(self) -> Self;
    /// √x, correctly rounded.
    fn sqrt(self) -> Self;
    /// sin x.
    fn sin(self) -> Self;
    /// cos x.
    fn cos(self) -> Self;
    /// The four-quadrant arctangent of `self / x` (`self` is y), in [−π, π].
    fn atan2(self, x: Self) -> Self;
    /// √(x² + y²) without undue overflow or underflow.
    fn hypot(self, y: Self) -> Self;
    /// eˣ − 1, accurate near 0.
    fn exp_m1(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// Largest integer not greater than x.
    fn floor(self) -> Self;
    /// IEEE 754 remainder `self − n·y` with n the integer nearest to `self / y`
    /// (exact, result in [−|y|/2, |y|/2]).
    fn remainder(self, y: Self) -> Self;

    /// The smaller of two numbers (`other` if either is NaN).
    #[inline]
    fn min_of(self, other: Self) -> Self {
        if self < other { self } else { other }
    }
    /// The larger of two numbers (`other` if either is NaN).
    #[inline]
    fn max_of(self, other: Self) -> Self {
        if self > other { self } else { other }
    }
    /// Limits to `[-limit, limit]` (`limit` ≥ 0; NaN gives `-limit`).
    #[inline]
    fn clamp_abs(self, limit: Self) -> Self {
        self.min_of(limit).max_of(-limit)
    }
}

#[cfg(feature = "libm")]
macro_rules! impl_float {
    ($t:ty, $bits:literal, $shift:literal, $next:ident,
     sqrt = $sqrt:ident, sin = $sin:ident, cos = $cos:ident, atan2 = $atan2:ident,
     hypot = $hypot:ident, expm1 = $expm1:ident, ln = $ln:ident, floor = $floor:ident,
     fabs = $fabs:ident, remainder = $remainder:ident) => {
        impl sealed::Sealed for $t {
            #[inline]
            fn unit_open_closed(rng: &mut rand_xoshiro::Xoshiro128PlusPlus) -> Self {
                use rand_core::Rng as _;
                // The top `$bits` bits, plus one: k in 1..=2^bits, exact in $t.
                let k = (rng.$next() >> $shift) + 1;
                k as $t * (1.0 / (1u64 << $bits) as $t)
            }
        }

        impl Float for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::f64::consts::PI as $t;
            const TAU: Self = 2.0 * (core::f64::consts::PI as $t);
            const INFINITY: Self = <$t>::INFINITY;

            #[inline]
            fn from_f32(x: f32) -> Self {
                x as $t
            }
            #[inline]
            fn from_i32(x: i32) -> Self {
                x as $t
            }
            #[inline]
            fn to_i32(self) -> i32 {
                self as i32
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            fn abs(self) -> Self {
                libm::$fabs(self)
            }
            #[inline]
            fn sqrt(self) -> Self {
                libm::$sqrt(self)
            }
            #[inline]
            fn sin(self) -> Self {
                libm::$sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                libm::$cos(self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                libm::$atan2(self, x)
            }
            #[inline]
            fn hypot(self, y: Self) -> Self {
                libm::$hypot(self, y)
            }
            #[inline]
            fn exp_m1(self) -> Self {
                libm::$expm1(self)
            }
            #[inline]
            fn ln(self) -> Self {
                libm::$ln(self)
            }
            #[inline]
            fn floor(self) -> Self {
                libm::$floor(self)
            }
            #[inline]
            fn remainder(self, y: Self) -> Self {
                libm::$remainder(self, y)
            }
        }
    };
}

#[cfg(feature = "libm")]
impl_float!(
    f32,
    24,
    8,
    next_u32,
    sqrt = sqrtf,
    sin = sinf,
    cos = cosf,
    atan2 = atan2f,
    hypot = hypotf,
    expm1 = expm1f,
    ln = logf,
    floor = floorf,
    fabs = fabsf,
    remainder = remainderf
);
#[cfg(feature = "libm")]
impl_float!(
    f64,
    53,
    11,
    next_u64,
    sqrt = sqrt,
    sin = sin,
    cos = cos,
    atan2 = atan2,
    hypot = hypot,
    expm1 = expm1,
    ln = log,
    floor = floor,
    fabs = fabs,
    remainder = remainder
);

/// Wraps an angle to (−π, π] (π itself is kept, −π becomes π).
///
/// Exact: the result differs from `angle_rad` by an integer multiple of the
/// float 2π ([`Float::TAU`]), computed with the exact IEEE remainder, so it is
/// correct across the ±π seam and for large angles. A NaN or infinite angle has
/// no direction and gives 0, so it cannot poison later arithmetic.
///
/// ```
/// use diffdrive::wrap_angle;
/// use core::f64::consts::PI;
/// assert_eq!(wrap_angle(3.0 * PI), PI);
/// assert_eq!(wrap_angle(-PI), PI);
/// assert!((wrap_angle(-3.5 * PI) - 0.5 * PI).abs() < 1e-12);
/// assert_eq!(wrap_angle(f64::NAN), 0.0);
/// ```
#[inline]
pub fn wrap_angle<T: Float>(angle_rad: T) -> T {
    if !angle_rad.is_finite() {
        return T::ZERO;
    }
    if angle_rad > -T::PI && angle_rad <= T::PI {
        return angle_rad;
    }
    let r = angle_rad.remainder(T::TAU); // in [−π, π]
    if r <= -T::PI { r + T::TAU } else { r }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn wrap_keeps_the_half_open_range() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(0.0_f64), 0.0);
        // Just past the seam on either side.
        assert!((wrap_angle(PI + 1e-9) - (-PI + 1e-9)).abs() < 1e-15);
        assert!((wrap_angle(-PI - 1e-9) - (PI - 1e-9)).abs() < 1e-15);
        assert_eq!(wrap_angle(-PI + 1e-9), -PI + 1e-9);
        for k in -50..50 {
            let a = f64::from(k) * 0.37;
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            let turns = (a - w) / (2.0 * PI);
            assert!((turns - libm::round(turns)).abs() < 1e-9, "{a} -> {w}");
        }
    }

    #[test]
    fn wrap_handles_non_finite_and_huge() {
        assert_eq!(wrap_angle(f32::NAN), 0.0);
        assert_eq!(wrap_angle(f64::INFINITY), 0.0);
        assert_eq!(wrap_angle(f64::NEG_INFINITY), 0.0);
        let w = wrap_angle(1e300_f64);
        assert!(w > -PI && w <= PI);
        let w = wrap_angle(-3.0e38_f32);
        assert!(w > -core::f32::consts::PI && w <= core::f32::consts::PI);
    }

    #[test]
    fn unit_samples_are_in_open_closed_interval() {
        use rand_core::SeedableRng;
        use sealed::Sealed;
        let mut rng = rand_xoshiro::Xoshiro128PlusPlus::seed_from_u64(1);
        for _ in 0..10_000 {
            let a = f32::unit_open_closed(&mut rng);
            let b = f64::unit_open_closed(&mut rng);
            assert!(a > 0.0 && a <= 1.0);
            assert!(b > 0.0 && b <= 1.0);
        }
    }
}
