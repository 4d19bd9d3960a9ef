//! Properties of the paper's controller over its whole input space.

use fuzzy_core::Status;
use fuzzydrive::controllers::{PAPER, PAPER_F32};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    /// Any f32 bit pattern (NaN, ±∞, subnormals included): finite outputs in the output range,
    /// no panic.
    #[test]
    fn any_f32_inputs_give_finite_in_range_outputs(a in any::<u32>(), d in any::<u32>()) {
        let x = [f32::from_bits(a), f32::from_bits(d)];
        let out = PAPER_F32.infer(&x);
        for (v, var) in out.outputs.iter().zip(PAPER_F32.outputs()) {
            let (lo, hi) = var.range();
            prop_assert!(v.is_finite() && *v >= lo && *v <= hi, "{x:?} -> {v}");
        }
        if x.iter().any(|v| v.is_nan()) {
            // NaN matches no term: no rule fires and the policy (stop) applies.
            prop_assert_eq!(out.status, [Status::NoRuleFired; 2]);
            prop_assert!(out.outputs.iter().all(|v| *v == 0.0));
        }
    }

    /// In the controller's domain the outputs are never negative, and f32 follows f64.
    #[test]
    fn wheel_speeds_nonnegative_and_f32_tracks_f64(
        a in -std::f64::consts::PI..=std::f64::consts::PI,
        d in 0.0f64..40.0,
    ) {
        let [r, l] = PAPER.eval(&[a, d]);
        prop_assert!(r >= -1e-12 && l >= -1e-12, "{r} {l}");
        let [r32, l32] = PAPER_F32.eval(&[a as f32, d as f32]);
        prop_assert!((f64::from(r32) - r).abs() < 1e-4 && (f64::from(l32) - l).abs() < 1e-4);
    }
}

/// Every input in the domain fires some rule (the partitions cover it).
#[test]
fn some_rule_fires_everywhere() {
    for i in 0..=200 {
        for j in 0..=200 {
            let a = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * f64::from(i) / 200.0;
            let d = 40.0 * f64::from(j) / 200.0;
            assert_eq!(
                PAPER.infer(&[a, d]).status,
                [Status::Fired; 2],
                "({a}, {d})"
            );
        }
    }
}
