//! The saturating Q16.16 fixed-point number type [`Q16`] (feature `fixed`).

use core::fmt;
use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::engine::{NoFire, RuleBase};
use crate::error::ConfigError;
use crate::mamdani::Mamdani;
use crate::mf::Mf;
use crate::num::{Math, Real};
use crate::rule::Rule;
use crate::sugeno::{Crisp, Sugeno, SugenoOutput, SugenoTerm};
use crate::variable::{Term, Variable};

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
/// and convert it with [`Mamdani::quantize`] or [`Sugeno::quantize`] (both `const fn`): every
/// parameter is rounded to the nearest `Q16`, and the result is checked again.
#[derive(Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(transparent)]
pub struct Q16(i32);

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

    /// `self × rhs`, rounded to nearest (ties away from zero), saturating.
    ///
    /// In 32-bit arithmetic on the magnitudes' 16-bit halves: a core without a 32 × 32 → 64
    /// multiply (Cortex-M0) then needs four `MULS` instead of a 64-bit library call, and every
    /// core gets the same bits. Out of line on 32-bit targets, where it is some 35
    /// instructions: every multiplication of the engine shares one copy.
    #[cfg_attr(not(target_pointer_width = "64"), inline(never))]
    pub const fn saturating_mul(self, rhs: Self) -> Self {
        let negative = (self.0 < 0) != (rhs.0 < 0);
        let (a, b) = (self.0.unsigned_abs(), rhs.0.unsigned_abs());
        let (ah, al, bh, bl) = (a >> 16, a & 0xFFFF, b >> 16, b & 0xFFFF);
        // |a·b| / 2¹⁶ = ah·bh·2¹⁶ + (ah·bl + al·bh) + al·bl / 2¹⁶, rounded, in u32 with the
        // carries checked. With ah, bh ≤ 2¹⁵ and al, bl < 2¹⁶, neither the products nor
        // ah·bl + al·bh (< 2³²) nor al·bl + 2¹⁵ overflow; the magnitude is at most 2³¹ (MIN)
        // unless top ≥ 2¹⁵ or a sum carries.
        let top = ah * bh;
        let mid = ah * bl + al * bh;
        let low = (al * bl + (1 << 15)) >> 16;
        let (m, c1) = (top << 16).overflowing_add(mid);
        let (m, c2) = m.overflowing_add(low);
        let fits = top < 1 << 15 && !c1 && !c2;
        if negative {
            if fits && m <= 1 << 31 {
                Self(0i32.wrapping_sub_unsigned(m))
            } else {
                Self::MIN
            }
        } else if fits && m < 1 << 31 {
            Self(m as i32)
        } else {
            Self::MAX
        }
    }

    /// `self ÷ rhs`, rounded to nearest (ties away from zero), saturating; `x ÷ 0` is `MAX`,
    /// `MIN` or 0 by the sign of `x`. Out of line on 32-bit targets: every division of the
    /// engine shares one copy.
    #[cfg_attr(not(target_pointer_width = "64"), inline(never))]
    pub const fn saturating_div(self, rhs: Self) -> Self {
        let (a, b) = (self.0, rhs.0);
        if b == 0 {
            return if a > 0 {
                Self::MAX
            } else if a < 0 {
                Self::MIN
            } else {
                Self::ZERO
            };
        }
        let negative = (a < 0) != (b < 0);
        let q = div_magnitude(a.unsigned_abs(), b.unsigned_abs());
        Self::saturate(if negative { -(q as i64) } else { q as i64 })
    }
}

/// `(n·2¹⁶ + ⌊d/2⌋) / d` rounded down (the magnitude of a Q16 quotient, rounded to nearest),
/// for `n ≤ 2³¹` and `d ≤ 2³¹`; `d == 0` gives `u64::MAX`. Any result of 2³¹ or more means
/// "saturate": on 32-bit targets it is then not exact.
///
/// A 64-bit division is native on 64-bit targets. On 32-bit ones it is a library call of some
/// 350 instructions on a Cortex-M0 (which has no divide instruction at all), so there the
/// quotient is formed in 32-bit arithmetic by shift-and-subtract: the same bits.
#[inline]
const fn div_magnitude(n: u32, d: u32) -> u64 {
    if cfg!(target_pointer_width = "64") {
        div_magnitude_wide(n, d)
    } else {
        div_magnitude_narrow(n, d)
    }
}

/// [`div_magnitude`] with a 64-bit division.
const fn div_magnitude_wide(n: u32, d: u32) -> u64 {
    if d == 0 {
        return u64::MAX;
    }
    (((n as u64) << 16) + (d >> 1) as u64) / d as u64
}

/// [`div_magnitude`] in 32-bit arithmetic.
const fn div_magnitude_narrow(n: u32, d: u32) -> u64 {
    const SATURATED: u64 = 1 << 31;
    if d == 0 {
        return u64::MAX;
    }
    if n >> 15 >= d {
        // n ≥ d·2¹⁵: the quotient is at least 2³¹.
        return SATURATED;
    }
    if d & (d - 1) == 0 {
        // d = 2ᵏ (1.0 and 0.5 are common divisors: slopes of unit-height shapes): a shift.
        // For k ≤ 16 the quotient n·2¹⁶⁻ᵏ is exact (n < 2¹⁵⁺ᵏ from above: it fits); beyond,
        // ⌊(n + 2ᵏ⁻¹⁷) / 2ᵏ⁻¹⁶⌋ rounds as the general case (n + 2¹⁴ fits).
        let k = d.trailing_zeros();
        return if k <= 16 {
            (n << (16 - k)) as u64
        } else {
            ((n + (1 << (k - 17))) >> (k - 16)) as u64
        };
    }
    // The integer part, below 2¹⁵, and usually 0: its bits from the highest, d·2ˢ ≤ n.
    let (mut int, mut r) = (0u32, n);
    if n >= d {
        let mut s = 0;
        while n >> (s + 1) >= d {
            s += 1;
        }
        let mut step = d << s;
        let mut bit = 1 << s;
        while bit != 0 {
            if r >= step {
                r -= step;
                int |= bit;
            }
            step >>= 1;
            bit >>= 1;
        }
    }
    // 16 fraction bits, with r < d ≤ 2³¹ so 2r fits in a u32. The loop ends when the marker
    // bit reaches bit 16: a count the optimiser does not unroll (16 copies of the step would
    // cost some 200 bytes of flash to save a few instructions of loop overhead).
    let mut frac = 1u32;
    while frac < 1 << 16 {
        r <<= 1;
        let step = r >= d;
        if step {
            r -= d;
        }
        frac = (frac << 1) | step as u32;
    }
    // ⌊(q·d + r + ⌊d/2⌋) / d⌋ = q + [r + ⌊d/2⌋ ≥ d]; r + d/2 < 1.5·2³¹ fits.
    let round = (r + (d >> 1) >= d) as u32;
    (((int << 16) | (frac & 0xFFFF)) + round) as u64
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
}

/// The `f64` value of a `Q16` (the key of the configuration checks).
pub(crate) const fn q16_key(x: Q16) -> f64 {
    x.to_f64()
}

const fn q(x: f64) -> Q16 {
    Q16::from_f64(x)
}

const fn quantize_mf(mf: Mf<f64>) -> Mf<Q16> {
    let [a, b, c, d] = mf.params();
    Mf::from_params(mf.kind(), [q(a), q(b), q(c), q(d)])
}

const fn quantize_variable<const NT: usize>(v: &Variable<f64, NT>) -> Variable<Q16, NT> {
    let filler = Term {
        name: v.name,
        mf: Mf::Singleton { c: Q16::ZERO },
    };
    let mut terms = [filler; NT];
    let mut i = 0;
    while i < NT {
        terms[i] = Term {
            name: v.terms[i].name,
            mf: quantize_mf(v.terms[i].mf),
        };
        i += 1;
    }
    Variable {
        name: v.name,
        lo: q(v.lo),
        hi: q(v.hi),
        terms,
        n_terms: v.n_terms,
    }
}

/// A filler for arrays that are then overwritten element by element.
const fn empty_variable<const NT: usize>() -> Variable<Q16, NT> {
    Variable {
        name: crate::name::Name::EMPTY,
        lo: Q16::ZERO,
        hi: Q16::ZERO,
        terms: [Term {
            name: crate::name::Name::EMPTY,
            mf: Mf::Singleton { c: Q16::ZERO },
        }; NT],
        n_terms: 0,
    }
}

/// A filler for arrays that are then overwritten element by element.
const fn empty_sugeno_output<const NI: usize, const NT: usize>() -> SugenoOutput<Q16, NI, NT> {
    SugenoOutput {
        name: crate::name::Name::EMPTY,
        lo: Q16::ZERO,
        hi: Q16::ZERO,
        terms: [SugenoTerm {
            name: crate::name::Name::EMPTY,
            f: Crisp::Constant(Q16::ZERO),
        }; NT],
        n_terms: 0,
    }
}

const fn quantize_no_fire<const NO: usize>(nf: &[NoFire<f64>; NO]) -> [NoFire<Q16>; NO] {
    let mut out = [NoFire::Midpoint; NO];
    let mut o = 0;
    while o < NO {
        out[o] = match nf[o] {
            NoFire::Midpoint => NoFire::Midpoint,
            NoFire::Hold => NoFire::Hold,
            NoFire::Value(v) => NoFire::Value(q(v)),
        };
        o += 1;
    }
    out
}

const fn quantize_base<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    b: &RuleBase<f64, NI, NO, NT, NR>,
) -> RuleBase<Q16, NI, NO, NT, NR> {
    let mut inputs = [empty_variable(); NI];
    let mut i = 0;
    while i < NI {
        inputs[i] = quantize_variable(&b.inputs[i]);
        i += 1;
    }
    let mut rules = [Rule {
        antecedent: [crate::rule::Literal::Any; NI],
        consequent: [crate::rule::Literal::Any; NO],
        connective: crate::rule::Connective::And,
        weight: Q16::ONE,
    }; NR];
    let mut r = 0;
    while r < NR {
        let src = &b.rules[r];
        rules[r] = Rule {
            antecedent: src.antecedent,
            consequent: src.consequent,
            connective: src.connective,
            weight: q(src.weight),
        };
        r += 1;
    }
    RuleBase {
        inputs,
        n_inputs: b.n_inputs,
        rules,
        n_rules: b.n_rules,
        input_policy: b.input_policy,
    }
}

impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Mamdani<Q16, NI, NO, NT, NR, P, M>
where
    P: Copy,
    M: Math<Q16>,
{
    /// `engine` with every parameter rounded to the nearest [`Q16`] (any math backend `M`),
    /// checked again; an error names what the rounding broke (a range that became empty, ...).
    pub const fn try_quantize<M2>(
        engine: &Mamdani<f64, NI, NO, NT, NR, P, M2>,
    ) -> Result<Self, ConfigError> {
        let mut outputs = [empty_variable(); NO];
        let mut o = 0;
        while o < NO {
            outputs[o] = quantize_variable(&engine.outputs[o]);
            o += 1;
        }
        let e = Self {
            base: quantize_base(&engine.base),
            outputs,
            n_outputs: engine.n_outputs,
            ops: engine.ops,
            defuzz: engine.defuzz,
            no_fire: quantize_no_fire(&engine.no_fire),
            chained: false,
            math: core::marker::PhantomData,
        };
        e.checked()
    }

    /// As [`Mamdani::try_quantize`].
    ///
    /// # Panics
    /// If the rounded configuration is invalid; in a `const` item that is a compile error.
    pub const fn quantize<M2>(engine: &Mamdani<f64, NI, NO, NT, NR, P, M2>) -> Self {
        match Self::try_quantize(engine) {
            Ok(e) => e,
            Err(e) => panic!("{}", e.kind.message()),
        }
    }
}

const fn quantize_crisp<const NI: usize>(c: Crisp<f64, NI>) -> Crisp<Q16, NI> {
    match c {
        Crisp::Constant(v) => Crisp::Constant(q(v)),
        Crisp::Linear { coeffs, offset } => {
            let mut out = [Q16::ZERO; NI];
            let mut i = 0;
            while i < NI {
                out[i] = q(coeffs[i]);
                i += 1;
            }
            Crisp::Linear {
                coeffs: out,
                offset: q(offset),
            }
        }
    }
}

const fn quantize_sugeno_output<const NI: usize, const NT: usize>(
    v: &SugenoOutput<f64, NI, NT>,
) -> SugenoOutput<Q16, NI, NT> {
    let mut terms = [SugenoTerm {
        name: v.name,
        f: Crisp::Constant(Q16::ZERO),
    }; NT];
    let mut i = 0;
    while i < NT {
        terms[i] = SugenoTerm {
            name: v.terms[i].name,
            f: quantize_crisp(v.terms[i].f),
        };
        i += 1;
    }
    SugenoOutput {
        name: v.name,
        lo: q(v.lo),
        hi: q(v.hi),
        terms,
        n_terms: v.n_terms,
    }
}

impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Sugeno<Q16, NI, NO, NT, NR, P, M>
where
    P: Copy,
    M: Math<Q16>,
{
    /// `engine` with every parameter rounded to the nearest [`Q16`] (any math backend `M`),
    /// checked again.
    pub const fn try_quantize<M2>(
        engine: &Sugeno<f64, NI, NO, NT, NR, P, M2>,
    ) -> Result<Self, ConfigError> {
        let mut outputs = [empty_sugeno_output(); NO];
        let mut o = 0;
        while o < NO {
            outputs[o] = quantize_sugeno_output(&engine.outputs[o]);
            o += 1;
        }
        let e = Self {
            base: quantize_base(&engine.base),
            outputs,
            n_outputs: engine.n_outputs,
            ops: engine.ops,
            method: engine.method,
            no_fire: quantize_no_fire(&engine.no_fire),
            math: core::marker::PhantomData,
        };
        match e.check() {
            Ok(()) => Ok(e),
            Err(err) => Err(err),
        }
    }

    /// As [`Sugeno::try_quantize`].
    ///
    /// # Panics
    /// If the rounded configuration is invalid; in a `const` item that is a compile error.
    pub const fn quantize<M2>(engine: &Sugeno<f64, NI, NO, NT, NR, P, M2>) -> Self {
        match Self::try_quantize(engine) {
            Ok(e) => e,
            Err(e) => panic!("{}", e.kind.message()),
        }
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "conversions are checked for exact values")]
mod tests {
    use super::*;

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

    /// `×` and `÷` against the exact `f64` result, rounded and saturated, on awkward operands.
    #[test]
    fn mul_div_match_rounded_f64() {
        let vals = [
            i32::MIN,
            i32::MIN + 1,
            -(1 << 20) - 7,
            -65536,
            -65535,
            -3,
            -1,
            0,
            1,
            2,
            3,
            32768,
            65535,
            65536,
            65537,
            123_456_789,
            i32::MAX - 1,
            i32::MAX,
        ];
        let round = |x: f64| {
            // Exact reference in f64: |x|·2¹⁶ < 2⁵³ for these operands.
            let y = x * SCALE;
            let r = if y >= 0.0 {
                (y + 0.5).floor()
            } else {
                -((-y + 0.5).floor())
            };
            r.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32
        };
        for &a in &vals {
            for &b in &vals {
                let (x, y) = (bits(a).to_f64(), bits(b).to_f64());
                let p = bits(a) * bits(b);
                // The f64 product of two 31-bit values can be inexact: compare in i128.
                let exact = i128::from(a) * i128::from(b);
                let half = 1i128 << 15;
                let want = if exact >= 0 {
                    (exact + half) >> 16
                } else {
                    -((half - exact) >> 16)
                };
                let want = want.clamp(i128::from(i32::MIN), i128::from(i32::MAX));
                assert_eq!(i128::from(p.to_bits()), want, "{x} × {y}");
                if b != 0 {
                    let d = bits(a) / bits(b);
                    let exact = (i128::from(a) << 16) as f64 / f64::from(b);
                    let want = round(exact / SCALE);
                    assert!(
                        (i64::from(d.to_bits()) - i64::from(want)).abs() <= 1,
                        "{x} ÷ {y}: {d:?}"
                    );
                }
            }
        }
    }

    /// The 32-bit division gives the 64-bit one's bits (both are compiled on every target).
    #[test]
    fn narrow_division_matches_wide() {
        let edges = [
            0u32,
            1,
            2,
            3,
            0x7FFF,
            0x8000,
            0xFFFF,
            0x1_0000,
            0x1_0001,
            12_345_678,
            0x7FFF_FFFE,
            0x7FFF_FFFF,
            1 << 31,
        ];
        let check = |n: u32, d: u32| {
            let (wide, narrow) = (div_magnitude_wide(n, d), div_magnitude_narrow(n, d));
            // Beyond 2³¹ both only mean "saturate".
            assert!(
                wide == narrow || (wide >= 1 << 31 && narrow >= 1 << 31),
                "{n} / {d}: {wide} vs {narrow}"
            );
        };
        for &n in &edges {
            for &d in &edges {
                check(n, d);
            }
            // Every power of two (the shift), and its neighbours.
            for k in 0..32 {
                for d in [(1u32 << k) - 1, 1 << k, (1 << k) + 1] {
                    check(n, d.min(1 << 31));
                }
            }
        }
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            // Magnitudes of every size: shift each operand right by a random amount.
            let n = ((x as u32) >> ((x >> 32) % 32)).min(1 << 31);
            let d = (((x >> 40) as u32) << 8 >> ((x >> 36) % 32)).min(1 << 31);
            check(n, d);
            check(n, 1 << ((x >> 58) % 32));
        }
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

    #[test]
    fn formatting() {
        extern crate std;
        use std::format;
        assert_eq!(format!("{}", Q16::from_f64(-2.5)), "-2.5");
        assert_eq!(format!("{:?}", <Q16 as Real>::HALF), "Q16(0.5)");
    }
}
