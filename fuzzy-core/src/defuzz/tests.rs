//! The exact centroid's paths against each other: vertex-form moments against per-piece
//! ones, the sum of sets against the sweep, and chained outputs never needing the sweep; and
//! the defensive NaN path from every defuzzifier to the engine's no-fire value.

extern crate std;

use std::format;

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
        *x = (r.unit() * 28.0 - 4.0).round() / 2.0;
    }
    v.sort_by(f64::total_cmp);
    // Binary and Discrete only with feature `discrete`.
    let kinds = if crate::mf::points_fit(1) { 7.0 } else { 5.0 };
    match (r.unit() * kinds) as u32 {
        0 => Mf::triangle(v[0], v[1], v[2]),
        1 => Mf::trapezoid(v[0], v[1], v[2], v[3]),
        2 => Mf::left_shoulder(v[0], v[1]),
        3 => Mf::right_shoulder(v[2], v[3]),
        4 => Mf::rectangle(v[0], v[3].max(v[0] + 0.5)),
        5 => Mf::binary(
            v[1],
            if r.unit() < 0.5 {
                v[1] - 1.0
            } else {
                v[1] + 1.0
            },
        ),
        _ => {
            // fuzzylite's Discrete: up to 8 points in order (repeated x: jumps), degrees
            // often 0 or 1, non-zero at the ends sometimes.
            let n = 1 + (r.unit() * crate::DISCRETE_POINTS as f64) as usize;
            let mut xy = [0.0; 16];
            let mut x = (r.unit() * 16.0 - 4.0).round() / 2.0;
            for i in 0..n {
                x += (r.unit() * 6.0).round() / 2.0;
                let y = match (r.unit() * 4.0) as u32 {
                    0 => 0.0,
                    1 => 1.0,
                    _ => (r.unit() * 8.0).round() / 8.0,
                };
                (xy[2 * i], xy[2 * i + 1]) = (x, y);
            }
            Mf::try_discrete(&xy[..2 * n]).unwrap()
        }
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

/// The closed form for edge-to-edge trapezoids against the general sweep, for min and
/// product implication, over random partitions of triangles, trapezoids, shoulders and
/// rectangles (every one of which `config::trapezoids` must accept), some of them cut short
/// so that neighbours touch or leave gaps, and random shapes (which it sometimes accepts).
#[test]
fn trapezoid_closed_form_is_the_sweep() {
    use crate::ops::{Implication, ImpliedTrapezoid};
    let mut r = Lcg(23);
    let (mut accepted, mut overlaps, mut apexes) = (0, 0, 0);
    for case in 0..20_000 {
        let partition = case % 4 != 3;
        let mfs: [Mf<f64>; 4] = if partition {
            let mut q = [0.0; 6];
            for x in &mut q {
                *x = (r.unit() * 20.0).round() / 2.0;
            }
            q.sort_by(f64::total_cmp);
            // Shoulders at the range's ends; now and then a set that ends early or starts late.
            let mut early = |x: f64, y: f64| {
                if r.unit() < 0.2 {
                    x + (y - x) * r.unit()
                } else {
                    y
                }
            };
            core::array::from_fn(|i| {
                let (lo, mid, hi) = (q[i], q[i + 1], q[i + 2]);
                match (i, case % 5) {
                    (0, 0) => Mf::left_shoulder(mid, early(mid, hi)),
                    (3, 0) => Mf::right_shoulder(early(mid, lo), mid),
                    // MATLAB's end triangles: the peak at a range end, a foot beyond it.
                    (0, 3) => Mf::triangle(-hi, 0.0, hi),
                    (3, 3) => Mf::triangle(lo, 10.0, 20.0 - lo),
                    (_, 1) => Mf::trapezoid(lo, mid, mid, early(mid, hi)),
                    (_, 2) => Mf::rectangle(mid, mid + (hi - mid) * 0.5),
                    _ => Mf::triangle(early(mid, lo), mid, early(mid, hi)),
                }
            })
        } else {
            core::array::from_fn(|_| shape(&mut r))
        };
        if !crate::config::trapezoids(&mfs, 0.0, 10.0) {
            // Rectangles of a partition overlap nothing but may have no width.
            let degenerate = mfs.iter().any(|mf| match *mf {
                Mf::Rectangle { a, b } => a >= b,
                Mf::Triangle { a, c, .. } => a >= c,
                Mf::Trapezoid { a, d, .. } => a >= d,
                Mf::LeftShoulder { c, .. } => c <= 0.0,
                Mf::RightShoulder { a, .. } => a >= 10.0,
                _ => false,
            });
            assert!(!partition || degenerate, "case {case}: {mfs:?}");
            continue;
        }
        accepted += 1;
        let terms = mfs.map(|mf| Term::new("t", mf));
        let var = Variable::<f64, 4>::with_terms("y", 0.0, 10.0, &terms);
        let mut is = [0.0; 4];
        let mut sets = heapless::Vec::<Implied<f64>, 4>::new();
        for (term, w) in is.iter_mut().enumerate() {
            if r.unit() < 0.7 {
                *w = if r.unit() < 0.2 {
                    1.0
                } else {
                    0.02 + 0.98 * r.unit()
                };
                let _ = sets.push(Implied {
                    term,
                    negated: false,
                    w: *w,
                });
            }
        }
        for pair in mfs.windows(2) {
            let (p, t) = (
                crate::config::trapezoid(&pair[0], 0.0, 10.0).unwrap(),
                crate::config::trapezoid(&pair[1], 0.0, 10.0).unwrap(),
            );
            overlaps += usize::from(p[3] > t[0]);
        }
        let frame = Frame::new(var.lo, var.hi);
        macro_rules! compare {
            ($imp:expr) => {{
                let aggregate = Aggregate {
                    var: &var,
                    imp: &$imp,
                    agg: &Max,
                };
                let shape = Implication::<f64>::trapezoid(&$imp).unwrap();
                let closed = aggregate.trapezoid_centroid(shape, &is);
                let sweep = aggregate.sweep_centroid(&frame, &sets);
                match (closed, sweep) {
                    (Some(a), Some(b)) => assert!(
                        (a - b).abs() < 1e-9,
                        "case {case} ({shape:?}): {a} vs {b}: {mfs:?} {is:?}"
                    ),
                    (None, None) => {}
                    other => panic!("case {case} ({shape:?}): {other:?}: {mfs:?} {is:?}"),
                }
                shape
            }};
        }
        assert_eq!(compare!(Min), ImpliedTrapezoid::Clipped);
        assert_eq!(compare!(Product), ImpliedTrapezoid::Scaled);
        // How often the clipped overlap is the whole triangle of the two edges.
        for (t, pair) in mfs.windows(2).enumerate() {
            let (p, n) = (
                crate::config::trapezoid(&pair[0], 0.0, 10.0).unwrap(),
                crate::config::trapezoid(&pair[1], 0.0, 10.0).unwrap(),
            );
            let (span, fall, rise) = (p[3] - n[0], p[3] - p[2], n[1] - n[0]);
            if span > 0.0 && is[t].min(is[t + 1]) * (fall + rise) >= span {
                apexes += 1;
            }
        }
    }
    // Every path is taken often.
    assert!(
        accepted > 12_000 && overlaps > 10_000 && apexes > 1_000,
        "{accepted} {overlaps} {apexes}"
    );
}

/// Shapes `config::trapezoids` refuses: cut by a range end, overlapping more than edge to
/// edge, out of order, smooth.
#[test]
fn trapezoids_refused() {
    use crate::config::trapezoid;
    // On [0, 10] unless said.
    let tz = |mfs: &[Mf<f64>]| crate::config::trapezoids(mfs, 0.0, 10.0);
    let ok = [
        Mf::left_shoulder(2.0, 4.0),
        Mf::triangle(3.0, 5.0, 7.0),
        Mf::right_shoulder(6.0, 8.0),
    ];
    assert!(tz(&ok));
    // The shoulder's fall starts before the range does; the triangle ends past it.
    assert!(!crate::config::trapezoids(&ok, 3.0, 10.0));
    assert!(!tz(&[Mf::triangle(3.0, 5.0, 11.0)]));
    // The next set rises before this one's top ends; or is not at 1 when this one reaches 0.
    let (p, q) = (Mf::triangle(4.0, 6.0, 8.0), Mf::triangle(0.0, 2.0, 6.0));
    assert!(!tz(&[Mf::triangle(0.0, 5.0, 7.0), p]));
    assert!(!tz(&[Mf::triangle(0.0, 2.0, 7.0), p]));
    assert!(tz(&[q, p]));
    // MATLAB's end triangles (the peak at the end) are cut on their top; an edge cut is not.
    let ends = [Mf::triangle(-5.0, 0.0, 5.0), Mf::triangle(5.0, 10.0, 15.0)];
    assert!(tz(&ends));
    assert_eq!(trapezoid(&ends[0], 0.0, 10.0), Some([0.0, 0.0, 0.0, 5.0]));
    for cut in [
        Mf::triangle(-2.0, 2.0, 5.0),
        Mf::triangle(5.0, 12.0, 14.0),
        Mf::trapezoid(-3.0, -2.0, -1.0, 4.0),
        Mf::right_shoulder(5.0, 12.0),
        Mf::trapezoid(5.0, 8.0, 9.0, 12.0),
    ] {
        assert!(!tz(&[cut]), "{cut:?}");
    }
    assert!(tz(&[Mf::trapezoid(5.0, 8.0, 10.0, 12.0)]));
    // Out of order; a smooth shape; a set of no width.
    assert!(!tz(&[p, q]));
    assert!(!tz(&[Mf::gauss(1.0, 5.0)]));
    assert!(!tz(&[Mf::triangle(5.0, 5.0, 5.0)]));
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

/// The sampled defuzzifiers as they were written before they sampled in runs (one sample at
/// a time, each set skipped outside its support), for `sampled_in_runs_matches_sample_by_sample`.
fn sampled_one_by_one<T, I, G, const NT: usize>(
    var: &Variable<T, NT>,
    imp: I,
    agg: G,
    method: Defuzz,
    sets: &[Implied<T>],
) -> Option<T>
where
    T: crate::num::Real,
    I: crate::ops::Implication<T>,
    G: Aggregation<T>,
    DefaultMath: crate::num::Math<T>,
{
    let points = u32::from(method.points().unwrap_or(2).max(2));
    let (lo, hi) = (var.lo, var.hi);
    let step = (hi - lo) / T::from_u32(points - 1);
    let mut live = std::vec::Vec::new();
    for set in sets {
        let Some(term) = var.terms.get(set.term) else {
            continue;
        };
        let (mut s0, mut s1) = (lo, hi);
        if let Some(pl) = term.mf.piecewise_linear() {
            if !set.negated && pl.ys[0] <= T::ZERO && pl.ys[pl.n - 1] <= T::ZERO {
                (s0, s1) = (pl.xs[0], pl.xs[pl.n - 1]);
            }
        }
        live.push((term.mf, set.w, set.negated, s0, s1));
    }
    let mu = |i: u32| {
        let x = T::grid_point(lo, hi, step, i, points - 1);
        let mut y = T::ZERO;
        for &(mf, w, negated, s0, s1) in &live {
            if x < s0 || x > s1 {
                continue;
            }
            let m = mf.eval::<DefaultMath>(x);
            let m = if negated { T::ONE - m } else { m };
            y = agg.aggregate(y, imp.imply(w, m));
        }
        (x, y)
    };
    match method {
        Defuzz::ExactCentroid | Defuzz::Centroid { .. } => {
            let frame = Frame::new(lo, hi);
            let (mut total, mut sum) = (T::ZERO, T::ZERO);
            for i in 0..points {
                let (x, y) = mu(i);
                total = total + y;
                sum = sum + y * frame.to(x);
            }
            (total > T::ZERO).then(|| frame.back(sum / total).clamp_to(lo, hi))
        }
        Defuzz::Bisector { .. } => {
            let mut total = T::ZERO;
            for i in 0..points {
                total = total + mu(i).1;
            }
            if total <= T::ZERO || total.is_nan() {
                return None;
            }
            let half = total.half();
            let mut run = T::ZERO;
            for i in 0..points {
                let (x, y) = mu(i);
                run = run + y;
                if run >= half {
                    return Some(x.clamp_to(lo, hi));
                }
            }
            Some(hi)
        }
        _ => {
            let mut best = T::ZERO;
            for i in 0..points {
                let y = mu(i).1;
                if y.is_nan() {
                    return None;
                }
                best = best.max(y);
            }
            if best <= T::ZERO {
                return None;
            }
            let (mut sum_i, mut count) = (0u32, 0u32);
            let mut chosen: Option<T> = None;
            for i in 0..points {
                let (x, y) = mu(i);
                if y < best {
                    continue;
                }
                sum_i += i;
                count += 1;
                let better = match (method, chosen) {
                    (_, None) => true,
                    (Defuzz::SmallestOfMaximum { .. }, Some(c)) => x.abs() < c.abs(),
                    (_, Some(c)) => x.abs() > c.abs(),
                };
                if better {
                    chosen = Some(x);
                }
            }
            let at = match method {
                Defuzz::MeanOfMaximum { .. } => {
                    Some(lo + step * (T::from_u32(sum_i) / T::from_u32(count.max(1))))
                }
                _ => chosen,
            };
            at.map(|x| x.clamp_to(lo, hi))
        }
    }
}

/// Sampling in runs gives the same numbers, bit for bit, as sampling one point at a time:
/// every implication × aggregation (the run-time enums, whose dispatch the runs hoist),
/// every sampled method, point counts on both sides of a run's length, negated sets, shapes
/// reaching beyond the range, in `f64`, `f32` and (with `fixed`) `Q16`.
/// Every sampled method stays inside the output range at every sample count, also where the
/// top sample `lo + step · (n − 1)` rounds past `hi` (the fuzzer found the bisector at
/// 10.000001 on [0, 10] with 313 points in f32): a set that starts at `hi` has mass only at
/// such a sample (or none: no value).
#[test]
fn sampled_results_stay_in_the_range() {
    let terms = [Term::new("past", Mf::<f32>::triangle(10.0, 15.0, 20.0))];
    let var = Variable::<f32, 1>::with_terms("z", 0.0, 10.0, &terms);
    let mut sets = heapless::Vec::<Implied<f32>, 1>::new();
    let _ = sets.push(Implied {
        term: 0,
        negated: false,
        w: 1.0,
    });
    let aggregate = Aggregate {
        var: &var,
        imp: &Min,
        agg: &Max,
    };
    for points in 2..=1000u16 {
        for method in [
            Defuzz::Centroid { points },
            Defuzz::Bisector { points },
            Defuzz::MeanOfMaximum { points },
            Defuzz::SmallestOfMaximum { points },
            Defuzz::LargestOfMaximum { points },
        ] {
            let y = aggregate.sampled::<DefaultMath, 1>(method, &sets);
            assert!(
                y.is_none_or(|y| (0.0..=10.0).contains(&y)),
                "{method:?}: {y:?}"
            );
        }
    }
}

#[test]
fn sampled_in_runs_matches_sample_by_sample() {
    use crate::ops::{AggMethod, ImpMethod};
    fn check<T: crate::num::Real + core::fmt::Debug>(r: &mut Lcg)
    where
        DefaultMath: crate::num::Math<T>,
    {
        let convert = T::from_f64;
        let imps = [
            ImpMethod::Min,
            ImpMethod::Product,
            ImpMethod::EinsteinProduct,
            ImpMethod::HamacherProduct,
            ImpMethod::BoundedDifference,
            ImpMethod::DrasticProduct,
            ImpMethod::NilpotentMinimum,
        ];
        let aggs = [
            AggMethod::Max,
            AggMethod::Sum,
            AggMethod::ProbOr,
            AggMethod::BoundedSum,
            AggMethod::EinsteinSum,
            AggMethod::HamacherSum,
            AggMethod::DrasticSum,
            AggMethod::NilpotentMaximum,
            AggMethod::NormalizedSum,
        ];
        let mut compared = 0;
        for case in 0..40 {
            let terms: [Term<T>; 4] = core::array::from_fn(|_| {
                // Vertices over and beyond [0, 10]; equal ones make jumps.
                let mut v = [0.0; 4];
                for x in &mut v {
                    *x = (r.unit() * 28.0 - 4.0).round() / 2.0;
                }
                v.sort_by(f64::total_cmp);
                let c = |k: usize| convert(v[k]);
                let mf = match (r.unit() * 5.0) as u32 {
                    0 => Mf::triangle(c(0), c(1), c(2)),
                    1 => Mf::trapezoid(c(0), c(1), c(2), c(3)),
                    2 => Mf::left_shoulder(c(0), c(1)),
                    3 => Mf::right_shoulder(c(2), c(3)),
                    _ => Mf::rectangle(c(0), convert(v[3].max(v[0] + 0.5))),
                };
                Term::new("t", mf)
            });
            let var = Variable::<T, 4>::with_terms("z", convert(0.0), convert(10.0), &terms);
            let n_sets = 1 + case % 4;
            let mut sets = heapless::Vec::<Implied<T>, 4>::new();
            for k in 0..n_sets {
                let _ = sets.push(Implied {
                    term: (k + case) % 4,
                    negated: r.unit() < 0.2,
                    w: convert(0.05 + 0.95 * r.unit()),
                });
            }
            let points = [2u16, 3, 15, 16, 17, 33, 101, 257][case % 8];
            let methods = [
                Defuzz::Centroid { points },
                Defuzz::Bisector { points },
                Defuzz::MeanOfMaximum { points },
                Defuzz::SmallestOfMaximum { points },
                Defuzz::LargestOfMaximum { points },
            ];
            for imp in imps {
                for agg in aggs {
                    let aggregate = Aggregate {
                        var: &var,
                        imp: &imp,
                        agg: &agg,
                    };
                    for method in methods {
                        let got = aggregate.sampled::<DefaultMath, 4>(method, &sets);
                        let want = sampled_one_by_one(&var, imp, agg, method, &sets);
                        assert_eq!(
                            format!("{got:?}"),
                            format!("{want:?}"),
                            "{imp:?} {agg:?} {method:?} case {case}"
                        );
                        compared += 1;
                    }
                }
            }
        }
        assert_eq!(compared, 40 * 7 * 9 * 5);
    }
    let mut r = Lcg(29);
    check::<f64>(&mut r);
    check::<f32>(&mut r);
    #[cfg(feature = "fixed")]
    check::<crate::Q16>(&mut r);
}

/// MATLAB's `som` and `lom` take the lowest sample where several have the same |x| (`min`
/// and `max` return the first index): on [−1.5, 1.5] with 4 points (−1.5, −0.5, 0.5, 1.5, all
/// exact), a set that is 1 on the middle two gives −0.5 for both, and one that is 1 on all
/// four gives −0.5 (som), −1.5 (lom) and the middle 0 (mom).
#[test]
fn maxima_ties_take_the_lowest_sample() {
    for (mf, som, lom, mom) in [
        (Mf::rectangle(-1.0, 1.0), -0.5, -0.5, 0.0),
        (Mf::rectangle(-2.0, 2.0), -0.5, -1.5, 0.0),
    ] {
        let var = Variable::<f64, 1>::with_terms("z", -1.5, 1.5, &[Term::new("t", mf)]);
        let mut sets = heapless::Vec::<Implied<f64>, 1>::new();
        let _ = sets.push(Implied {
            term: 0,
            negated: false,
            w: 1.0,
        });
        let aggregate = Aggregate {
            var: &var,
            imp: &Min,
            agg: &Max,
        };
        let points = 4;
        let at = |method| aggregate.sampled::<DefaultMath, 1>(method, &sets);
        assert_eq!(
            at(Defuzz::SmallestOfMaximum { points }),
            Some(som),
            "{mf:?}"
        );
        assert_eq!(at(Defuzz::LargestOfMaximum { points }), Some(lom), "{mf:?}");
        assert_eq!(at(Defuzz::MeanOfMaximum { points }), Some(mom), "{mf:?}");
    }
}

/// The centroid of the polyline through `pts` (per piece: 2∫μ = h·(y0 + y1),
/// 6∫xμ = h·(x0·(2y0 + y1) + x1·(y0 + 2y1))).
fn polyline_centroid(pts: &[(f64, f64)]) -> f64 {
    let (mut area2, mut moment6) = (0.0, 0.0);
    for w in pts.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let h = x1 - x0;
        area2 += h * (y0 + y1);
        moment6 += h * (x0 * (2.0 * y0 + y1) + x1 * (y0 + 2.0 * y1));
    }
    moment6 / (3.0 * area2)
}

/// The sweep's walk along the upper envelope of max aggregation where lines cross the top
/// one together or one after the other, on [0, 4] under product implication. On [2, 3] a
/// plateau scaled to 0.5 (first set) is crossed by the ramps of `right_shoulder(2, 3)` (0 to
/// 1) and of the third set:
/// - `right_shoulder(1.5, 3.5)` (0.25 to 0.75) crosses it where the first does, at 2.5; the
///   envelope goes on along the steeper, to 1 at 3;
/// - `right_shoulder(0.25, 4.25)` (0.4375 to 0.6875) crosses it first, at 2.25, though
///   less steep; the steeper one crosses that at 2 + 7/12.
#[test]
fn sweep_follows_the_envelope_where_lines_cross_together_or_in_turn() {
    let plateau = Term::new("plateau", Mf::trapezoid(-1.0, 0.0, 4.0, 5.0));
    let steep = Term::new("steep", Mf::right_shoulder(2.0, 3.0));
    let cases = [
        (
            Mf::right_shoulder(1.5, 3.5),
            [(0.0, 0.5), (2.5, 0.5), (3.0, 1.0), (4.0, 1.0)].as_slice(),
        ),
        (
            Mf::right_shoulder(0.25, 4.25),
            [
                (0.0, 0.5),
                (2.25, 0.5),
                (2.0 + 7.0 / 12.0, 7.0 / 12.0),
                (3.0, 1.0),
                (4.0, 1.0),
            ]
            .as_slice(),
        ),
    ];
    for (third, envelope) in cases {
        let terms = [plateau, steep, Term::new("third", third)];
        let var = Variable::<f64, 3>::with_terms("y", 0.0, 4.0, &terms);
        let aggregate = Aggregate {
            var: &var,
            imp: &Product,
            agg: &Max,
        };
        let want = polyline_centroid(envelope);
        // Both orders of the two ramps among the sets.
        for order in [[0, 1, 2], [0, 2, 1]] {
            let mut sets = heapless::Vec::<Implied<f64>, 3>::new();
            for term in order {
                let w = if term == 0 { 0.5 } else { 1.0 };
                let _ = sets.push(Implied {
                    term,
                    negated: false,
                    w,
                });
            }
            let got = aggregate.sweep_centroid(&Frame::new(0.0, 4.0), &sets);
            assert!(
                got.is_some_and(|c| (c - want).abs() < 1e-12),
                "{third:?} {order:?}: {got:?}, want {want}"
            );
        }
    }
}
