//! The number trait [`Float`] and its explicit math backend.
//!
//! Every transcendental function this crate uses goes through [`Float`], which is
//! implemented for `f32` and `f64` with the pure-Rust [`libm`](https://docs.rs/libm)
//! crate (feature `libm`, on by default), and for the Q16.16 fixed-point
//! `Q16` (`fuzzy_core::Q16`) of `fuzzy-core` in integer arithmetic (feature `fixed`). There
//! is no method-name shadowing: host tests and firmware run the very same code, so a
//! seeded run is bit-identical on both. Without either feature `Float` has no
//! implementations; the data types and the `const` constructors still compile.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

pub(crate) mod sealed {
    /// Keeps [`Float`](super::Float) closed, so methods can be added without a
    /// breaking change, and carries the crate-internal helpers.
    pub trait Sealed: Sized {
        /// A uniform sample in (0, 1] from the generator: 24 random bits for
        /// `f32`, 53 for `f64`. Never 0, so `ln` of it is finite.
        fn unit_open_closed(rng: &mut rand_xoshiro::Xoshiro128PlusPlus) -> Self;
        /// sin(h)/h, exact to rounding for every h (no 0/0): the series 1 − h²/6 + h⁴/120
        /// near 0, where the quotient would lose precision to rounding and the series is
        /// still exact to it (|h| < 10⁻³ in floating point; |h| < 0.5 in `Q16`, whose 2⁻¹⁶
        /// steps make sin(h)/h of a small h coarse, and where the series' next term is below
        /// 2⁻¹⁸).
        fn sinc(h: Self) -> Self;
        /// The encoders' scale for `ticks_per_rev` (≥ 1) counts per turn, in the form exact
        /// enough for the type: the angle of a tick, 2π/N, in floating point; ticks per
        /// radian, N/2π, in `Q16` (2π/N in whole steps of 2⁻¹⁶ would be off by up to half a
        /// step: 0.5 % at N = 16384). `None` if the type cannot hold it.
        fn tick_scale(ticks_per_rev: u32) -> Option<Self>;
        /// `ticks` as a wheel angle, rad, on the scale of [`tick_scale`](Self::tick_scale).
        fn ticks_to_rad(ticks: i32, scale: Self) -> Self;
        /// A wheel angle, rad, in ticks (with a fraction), on that scale.
        fn rad_to_ticks(rad: Self, scale: Self) -> Self;
        /// The angle of one tick, rad, on that scale.
        fn rad_per_tick(scale: Self) -> Self;
    }
}

/// A number type (`f32`, `f64` or Q16.16 fixed point) with the math this crate needs.
///
/// Sealed: implemented for `f32` and `f64` when the `libm` feature is on, where all
/// functions are `libm`'s, which are pure Rust and give the same bits on every
/// target (see the README's accuracy notes); and for `Q16` (`fuzzy_core::Q16`) when the
/// `fixed` feature is on, in integer arithmetic (CORDIC `sin`/`cos`/`atan2`/`hypot`
/// within 2⁻¹⁶, correctly rounded `sqrt`; `Q16`'s methods state their accuracy). A `Q16` is never NaN or infinite: it saturates at ±32768, and
/// [`Float::INFINITY`] is its largest value.
///
/// What that means for settings in `Q16`: a limit meant as "none" (`INFINITY`) is a finite
/// one (an acceleration limit of `Q16::MAX` still caps a step of 10 ms at 327 rad/s, far above
/// any wheel), a square above 32,768 saturates (the navigator's jump gate is off for a
/// `max_jump_m` above 181 m), and where floating point would overflow to infinity (a pose
/// step, a distance) `Q16` saturates instead.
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
    /// x · ½: the same value as `self * Self::HALF`, without a multiplication where the type
    /// has a cheaper way (`Q16`: a shift).
    #[inline]
    fn half(self) -> Self {
        self * Self::HALF
    }
    /// √x, correctly rounded.
    fn sqrt(self) -> Self;
    /// sin x.
    fn sin(self) -> Self;
    /// cos x.
    fn cos(self) -> Self;
    /// (sin x, cos x): the same values as [`sin`](Self::sin) and [`cos`](Self::cos), in one
    /// evaluation where the type has one (`Q16`: one CORDIC rotation for both).
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// The four-quadrant arctangent of `self / x` (`self` is y), in [−π, π].
    fn atan2(self, x: Self) -> Self;
    /// √(x² + y²) without undue overflow or underflow.
    fn hypot(self, y: Self) -> Self;
    /// The polar form of the vector (`self`, `y`): (`self.hypot(y)`, `y.atan2(self)`), the
    /// same values, in one evaluation where the type has one (`Q16`: one CORDIC pass).
    #[inline]
    fn polar(self, y: Self) -> (Self, Self) {
        (self.hypot(y), y.atan2(self))
    }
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
            #[inline]
            fn tick_scale(ticks_per_rev: u32) -> Option<Self> {
                let n = i32::try_from(ticks_per_rev).unwrap_or(i32::MAX);
                Some(<Self as Float>::TAU / n as $t)
            }
            #[inline]
            fn ticks_to_rad(ticks: i32, scale: Self) -> Self {
                ticks as $t * scale
            }
            #[inline]
            fn rad_to_ticks(rad: Self, scale: Self) -> Self {
                rad / scale
            }
            #[inline]
            fn rad_per_tick(scale: Self) -> Self {
                scale
            }
            #[inline]
            fn sinc(h: Self) -> Self {
                if libm::$fabs(h) < 1e-3_f32 as $t {
                    let h2 = h * h;
                    // 1 − h²/6 + h⁴/120; the next term is below 2e-22 here.
                    1.0 - h2 / 6.0 + h2 * h2 / 120.0
                } else {
                    libm::$sin(h) / h
                }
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

#[cfg(feature = "fixed")]
mod q16 {
    use super::{Float, sealed};
    use fuzzy_core::Q16;

    impl sealed::Sealed for Q16 {
        /// The top 16 bits, plus one step: k·2⁻¹⁶ for k in 1..=2¹⁶.
        #[inline]
        fn unit_open_closed(rng: &mut rand_xoshiro::Xoshiro128PlusPlus) -> Self {
            use rand_core::Rng as _;
            Q16::from_bits(((rng.next_u32() >> 16) + 1) as i32)
        }
        /// N/2π ticks per radian: 2¹⁶/2π in 2⁻¹⁶ is 683,565,275.6, so N·683,565,276/2¹⁶,
        /// rounded, is N/2π within 2⁻¹⁶ plus 6·10⁻¹⁰ of it. `None` above N = 205,887 (more
        /// than 32,767 ticks per radian).
        #[inline]
        fn tick_scale(ticks_per_rev: u32) -> Option<Self> {
            let bits = (u64::from(ticks_per_rev) * 683_565_276 + (1 << 15)) >> 16;
            i32::try_from(bits)
                .ok()
                .filter(|&b| b > 0)
                .map(Q16::from_bits)
        }
        /// ticks ÷ (ticks per radian): one rounding (a `Q16` of more than 32,767 ticks
        /// saturates).
        #[inline]
        fn ticks_to_rad(ticks: i32, scale: Self) -> Self {
            Q16::from_int(ticks) / scale
        }
        #[inline]
        fn rad_to_ticks(rad: Self, scale: Self) -> Self {
            rad * scale
        }
        #[inline]
        fn rad_per_tick(scale: Self) -> Self {
            Q16::ONE / scale
        }
        /// In integer arithmetic below |h| = 0.5 (within 2⁻¹⁶: the terms are rounded once,
        /// and h⁶/5040 < 2⁻¹⁸ there); `sin(h) / h` above.
        #[inline]
        fn sinc(h: Self) -> Self {
            let b = h.to_bits();
            if b.unsigned_abs() < 1 << 15 {
                // h² and h⁴ in 2⁻¹⁶ (|h| < 2¹⁵ bits: the products fit), then h²/6 − h⁴/120 in
                // 2⁻³² (times 2¹⁶/6 and 2¹⁶/120, below 2²⁸), rounded once.
                let h2 = (b * b + (1 << 15)) >> 16;
                let h4 = (h2 * h2 + (1 << 15)) >> 16;
                let terms = h2 * 10_923 - h4 * 546;
                Q16::from_bits((1 << 16) - ((terms + (1 << 15)) >> 16))
            } else {
                Q16::sin(h) / h
            }
        }
    }

    /// Q16.16 fixed point: every function in integer arithmetic (see [`Q16`]'s methods for
    /// their accuracy), never NaN, saturating at ±32768.
    impl Float for Q16 {
        const ZERO: Self = Q16::ZERO;
        const ONE: Self = Q16::ONE;
        const TWO: Self = Q16::from_int(2);
        const HALF: Self = Q16::from_bits(1 << 15);
        const PI: Self = Q16::PI;
        /// Exactly twice [`Q16::PI`] (one step below the nearest `Q16` to 2π).
        const TAU: Self = Q16::from_bits(2 * Q16::PI.to_bits());
        /// `Q16::MAX`: a `Q16` saturates rather than overflowing to infinity.
        const INFINITY: Self = Q16::MAX;

        #[inline]
        fn from_f32(x: f32) -> Self {
            Q16::from_f32(x)
        }
        #[inline]
        fn from_i32(x: i32) -> Self {
            Q16::from_int(x)
        }
        /// Truncates towards zero.
        #[inline]
        fn to_i32(self) -> i32 {
            let b = self.to_bits();
            if b < 0 {
                -((-(b as i64)) >> 16) as i32
            } else {
                b >> 16
            }
        }
        #[inline]
        fn is_finite(self) -> bool {
            true
        }
        #[inline]
        fn abs(self) -> Self {
            Q16::abs(self)
        }
        /// A shift, rounded as `× 0.5` is (to nearest, ties away from zero).
        #[inline]
        fn half(self) -> Self {
            fuzzy_core::Real::half(self)
        }
        #[inline]
        fn sqrt(self) -> Self {
            Q16::sqrt(self)
        }
        #[inline]
        fn sin(self) -> Self {
            Q16::sin(self)
        }
        #[inline]
        fn cos(self) -> Self {
            Q16::cos(self)
        }
        #[inline]
        fn sin_cos(self) -> (Self, Self) {
            Q16::sin_cos(self)
        }
        #[inline]
        fn atan2(self, x: Self) -> Self {
            Q16::atan2(self, x)
        }
        #[inline]
        fn hypot(self, y: Self) -> Self {
            Q16::hypot(self, y)
        }
        #[inline]
        fn polar(self, y: Self) -> (Self, Self) {
            Q16::polar(self, y)
        }
        #[inline]
        fn exp_m1(self) -> Self {
            Q16::exp_m1(self)
        }
        #[inline]
        fn ln(self) -> Self {
            Q16::ln(self)
        }
        #[inline]
        fn floor(self) -> Self {
            Q16::floor(self)
        }
        #[inline]
        fn remainder(self, y: Self) -> Self {
            Q16::remainder(self, y)
        }
    }
}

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

#[cfg(all(test, feature = "fixed", feature = "libm"))]
mod q16_tests {
    use super::sealed::Sealed;
    use super::*;
    use crate::{Integrator, Pose, Twist, goal_errors};
    use fuzzy_core::Q16;

    const STEP: f64 = 1.0 / 65536.0;

    #[test]
    fn constants_and_conversions() {
        assert_eq!(
            <Q16 as Float>::TAU.to_bits(),
            2 * <Q16 as Float>::PI.to_bits()
        );
        assert_eq!(<Q16 as Float>::INFINITY, Q16::MAX);
        assert_eq!(Float::to_i32(Q16::from_f64(-2.75)), -2);
        assert_eq!(Float::to_i32(Q16::from_f64(2.75)), 2);
        assert_eq!(Float::to_i32(Q16::MIN), -32768);
        assert_eq!(<Q16 as Float>::half(Q16::from_bits(-3)), Q16::from_bits(-2));
        assert_eq!(<Q16 as Float>::half(Q16::from_bits(3)), Q16::from_bits(2));
    }

    #[test]
    fn sinc_within_a_step() {
        for b in (-(4 << 16)..(4 << 16)).step_by(37) {
            let h = Q16::from_bits(b);
            let x = h.to_f64();
            let want = if x == 0.0 { 1.0 } else { libm::sin(x) / x };
            let got = <Q16 as Sealed>::sinc(h).to_f64();
            // sin(h)/h above 0.5: the sine's step over h.
            let bound = if x.abs() < 0.5 {
                STEP
            } else {
                2.0 * STEP / x.abs() + STEP
            };
            assert!(
                (got - want).abs() <= bound,
                "sinc({x}) = {got}, want {want}"
            );
        }
    }

    #[test]
    fn wrap_keeps_the_half_open_range() {
        let pi = <Q16 as Float>::PI;
        for b in (i32::MIN..=i32::MAX).step_by(65_521) {
            let w = wrap_angle(Q16::from_bits(b));
            assert!(w > -pi && w <= pi, "{b} -> {w}");
        }
        assert_eq!(wrap_angle(pi), pi);
        assert_eq!(wrap_angle(-pi), pi);
    }

    #[test]
    fn a_step_and_the_goal_errors_as_in_f64() {
        let p = Pose::new(1.0, -2.0, 0.3_f64);
        let t = Twist::new(0.87, 0.4_f64);
        let q = Pose::new(Q16::from_f64(1.0), Q16::from_f64(-2.0), Q16::from_f64(0.3));
        let tq = Twist::new(Q16::from_f64(0.87), Q16::from_f64(0.4));
        let (mut a, mut b) = (p, q);
        for _ in 0..1000 {
            a = a.step(t, 0.01, Integrator::ExactArc);
            b = b.step(tq, Q16::from_f64(0.01), Integrator::ExactArc);
        }
        // 1000 steps of 0.0099945 s (the Q16 period) against 0.01 s: 5.5 ms at 0.87 m/s, some
        // 4.8 mm apart from the clock alone, the rest rounding.
        let d = libm::hypot(a.x_m - b.x_m.to_f64(), a.y_m - b.y_m.to_f64());
        assert!(d < 0.01, "{a:?} {b:?}");
        let e = goal_errors(b, Q16::from_int(20), Q16::from_int(15));
        let f = goal_errors(
            Pose::new(b.x_m.to_f64(), b.y_m.to_f64(), b.theta_rad.to_f64()),
            20.0,
            15.0,
        );
        assert!((e.distance_m.to_f64() - f.distance_m).abs() <= 2.0 * STEP);
        assert!((e.angle_error_rad.to_f64() - f.angle_error_rad).abs() <= 3.0 * STEP);
    }
}
