//! The 27 engines of `shared/conformance/matlab/` (MATLAB `evalfis` outputs) read with the
//! `.fis` parser and evaluated with MATLAB's defaults: agreement to 1e-13 × output range (f64;
//! the README's measured worst is 7.3e-14).
//!
//! The data are read from the sibling `shared/` folder at test time and never copied into the
//! repository. Without it the tests say so and pass. `FUZZYDRIVE_CONFORMANCE_DIR` overrides
//! the location.
#![cfg(feature = "libm")]

use std::path::{Path, PathBuf};

use fuzzy_core::fis::{self, Fis};

type F64Fis = Fis<f64, 8, 4, 64, 64>;
type F32Fis = Fis<f32, 8, 4, 64, 64>;

fn folder() -> Option<PathBuf> {
    let dir = std::env::var_os("FUZZYDRIVE_CONFORMANCE_DIR").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/conformance/matlab"),
        PathBuf::from,
    );
    if dir.is_dir() {
        Some(dir)
    } else {
        println!(
            "SKIPPED: MATLAB conformance data not found at {} (set FUZZYDRIVE_CONFORMANCE_DIR)",
            dir.display()
        );
        None
    }
}

/// Every `(stem, .fis text, rows)` of the folder, sorted by stem.
fn engines(dir: &Path) -> Vec<(String, String, Vec<Vec<f64>>)> {
    let mut stems: Vec<String> = std::fs::read_dir(dir)
        .expect("read conformance folder")
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "fis").then(|| p.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    stems.sort();
    stems
        .into_iter()
        .map(|stem| {
            let text = std::fs::read_to_string(dir.join(format!("{stem}.fis"))).expect("read .fis");
            let csv = std::fs::read_to_string(dir.join(format!("{stem}.csv"))).expect("read .csv");
            let rows = csv
                .lines()
                .skip(1)
                .filter(|l| !l.trim().is_empty())
                .map(|l| {
                    l.split(',')
                        .map(|x| x.trim().parse::<f64>().expect("csv number"))
                        .collect()
                })
                .collect();
            (stem, text, rows)
        })
        .collect()
}

/// The largest error of `eval` over `rows`, relative to `scales` (one per output).
fn worst(
    fis_in: usize,
    scales: &[f64],
    rows: &[Vec<f64>],
    eval: impl Fn(&[f64]) -> Vec<f64>,
) -> f64 {
    let mut worst = 0.0f64;
    for row in rows {
        let (x, want) = row.split_at(fis_in);
        let got = eval(x);
        for ((g, w), scale) in got.iter().zip(want).zip(scales) {
            let e = (g - w).abs() / scale;
            assert!(e.is_finite(), "non-finite output {g} for {x:?}");
            worst = worst.max(e);
        }
    }
    worst
}

/// Per output, the width of its range, or 1 where the range is empty (juggler's `[0 0]`:
/// absolute error, as the conformance README says).
fn range_scales(f: &F64Fis) -> Vec<f64> {
    (0..f.n_outputs())
        .map(|o| {
            let (_, (lo, hi)) = f.output(o).expect("output");
            if hi > lo { hi - lo } else { 1.0 }
        })
        .collect()
}

#[test]
fn all_27_engines_match_matlab_to_1e_9_of_range() {
    let Some(dir) = folder() else { return };
    let engines = engines(&dir);
    assert_eq!(
        engines.len(),
        27,
        "expected the 27 conformance engines in {}",
        dir.display()
    );
    let mut failures = Vec::new();
    for (stem, text, rows) in &engines {
        let f: F64Fis = fis::parse(text).unwrap_or_else(|e| panic!("{stem}.fis: {e}"));
        let n_in = f.inputs().len();
        assert_eq!(rows[0].len(), n_in + f.n_outputs(), "{stem}: csv columns");
        let err = worst(n_in, &range_scales(&f), rows, |x| {
            let mut input = [0.0; 8];
            input[..n_in].copy_from_slice(x);
            f.eval(&input)[..f.n_outputs()].to_vec()
        });
        println!("{stem:48} {:>5} rows  max err/range {err:.2e}", rows.len());
        // A small margin over the README's figure (7.3e-14, invkine2), so that a regression
        // of a few ulps fails.
        if err > 1e-13 {
            failures.push(format!("{stem}: {err:e}"));
        }
    }
    assert!(failures.is_empty(), "beyond 1e-13 × range: {failures:?}");
}

/// parse → write → parse gives the same engine, and writing again gives the same text.
#[test]
fn all_27_engines_round_trip() {
    let Some(dir) = folder() else { return };
    for (stem, text, _) in engines(&dir) {
        let a: F64Fis = fis::parse(&text).unwrap_or_else(|e| panic!("{stem}: {e}"));
        let written = a.to_string();
        let b: F64Fis =
            fis::parse(&written).unwrap_or_else(|e| panic!("{stem} rewritten: {e}\n{written}"));
        assert_eq!(a, b, "{stem}");
        assert_eq!(written, b.to_string(), "{stem}");
    }
}

/// The same files in `f32`: within 2e-6 (the README's figure is 1.3e-6) of the larger of the output range and the largest
/// MATLAB output (several Sugeno outputs leave their range by far: invkine2 reaches −989 in
/// [0 3.1]); f32 carries 24 bits and linear consequents cancel some of them.
#[test]
fn all_27_engines_in_f32() {
    let Some(dir) = folder() else { return };
    let mut overall = 0.0f64;
    for (stem, text, rows) in engines(&dir) {
        let f: F32Fis = fis::parse(&text).unwrap_or_else(|e| panic!("{stem}: {e}"));
        let n_in = f.inputs().len();
        let scales: Vec<f64> = (0..f.n_outputs())
            .map(|o| {
                let (_, (lo, hi)) = f.output(o).expect("output");
                let peak = rows.iter().map(|r| r[n_in + o].abs()).fold(0.0, f64::max);
                f64::from(hi - lo).max(peak).max(1e-300)
            })
            .collect();
        let err = worst(n_in, &scales, &rows, |x| {
            let mut input = [0.0f32; 8];
            for (d, s) in input.iter_mut().zip(x) {
                *d = *s as f32;
            }
            f.eval(&input)[..f.n_outputs()]
                .iter()
                .map(|&y| f64::from(y))
                .collect()
        });
        println!("{stem:48} f32 max err/scale {err:.2e}");
        overall = overall.max(err);
    }
    assert!(overall < 2e-6, "f32 worst {overall:e}");
}

/// MATLAB's documented `evalfis` values for tipper.
#[test]
fn tipper_documentation_values() {
    let Some(dir) = folder() else { return };
    let text = std::fs::read_to_string(dir.join("mamdani__matlab__tipper.fis")).expect("tipper");
    let f: F64Fis = fis::parse(&text).expect("parse");
    for (x, want) in [
        ([2.0, 1.0], 7.0169),
        ([4.0, 5.0], 14.4585),
        ([7.0, 8.0], 20.3414),
    ] {
        let mut input = [0.0; 8];
        input[..2].copy_from_slice(&x);
        let got = f.eval(&input)[0];
        assert!((got - want).abs() < 5e-5, "{x:?}: {got}");
    }
}
