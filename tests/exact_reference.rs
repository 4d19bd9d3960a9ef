//! The exact centroid against `conformance/exact/reference_grid.csv` (computed analytically by
//! an independent implementation), and MATLAB's 101-point centroid against the same grid.
//!
//! Each limit is a small margin over the figure the root README states ("Accuracy"), so that
//! a change that moves a figure fails here and the README gets the new one.

mod common;

use fuzzy_core::{Defuzz, Options};
use fuzzydrive::controllers::{PaperController, SEED, SEED_F32};

fn max_err(rows: &[[f64; 4]], f: impl Fn(f64, f64) -> [f64; 2]) -> (f64, [f64; 2]) {
    let mut worst = (0.0, [0.0; 2]);
    for r in rows {
        let [right, left] = f(r[0], r[1]);
        for e in [(right - r[2]).abs(), (left - r[3]).abs()] {
            assert!(e.is_finite());
            if e > worst.0 {
                worst = (e, [r[0], r[1]]);
            }
        }
    }
    worst
}

/// README 2.7e-15 (measured 2.665e-15): rounding only; the limit is 1.5× that.
const EXACT_F64_MAX: f64 = 4e-15;
/// README 9.1e-7 (measured 9.113e-7); 1.5×.
const EXACT_F32_MAX: f64 = 1.4e-6;
/// README 4.2e-2 (measured 4.172e-2; the bound h/2 = 0.05 holds everywhere).
const SAMPLED_101_MAX: f64 = 4.25e-2;
/// README 4.1e-3 (measured 4.124e-3).
const SAMPLED_1001_MAX: f64 = 4.15e-3;

#[test]
fn exact_centroid_f64() {
    let Some(rows) = common::reference_grid() else {
        return;
    };
    let (err, at) = max_err(&rows, |a, d| SEED.eval(&[a, d]));
    println!("exact centroid f64: max abs error {err:.3e} at {at:?}");
    assert!(err <= EXACT_F64_MAX, "max error {err:e} at {at:?}");
}

#[test]
fn exact_centroid_f32() {
    let Some(rows) = common::reference_grid() else {
        return;
    };
    let (err, at) = max_err(&rows, |a, d| {
        let [r, l] = SEED_F32.eval(&[a as f32, d as f32]);
        [f64::from(r), f64::from(l)]
    });
    println!("exact centroid f32: max abs error {err:.3e} at {at:?}");
    assert!(err <= EXACT_F32_MAX, "max error {err:e} at {at:?}");
}

/// MATLAB's default (101 points, endpoints included) is a discretisation. Wherever the
/// aggregated set is non-zero at a range end (whenever S = trimf(0, 0, 3) fires: it is clipped,
/// not zero, at 0 rad/s) the plain sum gives the end sample a whole weight instead of half,
/// which moves the centroid by up to half a sample spacing, h/2 = 0.05 rad/s; where the set
/// vanishes at both ends the error is O(h²). We require the h/2 bound everywhere, and check one
/// value against an independent evaluation.
///
/// (The reference README states a 101-point error of at most 6.4e-4 on this grid; an
/// independent Python evaluation at (−0.15708, 0) gives 0.99191 against the exact 1.02132,
/// an error of 2.9e-2, so that figure cannot hold at distance 0.)
#[test]
fn sampled_101_within_discretisation() {
    let Some(rows) = common::reference_grid() else {
        return;
    };
    let sampled: PaperController<f64> = rebuild_with(Defuzz::MATLAB);
    let (err, at) = max_err(&rows, |a, d| sampled.eval(&[a, d]));
    println!("101-point centroid f64: max abs error {err:.3e} at {at:?}");
    assert!(err <= 0.05, "max error {err:e} at {at:?}");
    // The README's figure: 0.42 of a sample spacing, at the end-bias point checked below.
    assert!(
        (4.1e-2..=SAMPLED_101_MAX).contains(&err),
        "max error {err:e} at {at:?}, README 4.2e-2"
    );
    // Independent (Python) evaluation of MATLAB's formula at this point.
    let v = sampled.eval(&[-0.1570800000000001, 0.0])[0];
    assert!((v - 0.9919138397742328).abs() < 1e-12, "{v}");
    // Ten times the points: ten times less end bias.
    let fine: PaperController<f64> = rebuild_with(Defuzz::Centroid { points: 1001 });
    let (err_fine, _) = max_err(&rows, |a, d| fine.eval(&[a, d]));
    println!("1001-point centroid f64: max abs error {err_fine:.3e}");
    assert!(
        err_fine <= SAMPLED_1001_MAX && err_fine < err / 5.0,
        "{err_fine:e}"
    );
}

fn rebuild_with(defuzz: Defuzz) -> PaperController<f64> {
    SEED.with_options(Options {
        defuzz,
        ..SEED.options()
    })
}
