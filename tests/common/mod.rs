//! Helpers shared by the integration tests.
#![allow(dead_code, reason = "each test binary uses its own subset")]

use std::path::PathBuf;

/// `../shared/<rel>` beside the checkout, or `None` (with a message saying the test skips).
pub fn shared(rel: &str) -> Option<PathBuf> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared")
        .join(rel);
    if path.exists() {
        Some(path)
    } else {
        eprintln!(
            "SKIPPED: {} is absent (the shared conformance data lives beside the checkout)",
            path.display()
        );
        None
    }
}

/// The rows `angle, distance, right, left` of `conformance/exact/reference_grid.csv`.
pub fn reference_grid() -> Option<Vec<[f64; 4]>> {
    let path = shared("conformance/exact/reference_grid.csv")?;
    let text = std::fs::read_to_string(&path).expect("readable reference grid");
    let rows = text
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .map(|s| s.trim().parse().expect("a number"))
                .collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect::<Vec<_>>();
    assert_eq!(rows.len(), 41 * 51, "the grid has 41 × 51 points");
    Some(rows)
}
