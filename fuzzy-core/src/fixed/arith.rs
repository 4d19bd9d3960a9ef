//! The `Q16` multiply and divide: rounded to nearest, saturating, in 32-bit arithmetic on
//! 32-bit targets so that a Cortex-M0 needs no 64-bit library call.

use super::Q16;

impl Q16 {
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

#[cfg(test)]
mod tests {
    use super::super::SCALE;
    use super::*;

    fn bits(b: i32) -> Q16 {
        Q16::from_bits(b)
    }

    /// A product of exactly 2¹⁵ (2³¹ in bits) is one past `MAX`: it saturates; its negative
    /// is `MIN` exactly. (1.5 × 21845.33… reaches 2³¹ through the sum of the partial
    /// products, where 128 × 256 reaches it through the high halves alone.)
    #[test]
    fn the_product_at_the_edge_saturates() {
        let (a, b) = (bits(98_304), bits(1_431_655_765));
        assert_eq!(a.saturating_mul(b), Q16::MAX);
        assert_eq!((-a).saturating_mul(b), Q16::MIN);
        let (a, b) = (Q16::from_int(128), Q16::from_int(256));
        assert_eq!(a.saturating_mul(b), Q16::MAX);
        assert_eq!((-a).saturating_mul(b), Q16::MIN);
        assert_eq!(a.saturating_mul(-b), Q16::MIN);
        assert_eq!(bits(i32::MIN).saturating_mul(Q16::ONE), Q16::MIN);
        assert_eq!(bits(i32::MIN).saturating_mul(-Q16::ONE), Q16::MAX);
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
}
