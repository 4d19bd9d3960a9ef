//! MATLAB's sampled defuzzifiers (`fis.c` semantics): centroid, bisector and the maxima.

use heapless::Vec;

use super::moments::Frame;
use super::{Aggregate, Defuzz, Implied};
use crate::mf::Mf;
use crate::num::{Math, Real};
use crate::ops::{Aggregation, Implication};

impl<T: Real, I: Implication<T>, G: Aggregation<T>, const NT: usize> Aggregate<'_, T, I, G, NT> {
    /// A sampled defuzzifier (MATLAB's `fis.c` semantics) of the aggregate of `sets`, or `None` if
    /// μ is zero at every sample. The result is within the output range; a NaN (defensive: none
    /// is known to arise) is `None` or stays NaN, never a range end, so that the engine gives
    /// the no-fire value with [`Status::NonFinite`](crate::Status::NonFinite).
    pub(crate) fn sampled<M: Math<T>, const K: usize>(
        &self,
        method: Defuzz,
        sets: &Vec<Implied<T>, K>,
    ) -> Option<T> {
        let Self { var, imp, agg } = *self;
        let points = u32::from(method.points().unwrap_or(2).max(2));
        let (lo, hi) = (var.lo, var.hi);
        let step = (hi - lo) / T::from_u32(points - 1);
        // Per set: its shape, strength, negation and where it can be non-zero. A piecewise-linear
        // term that is 0 at both ends is 0 outside its first and last vertex, and 0 is neutral for
        // every aggregation, so those samples need no evaluation.
        let mut live = Vec::<(Mf<T>, T, bool, T, T), K>::new();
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
            // As many as `sets`: never full.
            if live.push((term.mf, set.w, set.negated, s0, s1)).is_err() {
                break;
            }
        }
        let mu = |i: u32| {
            let x = T::grid_point(lo, hi, step, i, points - 1);
            let mut y = T::ZERO;
            for &(mf, w, negated, s0, s1) in &live {
                if x < s0 || x > s1 {
                    continue;
                }
                let m = mf.eval::<M>(x);
                let m = if negated { T::ONE - m } else { m };
                y = agg.aggregate(y, imp.imply(w, m));
            }
            (x, y)
        };
        match method {
            Defuzz::ExactCentroid | Defuzz::Centroid { .. } => {
                // Σμx/Σμ as MATLAB sums it, but in the exact centroid's frame (x − mid, scaled to
                // at most ±8), so that no range, in no number type, overflows the sum.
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
                // No area, or a NaN sum (defensive: none is known to arise), is no value; the
                // engine then gives the no-fire value (a NaN would otherwise pass every sample
                // and give `hi`).
                if total <= T::ZERO || total.is_nan() {
                    return None;
                }
                let half = total.half();
                let mut run = T::ZERO;
                for i in 0..points {
                    let (x, y) = mu(i);
                    run = run + y;
                    if run >= half {
                        return Some(x);
                    }
                }
                Some(hi)
            }
            Defuzz::MeanOfMaximum { .. }
            | Defuzz::SmallestOfMaximum { .. }
            | Defuzz::LargestOfMaximum { .. } => {
                let mut best = T::ZERO;
                for i in 0..points {
                    let y = mu(i).1;
                    // A NaN sample (defensive: none is known to arise) leaves no maximum.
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
                // Clamped: `lo + step · i` can pass `hi` by a rounding of `step` (in Q16, step 0.1
                // is 0.1000061, so the top sample on [0, 10] is 10.0006; in f64 a few ulps), and an
                // output never leaves its range.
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
}
