//! MATLAB's sampled defuzzifiers (`fis.c` semantics): centroid, bisector and the maxima.

use heapless::Vec;

use super::moments::Frame;
use super::{Aggregate, Defuzz, Implied};
use crate::mf::Mf;
use crate::num::{Math, Real};
use crate::ops::{Aggregation, Implication};

/// Samples evaluated together (see `sampled`).
const CHUNK: usize = 16;

/// A set as `sampled` evaluates it: shape, strength, negation, and the interval outside
/// which it is 0.
type Live<T> = (Mf<T>, T, bool, T, T);

/// Calls `f(i, x, μ)` for each sample `i` at `x` of the aggregate of `live` under `imp` and
/// `agg` (`grid`: range ends, step and number of samples), until `f` returns `false`.
///
/// The samples go in runs of `CHUNK`: per run, each set's shape over the samples where it
/// can be non-zero (a contiguous stretch: the sample points increase), then the implication
/// and the aggregation over that stretch at once. The result is the same as sample by
/// sample, set by set; a run-time operator choice ([`ImpMethod`](crate::ImpMethod),
/// [`AggMethod`](crate::AggMethod)) is dispatched once per stretch instead of once per
/// sample (the 101-point centroid of a `.fis` model took 1.8 times its `const` engine's time
/// before, measured with `benches/runtime.rs`).
///
/// Inlined, its four passes' working arrays can add up in one frame (a few hundred bytes of
/// stack on a Cortex-M control step, hence the short runs); out of line, it changed the
/// optimiser's choices around the exact centroid, which then took twice as long on the host
/// (measured with `benches/runtime.rs`).
#[inline]
fn samples<T: Real, I: Implication<T>, G: Aggregation<T>, M: Math<T>, const K: usize>(
    imp: I,
    agg: G,
    live: &Vec<Live<T>, K>,
    (lo, hi, step, points): (T, T, T, u32),
    mut f: impl FnMut(u32, T, T) -> bool,
) {
    let mut start = 0;
    while start < points {
        let n = (points - start).min(CHUNK as u32) as usize;
        let mut xs = [T::ZERO; CHUNK];
        let mut ys = [T::ZERO; CHUNK];
        let mut ms = [T::ZERO; CHUNK];
        for (j, x) in xs.iter_mut().take(n).enumerate() {
            *x = T::grid_point(lo, hi, step, start + j as u32, points - 1);
        }
        // `get`, not indexing: the optimiser cannot always prove the bounds, and a firmware's
        // control step must link no panic (`scripts/firmware.sh` checks).
        let xs = xs.get(..n).unwrap_or(&[]);
        for &(mf, w, negated, s0, s1) in live {
            let a = xs.iter().position(|&x| x >= s0).unwrap_or(n);
            let b = xs.iter().rposition(|&x| x <= s1).map_or(0, |b| b + 1);
            let (Some(stretch), Some(at), Some(acc)) =
                (ms.get_mut(a..b), xs.get(a..b), ys.get_mut(a..b))
            else {
                continue;
            };
            for (m, &x) in stretch.iter_mut().zip(at) {
                let v = mf.eval::<M>(x);
                *m = if negated { T::ONE - v } else { v };
            }
            imp.imply_all(w, stretch);
            agg.aggregate_all(acc, stretch);
        }
        for (j, (&x, &y)) in xs.iter().zip(&ys).enumerate() {
            if !f(start + j as u32, x, y) {
                return;
            }
        }
        start += n as u32;
    }
}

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
        let mut live = Vec::<Live<T>, K>::new();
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
        let grid = (lo, hi, step, points);
        match method {
            Defuzz::ExactCentroid | Defuzz::Centroid { .. } => {
                // Σμx/Σμ as MATLAB sums it, but in the exact centroid's frame (x − mid, scaled to
                // at most ±8), so that no range, in no number type, overflows the sum.
                let frame = Frame::new(lo, hi);
                let (mut total, mut sum) = (T::ZERO, T::ZERO);
                samples::<T, I, G, M, K>(*imp, *agg, &live, grid, |_, x, y| {
                    total = total + y;
                    sum = sum + y * frame.to(x);
                    true
                });
                (total > T::ZERO).then(|| frame.back(sum / total).clamp_to(lo, hi))
            }
            Defuzz::Bisector { .. } => {
                let mut total = T::ZERO;
                samples::<T, I, G, M, K>(*imp, *agg, &live, grid, |_, _, y| {
                    total = total + y;
                    true
                });
                // No area, or a NaN sum (defensive: none is known to arise), is no value; the
                // engine then gives the no-fire value (a NaN would otherwise pass every sample
                // and give `hi`).
                if total <= T::ZERO || total.is_nan() {
                    return None;
                }
                let half = total.half();
                let mut run = T::ZERO;
                let mut at = hi;
                samples::<T, I, G, M, K>(*imp, *agg, &live, grid, |_, x, y| {
                    run = run + y;
                    if run >= half {
                        at = x;
                        return false;
                    }
                    true
                });
                // Clamped, as the maxima below: the top sample `lo + step · i` can pass `hi`
                // by a rounding of `step` (found by fuzzing: 10.000001 on [0, 10] at 313
                // points in f32).
                Some(at.clamp_to(lo, hi))
            }
            Defuzz::MeanOfMaximum { .. }
            | Defuzz::SmallestOfMaximum { .. }
            | Defuzz::LargestOfMaximum { .. } => {
                let mut best = T::ZERO;
                let mut nan = false;
                samples::<T, I, G, M, K>(*imp, *agg, &live, grid, |_, _, y| {
                    // A NaN sample (defensive: none is known to arise) leaves no maximum.
                    nan = y.is_nan();
                    best = best.max(y);
                    !nan
                });
                if nan || best <= T::ZERO {
                    return None;
                }
                let (mut sum_i, mut count) = (0u32, 0u32);
                let mut chosen: Option<T> = None;
                samples::<T, I, G, M, K>(*imp, *agg, &live, grid, |i, x, y| {
                    if y < best {
                        return true;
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
                    true
                });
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
