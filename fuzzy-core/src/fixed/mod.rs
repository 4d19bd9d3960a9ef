//! The saturating Q16.16 fixed-point number type [`Q16`] (feature `fixed`).
//!
//! The type, its conversions and operators are here; the multiply and divide kernels are in
//! [`arith`], the elementary functions (`sin_cos`, `atan2`, `hypot`, `sqrt`, `exp_m1`, `ln`, ...)
//! in [`math`], and the conversion of `f64` engines to `Q16` ones in [`quantize`].

mod arith;
mod math;
mod quantize;

use core::fmt;
use core::ops::{Add, Div, Mul, Neg, Sub};

#[cfg(any(feature = "libm", feature = "micromath"))]
use crate::num::Math;
use crate::num::Real;

/// A saturating Q16.16 fixed-point number for cores without an FPU (feature `fixed`).
///
/// The engine needs only `+ − × ÷` and comparisons ([`Real`]), so piecewise-linear shapes, every
/// operator, the exact and sampled centroid and the Sugeno weighted average run in `Q16`
/// unchanged. Smooth shapes work too with [`Libm`](crate::Libm) (through `f64`, slowly); on a
/// microcontroller use [`NoMath`](crate::NoMath), which rejects them when the engine is built.
///
/// # Arithmetic
///
/// A `Q16` is an `i32` counting 2⁻¹⁶: range [−32768, 32768 − 2⁻¹⁶], resolution 2⁻¹⁶ ≈ 1.5·10⁻⁵.
///
/// * `+`, `−` and negation are exact unless the result leaves the range;
/// * `×` and `÷` round to the nearest representable value (ties away from zero);
/// * every result outside the range **saturates** to [`Q16::MAX`] or [`Q16::MIN`]; `x ÷ 0` is
///   `MAX` for x > 0, `MIN` for x < 0 and 0 for x = 0.
///
/// No operation panics or wraps around, for any operands.
///
/// # Why our own type
///
/// The `fixed` crate's `I16F16` has the same representation. We keep a 60-line type of our own
/// because the engine's constructors must be `const fn` on stable Rust (which needs `const`
/// conversions from `f64` we control), because the saturating division we need (by zero
/// included) is not one operator there, and because the code stays dependency-free and
/// auditable for panics (the firmware check links the control loop without a panic handler).
///
/// # Building engines
///
/// The `const` constructors (`Mamdani::<Q16, ..>::new`, `try_new`, ...) exist as for `f32` and
/// `f64`, with parameters written as `Q16::from_f64(..)`. Simpler: build the engine in `f64`
/// and convert it with [`Mamdani::quantize`](crate::Mamdani::quantize) or [`Sugeno::quantize`](crate::Sugeno::quantize) (both `const fn`): every
/// parameter is rounded to the nearest `Q16`, and the result is checked again.
#[derive(Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(transparent)]
pub struct Q16(i32);

/// Serialised as its value, an `f64` (every `Q16` is one exactly), so that a configuration file
/// reads as numbers; read back to the nearest `Q16`, and an error for a value that is not
/// finite or outside [`Q16::MIN`, `Q16::MAX`] (rather than a silent saturation).
#[cfg(feature = "serde")]
impl serde::Serialize for Q16 {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_f64(self.to_f64())
    }
}

#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for Q16 {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let x = <f64 as serde::Deserialize>::deserialize(deserializer)?;
        if x.is_finite() && x >= Self::MIN.to_f64() && x <= Self::MAX.to_f64() {
            Ok(Self::from_f64(x))
        } else {
            Err(serde::de::Error::invalid_value(
                serde::de::Unexpected::Float(x),
                &"a finite number in the Q16.16 range [-32768, 32768)",
            ))
        }
    }
}

/// Logged as its raw bits and the scale (`{bits}/65536`): exact, and no float formatting on
/// the device.
#[cfg(feature = "defmt")]
impl defmt::Format for Q16 {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "{=i32}/65536", self.0);
    }
}

/// 2¹⁶, the value of one in raw bits.
const SCALE: f64 = 65536.0;

impl Q16 {
    /// Number of fractional bits.
    pub const FRAC_BITS: u32 = 16;
    /// 0.
    pub const ZERO: Self = Self(0);
    /// 1.
    pub const ONE: Self = Self(1 << 16);
    /// The largest value, 32768 − 2⁻¹⁶.
    pub const MAX: Self = Self(i32::MAX);
    /// The smallest value, −32768.
    pub const MIN: Self = Self(i32::MIN);
    /// The resolution, 2⁻¹⁶.
    pub const DELTA: Self = Self(1);
    /// π, rounded to nearest.
    pub const PI: Self = Self::from_f64(core::f64::consts::PI);

    /// The number whose raw representation is `bits` (value `bits`·2⁻¹⁶).
    pub const fn from_bits(bits: i32) -> Self {
        Self(bits)
    }

    /// The raw representation (value·2¹⁶).
    pub const fn to_bits(self) -> i32 {
        self.0
    }

    /// The nearest `Q16` to `x` (ties away from zero); saturates outside the range; NaN is 0.
    pub const fn from_f64(x: f64) -> Self {
        let y = x * SCALE;
        if y.is_nan() {
            return Self::ZERO;
        }
        if y >= 2_147_483_647.5 {
            return Self::MAX;
        }
        if y <= -2_147_483_648.5 {
            return Self::MIN;
        }
        // |y| < 2³¹ here, so the truncation and the remainder are exact.
        let t = y as i64;
        let frac = y - t as f64;
        let r = if frac >= 0.5 {
            t + 1
        } else if frac <= -0.5 {
            t - 1
        } else {
            t
        };
        Self::saturate(r)
    }

    /// The exact value as `f64`.
    pub const fn to_f64(self) -> f64 {
        self.0 as f64 / SCALE
    }

    /// The nearest `Q16` to `x` (ties away from zero); saturates outside the range; NaN is 0.
    /// The same result as `from_f64(x as f64)`, computed in `f32` (cheaper without an FPU).
    pub const fn from_f32(x: f32) -> Self {
        let y = x * 65536.0;
        if y.is_nan() {
            return Self::ZERO;
        }
        // 2³¹ is an f32; every f32 below it in magnitude converts exactly to i64.
        if y >= 2_147_483_648.0 {
            return Self::MAX;
        }
        if y < -2_147_483_648.0 {
            return Self::MIN;
        }
        let t = y as i32;
        // Exact: below 2²⁴ the truncation is an f32; above, y is already an integer.
        let frac = y - t as f32;
        if frac >= 0.5 {
            Self(t.saturating_add(1))
        } else if frac <= -0.5 {
            Self(t.saturating_sub(1))
        } else {
            Self(t)
        }
    }

    /// The value rounded to the nearest `f32`.
    pub const fn to_f32(self) -> f32 {
        // One rounding (i32 → f32); the scaling by 2⁻¹⁶ is exact.
        self.0 as f32 / 65536.0
    }

    /// `n`, saturating.
    pub const fn from_int(n: i32) -> Self {
        Self::saturate((n as i64) << 16)
    }

    /// Raw bits from an `i64`, saturating to the `i32` range.
    const fn saturate(bits: i64) -> Self {
        if bits > i32::MAX as i64 {
            Self::MAX
        } else if bits < i32::MIN as i64 {
            Self::MIN
        } else {
            Self(bits as i32)
        }
    }

    /// `self + rhs`, saturating.
    pub const fn saturating_add(self, rhs: Self) -> Self {
        Self(self.0.saturating_add(rhs.0))
    }

    /// `self − rhs`, saturating.
    pub const fn saturating_sub(self, rhs: Self) -> Self {
        Self(self.0.saturating_sub(rhs.0))
    }

    /// `−self`, saturating (−[`Q16::MIN`] is [`Q16::MAX`]).
    pub const fn saturating_neg(self) -> Self {
        Self(self.0.saturating_neg())
    }

    /// |self|, saturating (|[`Q16::MIN`]| is [`Q16::MAX`]).
    pub const fn abs(self) -> Self {
        Self(self.0.saturating_abs())
    }
}

impl Add for Q16 {
    type Output = Self;
    #[inline]
    fn add(self, rhs: Self) -> Self {
        self.saturating_add(rhs)
    }
}
impl Sub for Q16 {
    type Output = Self;
    #[inline]
    fn sub(self, rhs: Self) -> Self {
        self.saturating_sub(rhs)
    }
}
impl Mul for Q16 {
    type Output = Self;
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        self.saturating_mul(rhs)
    }
}
impl Div for Q16 {
    type Output = Self;
    #[inline]
    fn div(self, rhs: Self) -> Self {
        self.saturating_div(rhs)
    }
}
impl Neg for Q16 {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        self.saturating_neg()
    }
}

impl fmt::Debug for Q16 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Q16({})", self.to_f64())
    }
}

impl fmt::Display for Q16 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.to_f64(), f)
    }
}

impl Real for Q16 {
    const ZERO: Self = Self::ZERO;
    const ONE: Self = Self::ONE;
    const HALF: Self = Self(1 << 15);

    /// A shift: the bits of `self × 0.5`, without a multiplication.
    #[inline]
    fn half(self) -> Self {
        // |x|·2¹⁵/2¹⁶ rounded to nearest, ties away from zero; |x| ≤ 2³¹, so + 1 fits.
        let m = ((self.0.unsigned_abs() + 1) >> 1) as i32;
        Self(if self.0 < 0 { -m } else { m })
    }
    #[inline]
    fn from_f64(x: f64) -> Self {
        Self::from_f64(x)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        Self::to_f64(self)
    }
    #[inline]
    fn from_u32(n: u32) -> Self {
        Self::from_int(i32::try_from(n).unwrap_or(i32::MAX))
    }
    /// Rounded once from the exact position `lo + (hi − lo)·i/n` (ties away from zero), so
    /// both ends are exact and no sample drifts by more than 2⁻¹⁷.
    #[inline]
    fn grid_point(lo: Self, hi: Self, _step: Self, i: u32, n: u32) -> Self {
        if n == 0 {
            return lo;
        }
        let (span, i, n) = (
            i64::from(hi.0) - i64::from(lo.0),
            i64::from(i),
            i64::from(n),
        );
        // `span` ≥ 0 in a validated variable; |2·span·i| < 2⁵⁰, so nothing overflows.
        let offset = (2 * span * i + n) / (2 * n);
        let bits = (i64::from(lo.0) + offset).clamp(i64::from(i32::MIN), i64::from(i32::MAX));
        Self(bits as i32)
    }
    /// Always `false`: a `Q16` is never NaN.
    #[inline]
    fn is_nan(self) -> bool {
        false
    }
    /// Always `true`: a `Q16` saturates instead of becoming infinite.
    #[inline]
    fn is_finite(self) -> bool {
        true
    }
}

/// Smooth shapes in `Q16` through `f64` `libm` (correct, but far from fast on a small core).
#[cfg(feature = "libm")]
impl Math<Q16> for crate::num::Libm {
    fn exp(x: Q16) -> Q16 {
        Q16::from_f64(libm::exp(x.to_f64()))
    }
    fn powf(x: Q16, y: Q16) -> Q16 {
        Q16::from_f64(libm::pow(x.to_f64(), y.to_f64()))
    }
    fn cos(x: Q16) -> Q16 {
        Q16::from_f64(libm::cos(x.to_f64()))
    }
    /// The integer square root (correctly rounded): no `f64`.
    fn sqrt(x: Q16) -> Q16 {
        x.sqrt()
    }
    /// Q16's own logarithm: no `f64`.
    fn ln(x: Q16) -> Q16 {
        x.ln()
    }
}

/// Smooth shapes in `Q16` through `micromath`'s `f32` approximations.
#[cfg(feature = "micromath")]
impl Math<Q16> for crate::num::Micromath {
    fn exp(x: Q16) -> Q16 {
        Q16::from_f32(<Self as Math<f32>>::exp(x.to_f32()))
    }
    fn powf(x: Q16, y: Q16) -> Q16 {
        Q16::from_f32(<Self as Math<f32>>::powf(x.to_f32(), y.to_f32()))
    }
    fn cos(x: Q16) -> Q16 {
        Q16::from_f32(<Self as Math<f32>>::cos(x.to_f32()))
    }
    /// The integer square root (correctly rounded).
    fn sqrt(x: Q16) -> Q16 {
        x.sqrt()
    }
    /// Q16's own logarithm.
    fn ln(x: Q16) -> Q16 {
        x.ln()
    }
}

/// The `f64` value of a `Q16` (the key of the configuration checks).
pub(crate) const fn q16_key(x: Q16) -> f64 {
    x.to_f64()
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "conversions are checked for exact values")]
mod tests {
    use super::*;

    /// fuzzy-core README's "6·10⁻⁴ on [0, 10]": a sampled defuzzifier's step of 101 points on [0, 10]
    /// rounds to 6554·2⁻¹⁶ = 0.100006…, so the top sample `lo + 100·step` passes `hi` by
    /// 6.1·10⁻⁴ (which is why the maximum-based methods clamp to the range).
    #[test]
    fn the_top_sample_passes_the_range_by_the_rounding_of_the_step() {
        let (lo, hi) = (Q16::ZERO, Q16::from_f64(10.0));
        let step = (hi - lo) / <Q16 as Real>::from_u32(100);
        let top = lo + step * <Q16 as Real>::from_u32(100);
        assert_eq!(top.to_f64() - 10.0, 6.103515625e-4);
    }

    fn bits(b: i32) -> Q16 {
        Q16::from_bits(b)
    }

    #[test]
    fn conversions_round_to_nearest_and_saturate() {
        assert_eq!(Q16::from_f64(1.0), Q16::ONE);
        assert_eq!(Q16::from_f64(-2.5).to_bits(), -(5 << 15));
        assert_eq!(Q16::from_f64(0.4 / SCALE), Q16::ZERO);
        assert_eq!(Q16::from_f64(0.6 / SCALE), Q16::DELTA);
        assert_eq!(Q16::from_f64(-0.5 / SCALE), -Q16::DELTA);
        assert_eq!(Q16::from_f64(1e9), Q16::MAX);
        assert_eq!(Q16::from_f64(-1e9), Q16::MIN);
        assert_eq!(Q16::from_f64(f64::INFINITY), Q16::MAX);
        assert_eq!(Q16::from_f64(f64::NEG_INFINITY), Q16::MIN);
        assert_eq!(Q16::from_f64(f64::NAN), Q16::ZERO);
        assert_eq!(Q16::from_int(40000), Q16::MAX);
        assert_eq!(<Q16 as Real>::from_u32(u32::MAX), Q16::MAX);
        assert_eq!(<Q16 as Real>::from_u32(3).to_f64(), 3.0);
        // The `Real` conversions are the inherent ones.
        for x in [-2.5, 0.3, 1e9, f64::NAN] {
            assert_eq!(<Q16 as Real>::from_f64(x), Q16::from_f64(x), "{x}");
        }
        assert_eq!(<Q16 as Real>::to_f64(Q16::from_bits(-3)), -3.0 / SCALE);
        // Never NaN, never infinite.
        assert!(!Real::is_nan(Q16::MIN) && Real::is_finite(Q16::MAX));
        assert!((Q16::PI.to_f64() - core::f64::consts::PI).abs() <= 0.5 / SCALE);
    }

    #[test]
    fn arithmetic_rounds_and_saturates() {
        let (one, half) = (Q16::ONE, <Q16 as Real>::HALF);
        assert_eq!(half * half, Q16::from_f64(0.25));
        assert_eq!(one / Q16::from_int(3), Q16::from_f64(1.0 / 3.0));
        assert_eq!(-one / Q16::from_int(3), Q16::from_f64(-1.0 / 3.0));
        assert_eq!(
            Q16::from_int(2) / Q16::from_int(-3),
            Q16::from_f64(-2.0 / 3.0)
        );
        // 1 LSB × 0.5 = 0.5 LSB: ties away from zero.
        assert_eq!(Q16::DELTA * half, Q16::DELTA);
        assert_eq!(-Q16::DELTA * half, -Q16::DELTA);
        assert_eq!(Q16::MAX + one, Q16::MAX);
        assert_eq!(Q16::MIN - one, Q16::MIN);
        assert_eq!(-Q16::MIN, Q16::MAX);
        assert_eq!(Q16::MAX * Q16::MAX, Q16::MAX);
        assert_eq!(Q16::MIN * Q16::MAX, Q16::MIN);
        assert_eq!(Q16::MIN * Q16::MIN, Q16::MAX);
        assert_eq!(Q16::MAX / Q16::DELTA, Q16::MAX);
        assert_eq!(Q16::MIN / Q16::DELTA, Q16::MIN);
        assert_eq!(Q16::MIN / -Q16::DELTA, Q16::MAX);
        assert_eq!(one / Q16::ZERO, Q16::MAX);
        assert_eq!(-one / Q16::ZERO, Q16::MIN);
        assert_eq!(Q16::ZERO / Q16::ZERO, Q16::ZERO);
        assert_eq!(bits(3) / bits(2), Q16::from_f64(1.5));
    }

    /// `half` is a shift with the bits of `× 0.5`.
    #[test]
    fn half_is_multiplication_by_one_half() {
        let half = <Q16 as Real>::HALF;
        let mut x = 0x2545_F491_4F6C_DD1Du64;
        let edges = [
            0,
            1,
            -1,
            2,
            -2,
            3,
            -3,
            i32::MAX,
            i32::MIN,
            i32::MAX - 1,
            i32::MIN + 1,
        ];
        let randoms = (0..100_000).map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x as i32) >> ((x >> 59) as u32)
        });
        for b in edges.into_iter().chain(randoms) {
            let v = bits(b);
            assert_eq!(Real::half(v), v * half, "{b}");
        }
    }

    /// Sample i of n on [lo, hi] is the exact `lo + (hi − lo)·i/n` rounded once: both ends
    /// exact, whatever the step passed (`Q16` does not use it).
    #[test]
    fn grid_points_are_rounded_from_the_exact_position() {
        let grid = |lo: Q16, hi: Q16, i, n| <Q16 as Real>::grid_point(lo, hi, Q16::ONE, i, n);
        let (lo, hi) = (Q16::from_int(-1), Q16::from_int(10));
        for i in 0..=7 {
            let want = lo.to_f64() + 11.0 * f64::from(i) / 7.0;
            assert_eq!(grid(lo, hi, i, 7), Q16::from_f64(want), "{i}");
        }
        assert_eq!(grid(lo, hi, 7, 7), hi);
        assert_eq!(grid(lo, hi, 0, 0), lo);
        // A span of 11 steps in 4: 2.75, 5.5 (a tie: up) and 8.25 steps from lo.
        let got: [i32; 5] =
            core::array::from_fn(|i| grid(bits(-5), bits(6), i as u32, 4).to_bits());
        assert_eq!(got, [-5, -2, 1, 3, 6]);
        assert_eq!(grid(Q16::MIN, Q16::MAX, 1, 2), bits(0));
    }

    #[test]
    fn f32_conversions_agree_with_f64() {
        let xs = [
            0.0f32,
            -0.0,
            1.0,
            -2.5,
            0.3,
            -0.3,
            7.629_394_5e-6,
            -7.629_394_5e-6,
            1.1e-5,
            12_345.678,
            32_767.998,
            32_768.0,
            -32_768.0,
            -32_768.01,
            1e30,
            -1e30,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            f32::MIN_POSITIVE,
        ];
        for x in xs {
            assert_eq!(Q16::from_f32(x), Q16::from_f64(f64::from(x)), "{x}");
        }
        for b in [0, 1, -1, 12345, i32::MAX, i32::MIN, 1 << 24, (1 << 24) + 1] {
            let v = Q16::from_bits(b);
            assert_eq!(v.to_f32(), v.to_f64() as f32, "{b}");
        }
    }

    /// The math backends in `Q16`: the `f64` (`libm`) or `f32` (`micromath`) function of the
    /// value, rounded to the nearest `Q16`.
    #[cfg(feature = "libm")]
    #[test]
    fn libm_functions_of_q16() {
        use crate::num::Libm;
        for x in [-1.5, 0.0, 0.75, 3.0] {
            let q = Q16::from_f64(x);
            assert_eq!(
                <Libm as Math<Q16>>::exp(q),
                Q16::from_f64(libm::exp(x)),
                "{x}"
            );
            assert_eq!(
                <Libm as Math<Q16>>::cos(q),
                Q16::from_f64(libm::cos(x)),
                "{x}"
            );
            let p = <Libm as Math<Q16>>::powf(q.abs(), Q16::from_f64(1.5));
            assert_eq!(p, Q16::from_f64(libm::pow(x.abs(), 1.5)), "{x}");
        }
    }

    #[cfg(feature = "micromath")]
    #[test]
    fn micromath_functions_of_q16() {
        use crate::num::Micromath;
        for x in [-1.5f32, 0.0, 0.75, 3.0] {
            let q = Q16::from_f32(x);
            let f32s = |f: fn(f32) -> f32| Q16::from_f32(f(x));
            assert_eq!(
                <Micromath as Math<Q16>>::exp(q),
                f32s(<Micromath as Math<f32>>::exp),
                "{x}"
            );
            assert_eq!(
                <Micromath as Math<Q16>>::cos(q),
                f32s(<Micromath as Math<f32>>::cos),
                "{x}"
            );
            assert_eq!(
                <Micromath as Math<Q16>>::powf(q.abs(), Q16::from_f64(1.5)),
                f32s(|x| <Micromath as Math<f32>>::powf(x.abs(), 1.5)),
                "{x}"
            );
            assert!(<Micromath as Math<Q16>>::exp(Q16::ONE) > Q16::from_f64(2.7));
        }
    }

    #[test]
    fn formatting() {
        extern crate std;
        use std::format;
        assert_eq!(format!("{}", Q16::from_f64(-2.5)), "-2.5");
        assert_eq!(format!("{:?}", <Q16 as Real>::HALF), "Q16(0.5)");
    }

    #[cfg(feature = "serde")]
    #[test]
    fn serde_writes_the_value_and_rejects_what_q16_cannot_hold() {
        for q in [Q16::MIN, Q16::from_f64(-2.5), Q16::ZERO, bits(1), Q16::MAX] {
            let text = serde_json::to_string(&q).unwrap();
            assert_eq!(serde_json::from_str::<Q16>(&text).unwrap(), q, "{text}");
        }
        assert_eq!(serde_json::to_string(&Q16::from_f64(-2.5)).unwrap(), "-2.5");
        assert!(serde_json::from_str::<Q16>("40000.0").is_err());
        assert!(serde_json::from_str::<Q16>("-1e300").is_err());
    }
}
