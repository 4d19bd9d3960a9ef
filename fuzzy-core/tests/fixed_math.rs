//! `Q16`'s elementary functions against `libm` in `f64`, on arbitrary operands (the unit tests
//! in `src/fixed/math.rs` sweep them densely): each within the bound its documentation states.
#![cfg(all(feature = "fixed", feature = "libm"))]

use fuzzy_core::Q16;
use proptest::prelude::*;

const STEP: f64 = 1.0 / 65536.0;

fn q(bits: i32) -> Q16 {
    Q16::from_bits(bits)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    #[test]
    fn sin_cos_within_a_step(b in any::<i32>()) {
        let x = q(b);
        let (s, c) = x.sin_cos();
        prop_assert!((s.to_f64() - libm::sin(x.to_f64())).abs() <= STEP);
        prop_assert!((c.to_f64() - libm::cos(x.to_f64())).abs() <= STEP);
        prop_assert_eq!((x.sin(), x.cos()), (s, c));
    }

    #[test]
    fn polar_within_its_bounds(bx in any::<i32>(), by in any::<i32>(), shift in 0u32..31) {
        // Vectors of every length: the shift makes short ones common.
        let (x, y) = (q(bx >> shift), q(by >> shift));
        let (r, a) = x.polar(y);
        let want_r = libm::hypot(x.to_f64(), y.to_f64()).min(Q16::MAX.to_f64());
        prop_assert!((r.to_f64() - want_r).abs() <= STEP + want_r * 2f64.powi(-23));
        prop_assert!((a.to_f64() - libm::atan2(y.to_f64(), x.to_f64())).abs() <= STEP);
        prop_assert_eq!((x.hypot(y), y.atan2(x)), (r, a));
    }

    #[test]
    fn sqrt_correctly_rounded(b in 0i32..=i32::MAX) {
        let x = q(b);
        prop_assert_eq!(x.sqrt(), Q16::from_f64(libm::sqrt(x.to_f64())));
    }

    #[test]
    fn exp_m1_within_its_bound(b in (-14i32 << 16)..(11 << 16)) {
        let x = q(b);
        let want = libm::expm1(x.to_f64()).min(Q16::MAX.to_f64());
        prop_assert!((x.exp_m1().to_f64() - want).abs() <= STEP + want.abs() * 2f64.powi(-24));
    }

    #[test]
    fn ln_within_a_step(b in 1i32..=i32::MAX) {
        let x = q(b);
        prop_assert!((x.ln().to_f64() - libm::log(x.to_f64())).abs() <= STEP);
    }

    #[test]
    fn remainder_and_floor_exact(a in any::<i32>(), d in any::<i32>()) {
        prop_assume!(d != 0);
        let (x, y) = (q(a), q(d));
        // Both exact, so the `f64` results are `Q16`s.
        prop_assert_eq!(x.remainder(y), Q16::from_f64(libm::remainder(x.to_f64(), y.to_f64())));
        prop_assert_eq!(x.floor(), Q16::from_f64(libm::floor(x.to_f64())));
    }
}
