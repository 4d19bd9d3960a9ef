//! Elementary functions of [`Q16`] in integer arithmetic: a Cortex-M0 closes a robot's loop
//! (pose estimate, goal errors, motor model) with no floating point at all.
//!
//! * `sin`, `cos`, `sin_cos`, `atan2`, `hypot`, `polar`: CORDIC, 20 iterations on 30-bit
//!   fractions (angles in units of 2⁻²⁹ rad), so the residual angle is below 2⁻¹⁸ rad and the
//!   result is within 1 step (2⁻¹⁶) of the exact value (`hypot`: plus 2⁻²³ of it);
//! * `sqrt`: the integer square root of the exact 2³²·x, rounded to nearest: correctly
//!   rounded;
//! * `exp_m1`, `ln`: range reduction by powers of two and a series in 30-bit fractions;
//! * `floor`, `remainder`: exact.
//!
//! Accuracy against `libm` in `f64` is tested in this module (dense sweeps) and by property
//! tests (`tests/fixed_math.rs`). Nothing here panics, for any operand: results outside the
//! range saturate, and where the real function has no value (`ln` of x ≤ 0, `sqrt` of x < 0,
//! `remainder` by 0) the result is documented on the function.

use super::Q16;

/// CORDIC iterations: the angle left after them is below atan(2⁻¹⁹) < 2⁻¹⁸ rad.
const ITERATIONS: usize = 20;

/// atan(2⁻ⁱ) in units of 2⁻²⁹ rad, rounded to nearest.
const ATAN_Q29: [i32; ITERATIONS] = [
    421_657_428,
    248_918_915,
    131_521_918,
    66_762_579,
    33_510_843,
    16_771_758,
    8_387_925,
    4_194_219,
    2_097_141,
    1_048_575,
    524_288,
    262_144,
    131_072,
    65_536,
    32_768,
    16_384,
    8_192,
    4_096,
    2_048,
    1_024,
];

/// 1/K, the inverse of the CORDIC gain ∏ √(1 + 2⁻²ⁱ) over the 20 iterations, in 2⁻³⁰.
const INV_GAIN_Q30: i32 = 652_032_874;
/// π in 2⁻²⁹ rad.
const PI_Q29: i32 = 1_686_629_713;
/// π/2 in 2⁻²⁹ rad.
const HALF_PI_Q29: i32 = 843_314_857;
/// 2π in 2⁻²⁹ rad.
const TAU_Q29: i64 = 3_373_259_426;
/// ln 2 in 2⁻³⁰.
const LN2_Q30: i64 = 744_261_118;
/// 1/ln 2 in 2⁻¹⁶.
const INV_LN2_Q16: i64 = 94_548;
/// One in 2⁻³⁰.
const ONE_Q30: i64 = 1 << 30;
/// 1/n in 2⁻³⁰ (rounded), for the series.
const RECIPROCAL_Q30: [i64; 11] = {
    let mut r = [0; 11];
    let mut n = 1;
    while n < 11 {
        r[n] = (ONE_Q30 + n as i64 / 2) / n as i64;
        n += 1;
    }
    r
};

/// `v` in 2⁻ˢʰⁱᶠᵗ units to `Q16` bits, rounded to nearest (ties up), saturating.
const fn round_shift(v: i64, shift: u32) -> Q16 {
    Q16::saturate((v + (1 << (shift - 1))) >> shift)
}

/// The angle `x` (Q16 bits) reduced to (−π, π] in 2⁻²⁹ rad. Exact to the 2⁻²⁹ of the 2π used
/// (|error| < 2⁻³⁰ rad per turn removed).
fn reduce_q29(x: i32) -> i32 {
    let z = i64::from(x) << 13;
    let pi = i64::from(PI_Q29);
    let z = if z > -pi && z <= pi {
        z
    } else if z > pi && z <= 3 * pi {
        // Just past π (a heading plus half a turn): one turn off, no division.
        z - TAU_Q29
    } else if z <= -pi && z > -3 * pi {
        z + TAU_Q29
    } else {
        let r = z.rem_euclid(TAU_Q29);
        if r > pi { r - TAU_Q29 } else { r }
    };
    // |z| ≤ π·2²⁹ < 2³¹.
    z as i32
}

/// (cos z, sin z) in 2⁻³⁰ for |z| ≤ π/2 (2⁻²⁹ rad), CORDIC in rotation mode.
fn rotate(mut z: i32) -> (i32, i32) {
    // |x|, |y| ≤ 1 throughout (the gain is paid in advance), so nothing overflows.
    let (mut x, mut y) = (INV_GAIN_Q30, 0i32);
    let mut i = 0;
    while i < ITERATIONS {
        let (dx, dy) = (y >> i, x >> i);
        if z >= 0 {
            x -= dx;
            y += dy;
            z -= ATAN_Q29[i];
        } else {
            x += dx;
            y -= dy;
            z += ATAN_Q29[i];
        }
        i += 1;
    }
    (x, y)
}

impl Q16 {
    /// (sin x, cos x), each within 2⁻¹⁶ of the exact value for every `x` (CORDIC). One
    /// rotation for both: use it where both are needed.
    ///
    /// ```
    /// use fuzzy_core::Q16;
    /// let (s, c) = Q16::from_f64(0.5).sin_cos();
    /// assert!((s.to_f64() - 0.5f64.sin()).abs() <= 1.0 / 65536.0);
    /// assert!((c.to_f64() - 0.5f64.cos()).abs() <= 1.0 / 65536.0);
    /// ```
    pub fn sin_cos(self) -> (Self, Self) {
        let z = reduce_q29(self.0);
        // Fold into [−π/2, π/2]: sin(π − z) = sin z, cos(π − z) = −cos z.
        let (z, flip) = if z > HALF_PI_Q29 {
            (PI_Q29 - z, true)
        } else if z < -HALF_PI_Q29 {
            (-PI_Q29 - z, true)
        } else {
            (z, false)
        };
        let (c, s) = rotate(z);
        let c = if flip { -c } else { c };
        (round_shift(i64::from(s), 14), round_shift(i64::from(c), 14))
    }

    /// sin x, within 2⁻¹⁶ of the exact value ([`sin_cos`](Self::sin_cos)).
    pub fn sin(self) -> Self {
        self.sin_cos().0
    }

    /// cos x, within 2⁻¹⁶ of the exact value ([`sin_cos`](Self::sin_cos)).
    pub fn cos(self) -> Self {
        self.sin_cos().1
    }

    /// The four-quadrant arctangent of `self / x` (`self` is y), in [−π, π], within 2⁻¹⁶ of
    /// the exact value (CORDIC in vectoring mode). `atan2(0, 0)` is 0 and `atan2(0, x < 0)`
    /// is π, as `libm`'s for +0.
    ///
    /// ```
    /// use fuzzy_core::Q16;
    /// let a = Q16::from_f64(15.0).atan2(Q16::from_f64(20.0));
    /// assert!((a.to_f64() - 15f64.atan2(20.0)).abs() <= 1.0 / 65536.0);
    /// ```
    pub fn atan2(self, x: Self) -> Self {
        x.polar(self).1
    }

    /// √(x² + y²), within 2⁻¹⁶ of the exact value plus 2⁻²³ of it, saturating at
    /// [`Q16::MAX`] (the length CORDIC's vectoring mode leaves, times the inverse gain).
    pub fn hypot(self, y: Self) -> Self {
        self.polar(y).0
    }

    /// The polar form of the vector (`self`, `y`): (√(x² + y²), atan2(y, x)), as
    /// [`hypot`](Self::hypot) and [`atan2`](Self::atan2) give them, from one CORDIC pass.
    ///
    /// ```
    /// use fuzzy_core::Q16;
    /// let (r, a) = Q16::from_int(20).polar(Q16::from_int(15));
    /// assert!((r.to_f64() - 25.0).abs() <= 1.0 / 65536.0);
    /// assert!((a.to_f64() - 15f64.atan2(20.0)).abs() <= 1.0 / 65536.0);
    /// ```
    pub fn polar(self, y: Self) -> (Self, Self) {
        let (x0, y0) = (self.0, y.0);
        let m = y0.unsigned_abs().max(x0.unsigned_abs());
        if m == 0 {
            return (Self::ZERO, Self::ZERO);
        }
        // Scale the larger magnitude into [2²⁸, 2²⁹): the vector's length stays below 2³¹
        // through the gain (1.65·√2·2²⁹), and a short vector keeps its precision.
        let s = m.leading_zeros() as i32 - 3;
        let scale = |v: i32| -> i32 {
            if s >= 0 {
                v << s
            } else {
                // Arithmetic shift of at most 3 bits: |v| ≤ 2³¹ becomes ≤ 2²⁸.
                v >> -s
            }
        };
        let (mut x, mut y) = (scale(x0), scale(y0));
        // Into the right half plane: (x, y) → (−x, −y) turns the angle by π.
        let turn = if x < 0 {
            x = -x;
            y = -y;
            if y0 >= 0 { PI_Q29 } else { -PI_Q29 }
        } else {
            0
        };
        let mut z = 0i32;
        let mut i = 0;
        while i < ITERATIONS {
            let (dx, dy) = (y >> i, x >> i);
            if y > 0 {
                x += dx;
                y -= dy;
                z += ATAN_Q29[i];
            } else {
                x -= dx;
                y += dy;
                z -= ATAN_Q29[i];
            }
            i += 1;
        }
        // x is now the length times the gain, times 2ˢ: undo both (30 + s ≥ 27).
        let length = round_shift(i64::from(x) * i64::from(INV_GAIN_Q30), (30 + s) as u32);
        (length, round_shift(i64::from(z) + i64::from(turn), 13))
    }

    /// √x, correctly rounded (the integer square root of the exact 2³²·x); 0 for x < 0.
    pub fn sqrt(self) -> Self {
        if self.0 <= 0 {
            return Self::ZERO;
        }
        Self(isqrt_rounded((self.0 as u64) << 16) as i32)
    }

    /// The largest whole number not above x (exact).
    pub const fn floor(self) -> Self {
        Self(self.0 & !0xFFFF)
    }

    /// The IEEE 754 remainder `self − n·y`, n the whole number nearest to `self / y` (ties to
    /// even): exact, in [−|y|/2, |y|/2]. By 0 it is 0 (where `f64` gives NaN).
    pub fn remainder(self, y: Self) -> Self {
        let (m, d) = (self.0.unsigned_abs(), y.0.unsigned_abs());
        if d == 0 {
            return Self::ZERO;
        }
        // Most calls (angles already wrapped) take this path, with no division.
        if m <= d >> 1 {
            return self;
        }
        let (q, r) = (m / d, m % d);
        // r < d ≤ 2³¹: in u64 the doubled r does not overflow.
        let twice = 2 * u64::from(r);
        let r = if twice > u64::from(d) || (twice == u64::from(d) && q % 2 == 1) {
            i64::from(r) - i64::from(d)
        } else {
            i64::from(r)
        };
        // |r| ≤ 2³⁰.
        Self((if self.0 < 0 { -r } else { r }) as i32)
    }

    /// eˣ − 1, within 2⁻¹⁶ of the exact value plus 2⁻²⁴ of it, saturating at [`Q16::MAX`]
    /// (x above ln 32768 ≈ 10.4); accurate near 0, where it is x.
    pub fn exp_m1(self) -> Self {
        // e^x − 1 < 2⁻¹⁷ − 1 for x < −11.8: −1 to the nearest step.
        if self.0 < -(12 << 16) {
            return Self(-(1 << 16));
        }
        if self.0 > 11 << 16 {
            return Self::MAX;
        }
        // x = k·ln 2 + r, k the whole number nearest to x/ln 2 (by a product with 1/ln 2 in
        // 2⁻¹⁶: no division; off by one only within 2⁻¹⁵ of a midpoint, where |r| is then a
        // hair above ln 2 / 2, which the series covers), r in 2⁻³⁰.
        let x = i64::from(self.0) << 14;
        let k = (i64::from(self.0) * INV_LN2_Q16 + (1 << 31)) >> 32;
        let r = x - k * LN2_Q30;
        // e^r − 1 = r(1 + r/2(1 + r/3(1 + …))), nine terms: the tenth is below 2⁻³⁴.
        // |r|, t < 2³⁰·1.5: every product fits an i64.
        let mut t = ONE_Q30;
        let mut n = 10;
        while n > 1 {
            t = ONE_Q30 + ((((r * t) >> 30) * RECIPROCAL_Q30[n]) >> 30);
            n -= 1;
        }
        let em1 = (r * t) >> 30;
        // e^x − 1 = 2^k (e^r − 1) + 2^k − 1, in 2⁻³⁰ (|k| ≤ 16: no overflow).
        let v = if k >= 0 {
            ((em1 + ONE_Q30) << k) - ONE_Q30
        } else {
            ((em1 + ONE_Q30) >> -k) - ONE_Q30
        };
        round_shift(v, 14)
    }

    /// ln x, within 2⁻¹⁶ of the exact value; [`Q16::MIN`] for x ≤ 0 (where `f64` gives −∞ or
    /// NaN).
    pub fn ln(self) -> Self {
        if self.0 <= 0 {
            return Self::MIN;
        }
        // x = m·2^(e − 16) with m in [2³⁰, 2³¹), then m in [1/√2, √2) (in 2⁻³⁰).
        let top = 31 - self.0.leading_zeros() as i64;
        let mut m = i64::from(self.0) << (30 - top);
        let mut e = top - 16;
        // √2 in 2⁻³⁰.
        if m > 1_518_500_250 {
            m >>= 1;
            e += 1;
        }
        // ln m = 2·atanh s, s = (m − 1)/(m + 1), |s| < 0.172: 2(s + s³/3 + … + s¹¹/11).
        let s = ((m - ONE_Q30) << 30) / (m + ONE_Q30);
        let s2 = (s * s) >> 30;
        let mut t = 0i64;
        let mut n = 11;
        while n > 1 {
            t = ONE_Q30 / n + ((s2 * t) >> 30);
            n -= 2;
        }
        let ln_m = 2 * ((s * (ONE_Q30 + ((s2 * t) >> 30))) >> 30);
        round_shift(e * LN2_Q30 + ln_m, 14)
    }
}

/// √n rounded to nearest (an exact half cannot occur for an integer n).
fn isqrt_rounded(n: u64) -> u64 {
    let r = n.isqrt();
    // n − r² > r ⇔ n > (r + ½)² − ¼ ⇔ √n > r + ½.
    if n - r * r > r { r + 1 } else { r }
}

#[cfg(all(test, feature = "libm"))]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    const STEP: f64 = 1.0 / 65536.0;

    /// Every `stride`-th Q16 in [lo, hi] (bits).
    fn sweep(lo: i32, hi: i32, stride: usize) -> impl Iterator<Item = Q16> {
        (lo..=hi).step_by(stride).map(Q16::from_bits)
    }

    /// The largest |got − want| in steps.
    fn worst(xs: impl Iterator<Item = Q16>, f: impl Fn(Q16) -> (Q16, f64)) -> (f64, f64) {
        let mut w = (0.0, 0.0);
        for x in xs {
            let (got, want) = f(x);
            let e = (got.to_f64() - want).abs() / STEP;
            if e > w.0 {
                w = (e, x.to_f64());
            }
        }
        w
    }

    /// The series' 1/n are 2³⁰/n rounded to nearest, as documented (their rounding is inside
    /// the functions' accuracy, so only this sees it).
    #[test]
    fn series_reciprocals_are_rounded_to_nearest() {
        for (n, &r) in RECIPROCAL_Q30.iter().enumerate().skip(1) {
            let exact = f64::from(1u32 << 30) / n as f64;
            assert!(
                (r as f64 - exact).abs() <= 0.5,
                "1/{n}: {r}, exactly {exact}"
            );
        }
        assert_eq!(RECIPROCAL_Q30[0], 0);
    }

    #[test]
    fn sin_cos_within_a_step() {
        let all: Vec<Q16> = sweep(i32::MIN, i32::MAX, 40_961).collect();
        let near: Vec<Q16> = sweep(-20 << 16, 20 << 16, 7).collect();
        for xs in [all, near] {
            let s = worst(xs.iter().copied(), |x| (x.sin(), libm::sin(x.to_f64())));
            let c = worst(xs.iter().copied(), |x| (x.cos(), libm::cos(x.to_f64())));
            std::println!("worst in steps (and where): sin {s:?}, cos {c:?}");
            assert!(s.0 <= 1.0 && c.0 <= 1.0, "sin {s:?} cos {c:?}");
        }
    }

    #[test]
    fn sin_cos_at_the_quadrants() {
        assert_eq!(Q16::ZERO.sin_cos(), (Q16::ZERO, Q16::ONE));
        let (s, c) = Q16::PI.sin_cos();
        assert!(s.to_f64().abs() <= STEP && c == -Q16::ONE, "{s} {c}");
        let (s, c) = (-Q16::PI).sin_cos();
        assert!(s.to_f64().abs() <= STEP && c == -Q16::ONE, "{s} {c}");
        let (s, c) = Q16::from_f64(core::f64::consts::FRAC_PI_2).sin_cos();
        assert!(s == Q16::ONE && c.to_f64().abs() <= STEP, "{s} {c}");
        let (s, _) = Q16::from_f64(-core::f64::consts::FRAC_PI_2).sin_cos();
        assert_eq!(s, -Q16::ONE);
    }

    /// Vector components (bits) of every size and sign: powers of two, a spread, the extremes.
    fn components() -> Vec<i32> {
        (-40i32..=40)
            .map(|k| k.signum() * (1i32 << (k.unsigned_abs().min(31) as i32 - 1).max(0)))
            .chain((-300..=300).map(|k| k * 7_919))
            .chain([i32::MIN, i32::MAX, 1, -1, 3, -3])
            .collect()
    }

    #[test]
    fn atan2_within_a_step() {
        let vals = components();
        let mut w = (0.0, 0, 0);
        for &y in &vals {
            for &x in &vals {
                let got = Q16::from_bits(y).atan2(Q16::from_bits(x)).to_f64();
                let want = libm::atan2(f64::from(y), f64::from(x));
                let e = (got - want).abs() / STEP;
                if e > w.0 {
                    w = (e, y, x);
                }
            }
        }
        std::println!("atan2: worst in steps (and where): {w:?}");
        assert!(w.0 <= 1.0, "{w:?}");
        assert_eq!(Q16::ZERO.atan2(Q16::ZERO), Q16::ZERO);
        assert_eq!(Q16::ZERO.atan2(-Q16::ONE), Q16::PI);
        assert_eq!(
            Q16::ONE.atan2(Q16::ZERO),
            Q16::from_f64(core::f64::consts::FRAC_PI_2)
        );
    }

    /// Both parts of `polar` (so `hypot` and `atan2`) on vectors of every size and direction.
    #[test]
    fn polar_within_its_bounds() {
        let vals = components();
        let (mut worst_r, mut worst_a) = ((0.0, 0, 0), (0.0, 0, 0));
        for &y in &vals {
            for &x in &vals {
                let (r, a) = Q16::from_bits(x).polar(Q16::from_bits(y));
                let (xf, yf) = (f64::from(x) * STEP, f64::from(y) * STEP);
                let want_r = libm::hypot(xf, yf).min(Q16::MAX.to_f64());
                let e = (r.to_f64() - want_r).abs() / (STEP + want_r * 2f64.powi(-23));
                if e > worst_r.0 {
                    worst_r = (e, x, y);
                }
                let e = (a.to_f64() - libm::atan2(yf, xf)).abs() / STEP;
                if e > worst_a.0 {
                    worst_a = (e, x, y);
                }
                assert_eq!(Q16::from_bits(y).atan2(Q16::from_bits(x)), a);
                assert_eq!(Q16::from_bits(x).hypot(Q16::from_bits(y)), r);
            }
        }
        std::println!("polar: worst of the length's bound {worst_r:?}, angle in steps {worst_a:?}");
        assert!(
            worst_r.0 <= 1.0 && worst_a.0 <= 1.0,
            "{worst_r:?} {worst_a:?}"
        );
    }

    #[test]
    fn sqrt_correctly_rounded() {
        for x in sweep(0, i32::MAX, 9_973).chain(sweep(0, 1 << 16, 1)) {
            let want = Q16::from_f64(libm::sqrt(x.to_f64()));
            assert_eq!(x.sqrt(), want, "sqrt {x}");
        }
        assert_eq!(Q16::from_int(-4).sqrt(), Q16::ZERO);
        assert_eq!(Q16::MIN.hypot(Q16::MIN), Q16::MAX);
    }

    #[test]
    fn exp_m1_and_ln_within_a_step() {
        let mut w = 0.0f64;
        for x in sweep(-13 << 16, (10.39 * 65536.0) as i32, 13) {
            let want = libm::expm1(x.to_f64());
            let e = (x.exp_m1().to_f64() - want).abs();
            w = w.max(e / (STEP + want.abs() * 2f64.powi(-24)));
            assert!(e <= STEP + want.abs() * 2f64.powi(-24), "exp_m1 {x}: {e}");
        }
        std::println!("exp_m1: worst of the bound: {w}");
        assert_eq!(Q16::from_int(11).exp_m1(), Q16::MAX);
        // Everything above saturates too (the sweep stops at 10.39, the property test below
        // 11): without the early return the scaling by 2^k would overflow.
        for b in [(11 << 16) + 1, 12 << 16, 20 << 16, 1000 << 16, i32::MAX] {
            assert_eq!(Q16::from_bits(b).exp_m1(), Q16::MAX, "{b}");
        }
        assert_eq!(Q16::MIN.exp_m1(), -Q16::ONE);
        assert_eq!(Q16::ZERO.exp_m1(), Q16::ZERO);
        let l = worst(sweep(1, i32::MAX, 3_989).chain(sweep(1, 1 << 17, 1)), |x| {
            (x.ln(), libm::log(x.to_f64()))
        });
        std::println!("ln: worst in steps (and where): {l:?}");
        assert!(l.0 <= 1.0, "{l:?}");
        assert_eq!(Q16::ZERO.ln(), Q16::MIN);
        assert_eq!(Q16::ONE.ln(), Q16::ZERO);
    }

    #[test]
    fn floor_and_remainder_exact() {
        for x in sweep(-5 << 16, 5 << 16, 997) {
            assert_eq!(x.floor(), Q16::from_f64(libm::floor(x.to_f64())), "{x}");
        }
        let tau = Q16::from_f64(core::f64::consts::TAU);
        for x in sweep(i32::MIN, i32::MAX, 65_537).chain(sweep(-20 << 16, 20 << 16, 131)) {
            for y in [tau, -tau, Q16::ONE, Q16::from_bits(3), Q16::MIN, Q16::MAX] {
                let want = libm::remainder(x.to_f64(), y.to_f64());
                // Exact, so the `f64` result is a `Q16`.
                assert_eq!(x.remainder(y), Q16::from_f64(want), "{x} rem {y}");
            }
        }
        assert_eq!(Q16::ONE.remainder(Q16::ZERO), Q16::ZERO);
        // Ties to even: 1.5 rem 1 = −0.5, 2.5 rem 1 = 0.5.
        assert_eq!(Q16::from_f64(1.5).remainder(Q16::ONE), Q16::from_f64(-0.5));
        assert_eq!(Q16::from_f64(2.5).remainder(Q16::ONE), Q16::from_f64(0.5));
    }
}
