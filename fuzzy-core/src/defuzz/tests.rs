//! The exact centroid's paths against each other: vertex-form moments against per-piece
//! ones, the sum of sets against the sweep, and chained outputs never needing the sweep; and
//! the defensive NaN path from every defuzzifier to the engine's no-fire value.

use super::Aggregate;
use super::Defuzz;
use super::Implied;
use super::centroid::Sparse;
use super::moments::{Frame, Moments, Polyline};
use crate::engine::{NoFire, Status, fallback, settle};
use crate::mf::Mf;
use crate::num::DefaultMath;
use crate::ops::{AggShape, Aggregation, Max, Min, Product, Sum};
use crate::variable::{Term, Variable};

/// A small deterministic generator for the cases (the property tests in `tests/` use
/// proptest; this only needs many varied cases without a dependency).
struct Lcg(u64);
impl Lcg {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The vertex form of [`Moments`] (two products per vertex) against the moments of each
/// piece, summed (2∫μ = h·(y0 + y1), 6∫xμ = h·(x0·(2y0 + y1) + x1·(y0 + 2y1))), on
/// polylines with jumps, repeated points and zero stretches.
#[test]
fn vertex_form_matches_per_piece_moments() {
    let mut r = Lcg(11);
    for _ in 0..20_000 {
        let n = 1 + (r.unit() * 9.0) as usize;
        let mut x = r.unit() * 4.0 - 8.0;
        let mut pts = [(0.0, 0.0); 10];
        for p in pts.iter_mut().take(n) {
            // Steps of 0 (jumps, repeats) a third of the time; heights 0 a third.
            if r.unit() > 0.33 {
                x += r.unit() * 3.0;
            }
            let y = if r.unit() > 0.33 { r.unit() } else { 0.0 };
            *p = (x, y);
        }
        let mut acc = Moments::ZERO;
        let mut line = Polyline::start(pts[0].0, pts[0].1);
        for &(x, y) in &pts[1..n] {
            line.to(&mut acc, x, y);
        }
        line.end(&mut acc);
        let (mut area2, mut moment6) = (0.0, 0.0);
        for w in pts[..n].windows(2) {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            let h = x1 - x0;
            area2 += h * (y0 + y1);
            moment6 += h * (x0 * (2.0 * y0 + y1) + x1 * (y0 + 2.0 * y1));
        }
        assert!((acc.area2 - area2).abs() <= 1e-12, "{pts:?}");
        assert!((acc.moment6 - moment6).abs() <= 1e-11, "{pts:?}");
    }
}

fn shape(r: &mut Lcg) -> Mf<f64> {
    // Vertices spread over and beyond [0, 10]; equal ones make jumps.
    let mut v = [0.0; 4];
    for x in &mut v {
        *x = (r.unit() * 14.0 - 2.0).round() / 2.0;
    }
    v.sort_by(f64::total_cmp);
    match (r.unit() * 5.0) as u32 {
        0 => Mf::triangle(v[0], v[1], v[2]),
        1 => Mf::trapezoid(v[0], v[1], v[2], v[3]),
        2 => Mf::left_shoulder(v[0], v[1]),
        3 => Mf::right_shoulder(v[2], v[3]),
        _ => Mf::rectangle(v[0], v[3].max(v[0] + 0.5)),
    }
}

/// The sum-of-sets path agrees with the sweep wherever it applies, for clipping and
/// scaling, max and sum, negated sets, jumps, and sets reaching beyond the range.
#[test]
fn sparse_path_matches_sweep() {
    let mut r = Lcg(7);
    let (mut sparse_used, mut fallback) = (0, 0);
    for case in 0..20_000 {
        let terms = [
            Term::new("a", shape(&mut r)),
            Term::new("b", shape(&mut r)),
            Term::new("c", shape(&mut r)),
            Term::new("d", shape(&mut r)),
        ];
        let var = Variable::<f64, 4>::with_terms("y", 0.0, 10.0, &terms);
        let k = 1 + (r.unit() * 4.0) as usize;
        let mut sets = heapless::Vec::<Implied<f64>, 4>::new();
        for j in 0..k {
            let set = Implied {
                term: (j + (r.unit() * 2.0) as usize) % 4,
                negated: r.unit() < 0.1,
                w: 0.05 + 0.95 * r.unit(),
            };
            sets.push(set).unwrap();
        }
        let frame = Frame::new(var.lo, var.hi);
        macro_rules! compare {
            ($imp:expr, $agg:expr) => {{
                let aggregate = Aggregate {
                    var: &var,
                    imp: &$imp,
                    agg: &$agg,
                };
                let sweep = aggregate.sweep_centroid(&frame, &sets);
                match aggregate.sparse_centroid(&frame, sets.iter().copied()) {
                    Sparse::Centroid(a) => {
                        sparse_used += 1;
                        match sweep {
                            Some(b) => assert!((a - b).abs() < 1e-9, "case {case}: {a} vs {b}"),
                            None => panic!("case {case}: {a} vs no area"),
                        }
                    }
                    Sparse::NoArea => {
                        sparse_used += 1;
                        assert!(sweep.is_none(), "case {case}: no area vs {sweep:?}");
                    }
                    Sparse::NeedsSweep => fallback += 1,
                }
            }};
        }
        compare!(Min, Max);
        compare!(Product, Max);
        compare!(Min, Sum);
        compare!(Product, Sum);
    }
    // Both paths are exercised.
    assert!(
        sparse_used > 10_000 && fallback > 1_000,
        "{sparse_used} {fallback}"
    );
}

/// Where the configuration finds an output's terms chained, the sum-of-sets path always
/// applies to the sets the engine gathers (distinct terms in order, not negated): the
/// sweep is never needed. Over strong partitions (chained by construction) and arbitrary
/// shapes (sometimes chained).
#[test]
fn chained_outputs_never_need_the_sweep() {
    let mut r = Lcg(11);
    let (mut chained_cases, mut partitions) = (0, 0);
    for case in 0..20_000 {
        let partition = case % 2 == 0;
        let mfs: [Mf<f64>; 4] = if partition {
            let mut q = [0.0; 6];
            for x in &mut q {
                *x = (r.unit() * 28.0 - 4.0).round() / 2.0;
            }
            q.sort_by(f64::total_cmp);
            core::array::from_fn(|i| match (i, (r.unit() * 3.0) as u32) {
                (0, 0) => Mf::left_shoulder(q[1], q[2]),
                (3, 0) => Mf::right_shoulder(q[3], q[4]),
                (_, 1) => Mf::trapezoid(q[i], q[i + 1], q[i + 1], q[i + 2]),
                _ => Mf::triangle(q[i], q[i + 1], q[i + 2]),
            })
        } else {
            core::array::from_fn(|_| shape(&mut r))
        };
        let is_chained = crate::config::chained(&mfs, 0.0, 10.0);
        if partition {
            assert!(is_chained, "case {case}: a partition is chained: {mfs:?}");
            partitions += 1;
        }
        if !is_chained {
            continue;
        }
        chained_cases += 1;
        let terms = mfs.map(|mf| Term::new("t", mf));
        let var = Variable::<f64, 4>::with_terms("y", 0.0, 10.0, &terms);
        let mut sets = [Implied {
            term: 0,
            negated: false,
            w: 0.0,
        }; 4];
        let mut k = 0;
        for term in 0..4 {
            if r.unit() < 0.6 {
                sets[k] = Implied {
                    term,
                    negated: false,
                    w: 0.05 + 0.95 * r.unit(),
                };
                k += 1;
            }
        }
        let frame = Frame::new(var.lo, var.hi);
        for (imp, sparse) in [
            (
                "min",
                Aggregate {
                    var: &var,
                    imp: &Min,
                    agg: &Max,
                }
                .sparse_centroid(&frame, sets.iter().take(k).copied()),
            ),
            (
                "product",
                Aggregate {
                    var: &var,
                    imp: &Product,
                    agg: &Max,
                }
                .sparse_centroid(&frame, sets.iter().take(k).copied()),
            ),
        ] {
            assert!(
                !matches!(sparse, Sparse::NeedsSweep),
                "case {case} ({imp}): {mfs:?} {sets:?}"
            );
        }
    }
    assert!(
        chained_cases > partitions + 100,
        "{chained_cases} {partitions}"
    );
}

/// The defensive NaN path, by construction (no configuration is known to make the engine's
/// arithmetic give a NaN here): a NaN centroid stays NaN through the range limit and reaches
/// the engine's last step (`settle`) as not finite, which gives the output's no-fire value
/// with `Status::NonFinite`, not the range end `lo` (for the paper's wheels, −2.5 rad/s,
/// a reverse command).
#[test]
fn a_nan_centroid_gives_the_no_fire_value() {
    let (lo, hi) = (-2.5, 10.0);
    let frame = Frame::new(lo, hi);
    let stop = || fallback(NoFire::Value(0.0), lo, hi, None);
    // Moments with an area and a NaN moment: the exact centroid's last step (both paths).
    let nan = Moments {
        area2: 1.0,
        moment6: f64::NAN,
    };
    let c = nan.centroid_in(&frame, lo, hi);
    assert!(c.is_some_and(f64::is_nan), "{c:?}");
    assert_eq!(settle(c, || true, stop), (0.0, Status::NonFinite));
    // Under the midpoint policy, the midpoint.
    let mid = || fallback(NoFire::Midpoint, lo, hi, None);
    assert_eq!(settle(c, || true, mid), (3.75, Status::NonFinite));
    // A NaN area is no area: no value, and since a rule fired, still `NonFinite`.
    let no_area = Moments {
        area2: f64::NAN,
        moment6: 1.0,
    };
    let c = no_area.centroid_in(&frame, lo, hi);
    assert_eq!(c, None);
    assert_eq!(settle(c, || true, stop), (0.0, Status::NonFinite));
    // Finite values are limited to the range as before; nothing fired: `NoRuleFired`.
    let far = Moments {
        area2: 1.0,
        moment6: -1e6,
    };
    assert_eq!(far.centroid_in(&frame, lo, hi), Some(lo));
    assert_eq!(settle(None, || false, stop), (0.0, Status::NoRuleFired));
}

/// Every defuzzifier, given a set with a NaN strength (which the engine never passes: it
/// keeps only strengths above 0), gives NaN or no value, never a range end or a number; the
/// engine's last step then gives the no-fire value with `Status::NonFinite`.
#[test]
fn a_nan_strength_never_gives_a_number() {
    let terms = [
        Term::new("s", Mf::triangle(-2.5, 0.0, 2.5)),
        Term::new("m", Mf::triangle(2.5, 5.0, 7.5)),
        Term::new("f", Mf::triangle(6.0, 10.0, 10.0)),
    ];
    let var = Variable::<f64, 3>::with_terms("wheel", -2.5, 10.0, &terms);
    let mut sets = heapless::Vec::<Implied<f64>, 3>::new();
    for (term, w) in [(0, f64::NAN), (1, 0.5), (2, f64::NAN)] {
        sets.push(Implied {
            term,
            negated: false,
            w,
        })
        .unwrap();
    }
    let methods = [
        Defuzz::ExactCentroid,
        Defuzz::MATLAB,
        Defuzz::Bisector { points: 101 },
        Defuzz::MeanOfMaximum { points: 101 },
        Defuzz::SmallestOfMaximum { points: 101 },
        Defuzz::LargestOfMaximum { points: 101 },
    ];
    let mut checked = 0;
    for method in methods {
        macro_rules! check {
            ($imp:expr, $agg:expr) => {{
                let aggregate = Aggregate {
                    var: &var,
                    imp: &$imp,
                    agg: &$agg,
                };
                let raw = match method {
                    Defuzz::ExactCentroid => aggregate.exact_centroid(&sets),
                    m => aggregate.sampled::<DefaultMath, 3>(m, &sets),
                };
                let stop = || fallback(NoFire::Value(0.0), -2.5, 10.0, None);
                // Max aggregation ignores a NaN member (`max` keeps the other operand): a
                // number from the sound set is then right.
                let nan_seen = !matches!(Aggregation::<f64>::shape(&$agg), AggShape::Envelope);
                if nan_seen {
                    assert!(raw.is_none_or(f64::is_nan), "{method:?}: {raw:?}");
                    assert_eq!(settle(raw, || true, stop), (0.0, Status::NonFinite));
                    checked += 1;
                } else if let Some(v) = raw {
                    assert!((-2.5..=10.0).contains(&v), "{method:?}: {v}");
                }
            }};
        }
        check!(Min, Sum);
        check!(Product, Sum);
        check!(Min, Max);
        check!(Product, Max);
    }
    assert_eq!(checked, 2 * methods.len());
}
