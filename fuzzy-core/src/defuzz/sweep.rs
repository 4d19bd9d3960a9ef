//! The exact centroid by a sweep over every vertex of every set: any aggregation, any number
//! of overlapping sets.

use heapless::Vec;

use super::moments::{Frame, Moments};
use super::polyline::Segment;
use super::{Aggregate, Implied};
use crate::mf::{Pl, SHAPE_VERTICES};
use crate::num::Real;
use crate::ops::{AggShape, Aggregation, Implication};

/// 8-point Gauss–Legendre nodes and weights on [0, 1]: exact for polynomials of degree ≤ 15.
const GAUSS_LEGENDRE_8: [(f64, f64); 8] = {
    const X: [f64; 4] = [
        0.1834346424956498,
        0.525532409916329,
        0.7966664774136268,
        0.9602898564975363,
    ];
    const W: [f64; 4] = [
        0.362683783378362,
        0.3137066458778874,
        0.22238103445337445,
        0.10122853629037618,
    ];
    let mut out = [(0.0, 0.0); 8];
    let mut i = 0;
    while i < 4 {
        out[3 - i] = ((1.0 - X[i]) * 0.5, W[i] * 0.5);
        out[4 + i] = ((1.0 + X[i]) * 0.5, W[i] * 0.5);
        i += 1;
    }
    out
};

/// Per-output working memory of the exact centroid: at most `K` sets are live at once.
struct Scratch<T, const K: usize> {
    mu0: [T; K],
    mu1: [T; K],
    w: [T; K],
    kinks: [T; K],
    ga: [T; K],
    gb: [T; K],
}

/// One set as the sweep walks it: its polyline (in the frame), the vertex it is before, the
/// segment it is on and its strength.
#[derive(Clone, Copy)]
struct Walk<T> {
    pl: Pl<T>,
    cursor: usize,
    seg: Segment<T>,
    w: T,
}

impl<T: Real, I: Implication<T>, G: Aggregation<T>, const NT: usize> Aggregate<'_, T, I, G, NT> {
    /// The exact centroid by a sweep over every vertex of every set: any aggregation, any number
    /// of overlapping sets.
    pub(super) fn sweep_centroid<const K: usize>(
        &self,
        frame: &Frame<T>,
        sets: &Vec<Implied<T>, K>,
    ) -> Option<T> {
        let Self { var, imp, agg } = *self;
        let (lo, hi) = (frame.to(var.lo), frame.to(var.hi));
        let zero = T::ZERO;
        let empty = Pl {
            xs: [zero; SHAPE_VERTICES],
            ys: [zero; SHAPE_VERTICES],
            n: 1,
        };
        let mut walks = Vec::<Walk<T>, K>::new();
        for set in sets {
            let pl = var
                .terms
                .get(set.term)
                .and_then(|t| t.mf.piecewise_linear())
                .unwrap_or(empty);
            let mut pl = if set.negated { pl.complement() } else { pl };
            for x in &mut pl.xs {
                *x = frame.to(*x);
            }
            let cursor = pl.after(lo);
            let walk = Walk {
                pl,
                cursor,
                seg: pl.segment(cursor),
                w: set.w,
            };
            // As many as `sets`: never full.
            if walks.push(walk).is_err() {
                break;
            }
        }

        let mut acc = Moments::ZERO;
        let mut s = Scratch {
            mu0: [zero; K],
            mu1: [zero; K],
            w: [zero; K],
            kinks: [zero; K],
            ga: [zero; K],
            gb: [zero; K],
        };
        let mut p = lo;
        loop {
            // The next vertex of any set (or the range end) closes the interval [p, q].
            let mut q = hi;
            for walk in &walks {
                if let Some(x) = walk.pl.vertex(walk.cursor) {
                    q = q.min(x);
                }
            }
            if q > p {
                // Only sets that are non-zero somewhere here matter: 0 is neutral for max, sum
                // and probor.
                let mut n = 0;
                for walk in &walks {
                    let (a, b) = (walk.seg.at(p), walk.seg.at(q));
                    // n ≤ the sets' number ≤ K always; `n < K` only lets the compiler see it.
                    if (a > zero || b > zero) && n < K {
                        (s.mu0[n], s.mu1[n], s.w[n]) = (a, b, walk.w);
                        n += 1;
                    }
                }
                if n > 0 {
                    interval(p, q, n, &mut s, imp, agg, &mut acc);
                }
            }
            if q >= hi {
                break;
            }
            p = q;
            for walk in &mut walks {
                let c = walk.pl.after_from(walk.cursor, p);
                if c != walk.cursor {
                    (walk.cursor, walk.seg) = (c, walk.pl.segment(c));
                }
            }
        }
        acc.centroid_in(frame, var.lo, var.hi)
    }
}

/// Adds ∫ over [p, q], on which live set `j < n` runs linearly from `s.mu0[j]` to `s.mu1[j]`.
#[inline]
fn interval<T: Real, I: Implication<T>, G: Aggregation<T>, const K: usize>(
    p: T,
    q: T,
    n: usize,
    s: &mut Scratch<T, K>,
    imp: &I,
    agg: &G,
    acc: &mut Moments<T>,
) {
    let zero = T::ZERO;
    // n ≤ K and n_kinks ≤ n always; the bounds below only let the compiler see it (the control
    // step links without a panic handler: examples/firmware).
    let n = n.min(K);
    // Implication kinks (clip points), sorted, split the interval into linear pieces.
    let mut n_kinks = 0;
    for j in 0..n {
        if let Some((t, _)) = imp.kink(s.w[j], s.mu0[j], s.mu1[j]) {
            if let Some(kinks) = s.kinks.get_mut(..=n_kinks) {
                // Append t, then move it down past every larger kink.
                kinks[n_kinks] = t;
                for i in (1..kinks.len()).rev() {
                    if kinks[i - 1] > kinks[i] {
                        kinks.swap(i - 1, i);
                    } else {
                        break;
                    }
                }
                n_kinks += 1;
            }
        }
    }
    let h = q - p;
    let mut ta = zero;
    for i in 0..=n_kinks {
        let kink = s.kinks.get(i).copied().filter(|_| i < n_kinks);
        let tb = kink.unwrap_or(T::ONE);
        if tb > ta {
            let xa = p + h * ta;
            let xb = if kink.is_some() { p + h * tb } else { q };
            for j in 0..n {
                let d = s.mu1[j] - s.mu0[j];
                s.ga[j] = imp.imply(s.w[j], s.mu0[j] + d * ta);
                s.gb[j] = imp.imply(s.w[j], s.mu0[j] + d * tb);
            }
            piece(xa, xb, &s.ga, &s.gb, n, agg, acc);
        }
        ta = tb;
    }
}

/// Adds ∫ over [xa, xb], on which every live set runs linearly from `ga[n]` to `gb[n]`.
#[inline]
fn piece<T: Real, G: Aggregation<T>, const K: usize>(
    xa: T,
    xb: T,
    ga: &[T; K],
    gb: &[T; K],
    n: usize,
    agg: &G,
    acc: &mut Moments<T>,
) {
    let zero = T::ZERO;
    let n = n.min(K);
    if n == 1 {
        // One live set: every aggregation is the identity on it.
        acc.linear(xa, xb, ga[0], gb[0]);
        return;
    }
    match agg.shape() {
        AggShape::Linear => {
            let (mut ya, mut yb) = (zero, zero);
            for i in 0..n {
                ya = agg.aggregate(ya, ga[i]);
                yb = agg.aggregate(yb, gb[i]);
            }
            acc.linear(xa, xb, ya, yb);
        }
        AggShape::Envelope => {
            // Walk the upper envelope of n lines: start on the top line (ties: the steeper),
            // switch at each crossing by a steeper line.
            // `top` and `next` are always < n; `at` reads them without a bounds check that
            // could panic.
            let slope = |i: usize| at(gb, i) - at(ga, i);
            let mut top = 0;
            for i in 1..n {
                if ga[i] > at(ga, top) || (ga[i] >= at(ga, top) && slope(i) > slope(top)) {
                    top = i;
                }
            }
            let mut s = zero;
            loop {
                let mut next = None;
                let mut t_next = T::ONE;
                for i in 0..n {
                    let m = slope(i) - slope(top);
                    if i == top || m <= zero {
                        continue;
                    }
                    let t = (at(ga, top) - ga[i]) / m;
                    let steeper = next.is_none_or(|b| slope(i) > slope(b));
                    if t > s && (t < t_next || (t <= t_next && steeper)) {
                        t_next = t;
                        next = Some(i);
                    }
                }
                let h = xb - xa;
                let x0 = xa + h * s;
                let x1 = if next.is_some() { xa + h * t_next } else { xb };
                let st = slope(top);
                let g = at(ga, top);
                acc.linear(x0, x1, g + st * s, g + st * t_next);
                match next {
                    Some(i) => {
                        top = i;
                        s = t_next;
                    }
                    None => break,
                }
            }
        }
        // (`General` never comes here: such engines sample; see `Mamdani::defuzz_sets`.)
        AggShape::Polynomial | AggShape::General => {
            let h = xb - xa;
            for &(t, wt) in &GAUSS_LEGENDRE_8 {
                let (t, wt) = (T::from_f64(t), T::from_f64(wt));
                let mut y = zero;
                for i in 0..n {
                    y = agg.aggregate(y, ga[i] + (gb[i] - ga[i]) * t);
                }
                let x = xa + h * t;
                let hw = h * wt * y;
                let two = T::from_u32(2);
                let six = T::from_u32(6);
                acc.area2 = acc.area2 + two * hw;
                acc.moment6 = acc.moment6 + six * hw * x;
            }
        }
    }
}

/// `v[i]`, or 0 if `i` is out of range (callers keep it in range).
#[inline]
fn at<T: Real, const K: usize>(v: &[T; K], i: usize) -> T {
    v.get(i).copied().unwrap_or(T::ZERO)
}
