//! Properties of the shipped controllers over their whole input space.
//!
//! Every controller of `controllers` and `fixed_point` (`PAPER`, `PAPER_F32`, `SEED`,
//! `SEED_F32`, `PAPER_MONOTONE`, `PAPER_Q16`, `PAPER_Q16_SAMPLED`, `AGILE`, `AGILE_F32`,
//! `AGILE_Q16`), directly and through the
//! [`Fuzzy`] adapter the navigator uses, from `f64` and from `f32` inputs: no panic, finite
//! outputs inside the output range, whatever the input. The inputs over-represent the awkward
//! values (NaN, ±∞, ±0, ±MAX, ±MIN_POSITIVE, subnormals, every input range's ends and their
//! neighbours one ulp inside and outside), as `diffdrive/tests/properties.rs` does; a uniform
//! draw of bit patterns would give ±∞ or ±0 about once in 10⁹ inputs.
#![expect(
    clippy::float_cmp,
    reason = "exact results: eval against infer, the adapter against its engine, the no-fire value"
)]

use diffdrive::{GoalErrors, Pose};
use fuzzy_core::{Engine, Inference, Q16, Real, Status};
use fuzzydrive::controllers::{
    AGILE, AGILE_F32, Fuzzy, PAPER, PAPER_F32, PAPER_MONOTONE, SEED, SEED_F32,
};
use fuzzydrive::fixed_point::{AGILE_Q16, PAPER_Q16, PAPER_Q16_SAMPLED};
use fuzzydrive::navigator::Controller;
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::TestCaseError;

/// `x` and its neighbours one ulp below and above (for a float type's bits).
macro_rules! neighbours {
    ($t:ty, $x:expr) => {{
        let x: $t = $x;
        let step = |up: bool| {
            if x == 0.0 {
                let tiny = <$t>::from_bits(1);
                if up { tiny } else { -tiny }
            } else if (x > 0.0) == up {
                <$t>::from_bits(x.to_bits() + 1)
            } else {
                <$t>::from_bits(x.to_bits() - 1)
            }
        };
        [step(false), x, step(true)]
    }};
}

/// Any `f64`, with the awkward values over-represented: the special values, every shipped
/// input range's ends and their neighbours, values inside and just outside the ranges, and
/// any bit pattern.
fn awkward_f64() -> impl Strategy<Value = f64> {
    let mut special = vec![
        f64::NAN,
        -f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        f64::MIN_POSITIVE / 2.0,
        -f64::MIN_POSITIVE / 2.0,
        f64::from_bits(1),
        -f64::from_bits(1),
    ];
    let mut edges = Vec::new();
    for e in [&PAPER, &SEED] {
        for i in 0..2 {
            let (lo, hi) = e.input_range(i).unwrap();
            edges.extend(neighbours!(f64, lo));
            edges.extend(neighbours!(f64, hi));
        }
    }
    edges.extend(neighbours!(f64, PAPER_MONOTONE.input_range(1).unwrap().1));
    special.extend(&edges);
    prop_oneof![
        3 => select(special),
        3 => select(edges),
        2 => -4.0..40.0_f64,
        1 => -1e3..1e3_f64,
        1 => any::<u64>().prop_map(f64::from_bits),
    ]
}

/// [`awkward_f64`] for `f32`.
fn awkward_f32() -> impl Strategy<Value = f32> {
    let mut special = vec![
        f32::NAN,
        -f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        0.0,
        -0.0,
        f32::MAX,
        f32::MIN,
        f32::MIN_POSITIVE,
        -f32::MIN_POSITIVE,
        f32::MIN_POSITIVE / 2.0,
        -f32::MIN_POSITIVE / 2.0,
        f32::from_bits(1),
        -f32::from_bits(1),
    ];
    let mut edges = Vec::new();
    for e in [&PAPER_F32, &SEED_F32] {
        for i in 0..2 {
            let (lo, hi) = e.input_range(i).unwrap();
            edges.extend(neighbours!(f32, lo));
            edges.extend(neighbours!(f32, hi));
        }
    }
    special.extend(&edges);
    prop_oneof![
        3 => select(special),
        3 => select(edges),
        2 => -4.0..40.0_f32,
        1 => -1e3..1e3_f32,
        1 => any::<u32>().prop_map(f32::from_bits),
    ]
}

/// `engine` at `x`: finite outputs inside its output ranges, never `NonFinite`; returns the
/// inference for further checks.
fn in_range<E, const NR: usize>(
    name: &str,
    engine: &E,
    x: [E::Num; 2],
) -> Result<Inference<E::Num, 2, NR>, String>
where
    E: Engine<2, 2, Inference = Inference<<E as Engine<2, 2>>::Num, 2, NR>>,
    E::Num: core::fmt::Debug + PartialOrd,
{
    let out = engine.infer(&x);
    for (o, v) in out.outputs.iter().enumerate() {
        let (lo, hi) = engine.output_range(o).unwrap();
        if !(v.is_finite() && *v >= lo && *v <= hi) {
            return Err(format!(
                "{name} at {x:?}: output {o} = {v:?} not in [{lo:?}, {hi:?}]"
            ));
        }
    }
    if out.status.contains(&Status::NonFinite) {
        return Err(format!("{name} at {x:?}: {:?}", out.status));
    }
    if engine.eval(&x).map(Real::to_f64) != out.outputs.map(Real::to_f64) {
        return Err(format!("{name} at {x:?}: eval differs from infer"));
    }
    Ok(out)
}

/// The [`Fuzzy`] adapter around `engine` on a plant in `T`: the wheel speeds are the engine's
/// outputs for the converted inputs, in the output range.
fn adapter<E, T>(name: &str, engine: &E, errors: GoalErrors<T>) -> Result<(), String>
where
    E: Engine<2, 2>,
    E::Num: fuzzydrive::controllers::EngineNum<T>,
    T: Copy + Real + core::fmt::Debug + PartialOrd + Default,
{
    use fuzzydrive::controllers::EngineNum;
    let x = [
        E::Num::from_plant(errors.angle_error_rad),
        E::Num::from_plant(errors.distance_m),
    ];
    let want = engine.eval(&x).map(EngineNum::to_plant);
    let pose = Pose::new(T::default(), T::default(), T::default());
    let got = Fuzzy::new(engine).command(&errors, &pose);
    let got = [got.right_radps, got.left_radps];
    for (o, v) in got.iter().enumerate() {
        let (lo, hi) = engine.output_range(o).unwrap();
        let (lo, hi): (T, T) = (lo.to_plant(), hi.to_plant());
        if !(v.is_finite() && *v >= lo && *v <= hi) {
            return Err(format!("Fuzzy({name}) at {errors:?}: wheel {o} = {v:?}"));
        }
    }
    if got.map(Real::to_f64) != want.map(Real::to_f64) {
        return Err(format!(
            "Fuzzy({name}) at {errors:?}: {got:?}, the engine gives {want:?}"
        ));
    }
    Ok(())
}

/// A NaN input matches no term: no rule fires and the no-fire policy applies (`PAPER`'s
/// family: stop, 0; `SEED`'s: MATLAB's midpoint of the range).
fn nan_policy<T: Real + core::fmt::Debug, const NR: usize>(
    name: &str,
    x: [T; 2],
    out: &Inference<T, 2, NR>,
    no_fire: f64,
) -> Result<(), String> {
    if x.iter().any(|v| v.is_nan())
        && (out.status != [Status::NoRuleFired; 2] || out.outputs.map(Real::to_f64) != [no_fire; 2])
    {
        return Err(format!(
            "{name} at {x:?}: {out:?}, want no rule fired and {no_fire}"
        ));
    }
    Ok(())
}

fn errors<T: Copy + Default>(a: T, d: T) -> GoalErrors<T> {
    GoalErrors {
        distance_m: d,
        heading_rad: T::default(),
        angle_error_rad: a,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// `f64` inputs: the `f64` controllers, the Q16 ones after the adapter's rounding, and the
    /// adapter on an `f64` plant around each.
    #[test]
    fn any_f64_inputs_give_finite_in_range_outputs(a in awkward_f64(), d in awkward_f64()) {
        let x = [a, d];
        let out = in_range("PAPER", &PAPER, x).map_err(TestCaseError::fail)?;
        nan_policy("PAPER", x, &out, 0.0).map_err(TestCaseError::fail)?;
        let out = in_range("PAPER_MONOTONE", &PAPER_MONOTONE, x).map_err(TestCaseError::fail)?;
        nan_policy("PAPER_MONOTONE", x, &out, 0.0).map_err(TestCaseError::fail)?;
        let out = in_range("SEED", &SEED, x).map_err(TestCaseError::fail)?;
        nan_policy("SEED", x, &out, 5.0).map_err(TestCaseError::fail)?;
        let out = in_range("AGILE", &AGILE, x).map_err(TestCaseError::fail)?;
        nan_policy("AGILE", x, &out, 0.0).map_err(TestCaseError::fail)?;
        let q = [Q16::from_f64(a), Q16::from_f64(d)];
        in_range("PAPER_Q16", &PAPER_Q16, q).map_err(TestCaseError::fail)?;
        in_range("AGILE_Q16", &AGILE_Q16, q).map_err(TestCaseError::fail)?;
        in_range("PAPER_Q16_SAMPLED", &PAPER_Q16_SAMPLED, q).map_err(TestCaseError::fail)?;
        let e = errors(a, d);
        adapter("PAPER", &PAPER, e).map_err(TestCaseError::fail)?;
        adapter("PAPER_MONOTONE", &PAPER_MONOTONE, e).map_err(TestCaseError::fail)?;
        adapter("SEED", &SEED, e).map_err(TestCaseError::fail)?;
        adapter("PAPER_Q16", &PAPER_Q16, e).map_err(TestCaseError::fail)?;
        adapter("PAPER_Q16_SAMPLED", &PAPER_Q16_SAMPLED, e).map_err(TestCaseError::fail)?;
        adapter("AGILE", &AGILE, e).map_err(TestCaseError::fail)?;
        adapter("AGILE_Q16", &AGILE_Q16, e).map_err(TestCaseError::fail)?;
    }

    /// `f32` inputs: the `f32` controllers, the Q16 ones after the adapter's rounding (as on the
    /// Cortex-M0), and the adapter on an `f32` plant around each.
    #[test]
    fn any_f32_inputs_give_finite_in_range_outputs(a in awkward_f32(), d in awkward_f32()) {
        let x = [a, d];
        let out = in_range("PAPER_F32", &PAPER_F32, x).map_err(TestCaseError::fail)?;
        nan_policy("PAPER_F32", x, &out, 0.0).map_err(TestCaseError::fail)?;
        let out = in_range("SEED_F32", &SEED_F32, x).map_err(TestCaseError::fail)?;
        nan_policy("SEED_F32", x, &out, 5.0).map_err(TestCaseError::fail)?;
        let out = in_range("AGILE_F32", &AGILE_F32, x).map_err(TestCaseError::fail)?;
        nan_policy("AGILE_F32", x, &out, 0.0).map_err(TestCaseError::fail)?;
        let q = [Q16::from_f32(a), Q16::from_f32(d)];
        in_range("PAPER_Q16", &PAPER_Q16, q).map_err(TestCaseError::fail)?;
        in_range("AGILE_Q16", &AGILE_Q16, q).map_err(TestCaseError::fail)?;
        in_range("PAPER_Q16_SAMPLED", &PAPER_Q16_SAMPLED, q).map_err(TestCaseError::fail)?;
        let e = errors(a, d);
        adapter("PAPER_F32", &PAPER_F32, e).map_err(TestCaseError::fail)?;
        adapter("SEED_F32", &SEED_F32, e).map_err(TestCaseError::fail)?;
        adapter("AGILE_F32", &AGILE_F32, e).map_err(TestCaseError::fail)?;
        adapter("PAPER_Q16", &PAPER_Q16, e).map_err(TestCaseError::fail)?;
        adapter("AGILE_Q16", &AGILE_Q16, e).map_err(TestCaseError::fail)?;
        adapter("PAPER_Q16_SAMPLED", &PAPER_Q16_SAMPLED, e).map_err(TestCaseError::fail)?;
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

/// The strategies really produce the awkward values (a guard against a strategy that drifts
/// back to uniform bit patterns): each of them shows up within 2,000 draws.
#[test]
fn the_inputs_cover_the_awkward_values() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let draws: Vec<f64> = (0..2000)
        .map(|_| awkward_f64().new_tree(&mut runner).unwrap().current())
        .collect();
    let pi_up = neighbours!(f64, std::f64::consts::PI)[2];
    for (what, hit) in [
        ("NaN", draws.iter().any(|v| v.is_nan())),
        ("+inf", draws.contains(&f64::INFINITY)),
        ("-inf", draws.contains(&f64::NEG_INFINITY)),
        (
            "-0",
            draws.iter().any(|v| *v == 0.0 && v.is_sign_negative()),
        ),
        ("subnormal", draws.iter().any(|v| v.is_subnormal())),
        ("MAX", draws.contains(&f64::MAX)),
        ("π + 1 ulp", draws.contains(&pi_up)),
    ] {
        assert!(hit, "{what} never drawn");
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
            assert_eq!(
                AGILE.infer(&[a, d]).status,
                [Status::Fired; 2],
                "({a}, {d})"
            );
        }
    }
}
