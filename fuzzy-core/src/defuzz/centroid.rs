//! The exact centroid as a sum of sets: for sum aggregation, and for max where sets overlap
//! only their neighbours (chained outputs always); the general sweep ([`super::sweep`])
//! takes the rest.

use heapless::Vec;

use super::moments::{Frame, Moments, Polyline};
use super::polyline::{IMPLIED_VERTICES, ImpliedSet};
use super::{Aggregate, Implied};
use crate::num::Real;
use crate::ops::{AggShape, Aggregation, Implication};

/// What the sum of sets gives for one output.
///
/// `NoArea` before `Centroid`, as `None` before `Some` in [`Option`]: the two then share their
/// discriminants, and turning them into the `Option<T>` callers return costs no code.
pub(super) enum Sparse<T> {
    /// The aggregated set has no area: no centroid.
    NoArea,
    /// The centroid, within the output range (NaN stays NaN: [`Moments::centroid_in`]).
    Centroid(T),
    /// The sets overlap more than the sum of sets allows (max aggregation, a set overlapping
    /// more than its neighbours or out of order): only the sweep gives the centroid.
    NeedsSweep,
}

/// Adds ∫ min(a, b) over `[u, v]`, where both sets are non-zero.
fn add_lower<T: Real>(acc: &mut Moments<T>, a: &ImpliedSet<T>, b: &ImpliedSet<T>, u: T, v: T) {
    let (mut ca, mut cb) = (a.after(u), b.after(u));
    let (mut sa, mut sb) = (a.segment(ca), b.segment(cb));
    let mut p = u;
    // From 0 at u: a jump of no width if min(a, b) is not 0 there.
    let mut line = Polyline::start(u, T::ZERO);
    // At most 14 vertices in all: the bound only makes termination obvious.
    for _ in 0..2 * IMPLIED_VERTICES + 1 {
        let mut q = v;
        for x in [a.vertex(ca), b.vertex(cb)].into_iter().flatten() {
            q = q.min(x);
        }
        if q > p {
            let (a0, a1, b0, b1) = (sa.at(p), sa.at(q), sb.at(p), sb.at(q));
            let (d0, d1) = (a0 - b0, a1 - b1);
            line.to(acc, p, a0.min(b0));
            if (d0 < T::ZERO && d1 > T::ZERO) || (d0 > T::ZERO && d1 < T::ZERO) {
                // The lines cross at t = d0 / (d0 − d1).
                let t = d0 / (d0 - d1);
                line.to(acc, p + (q - p) * t, a0 + (a1 - a0) * t);
            }
            line.to(acc, q, a1.min(b1));
        }
        if q >= v {
            break;
        }
        p = q;
        // Past the vertices at p (at least one of them).
        let (na, nb) = (a.after_from(ca, p), b.after_from(cb, p));
        if na != ca {
            (ca, sa) = (na, a.segment(na));
        }
        if nb != cb {
            (cb, sb) = (nb, b.segment(nb));
        }
    }
    line.end(acc);
}

impl<T: Real, I: Implication<T>, G: Aggregation<T>, const NT: usize> Aggregate<'_, T, I, G, NT> {
    /// The exact centroid for sum aggregation, and for max where the sets come in order of where
    /// they start and no set overlaps any but its neighbours (as the terms of a partition do): the
    /// sum of each implied set's moments, less, for max, ∫ min of each overlapping pair
    /// (max(a, b) = a + b − min(a, b) wherever only a and b are non-zero). [`Sparse::NeedsSweep`]
    /// where that does not hold.
    ///
    /// Not inlined on 32-bit targets: one copy serves every output (on a Cortex-M0 each inlined
    /// copy is some 4 KiB of flash, for the cost of a call).
    #[cfg_attr(not(target_pointer_width = "64"), inline(never))]
    pub(super) fn sparse_centroid(
        &self,
        frame: &Frame<T>,
        sets: impl IntoIterator<Item = Implied<T>>,
    ) -> Sparse<T> {
        let Self { var, imp, agg } = *self;
        let (lo, hi) = (frame.to(var.lo), frame.to(var.hi));
        let envelope = matches!(agg.shape(), AggShape::Envelope);
        let mut acc = Moments::ZERO;
        let mut minus = Moments::ZERO;
        // The previous set and its support; the furthest end of the supports before it.
        let mut prev: Option<(ImpliedSet<T>, (T, T))> = None;
        let mut reach = lo;
        for set in sets {
            let Some(pl) = var
                .terms
                .get(set.term)
                .and_then(|t| t.mf.piecewise_linear())
            else {
                continue;
            };
            let pl = if set.negated { pl.complement() } else { pl };
            let poly = ImpliedSet::implied(&pl, set.w, imp, frame);
            let support = poly.support(lo, hi);
            if support.0 >= support.1 {
                continue;
            }
            poly.add_to(&mut acc, lo, hi);
            if envelope {
                if let Some((p, ps)) = &prev {
                    if support.0 < ps.0 || support.0 < reach {
                        return Sparse::NeedsSweep;
                    }
                    let v = ps.1.min(support.1);
                    if support.0 < v {
                        add_lower(&mut minus, p, &poly, support.0, v);
                    }
                    reach = reach.max(ps.1);
                }
                prev = Some((poly, support));
            }
        }
        acc.area2 = acc.area2 - minus.area2;
        acc.moment6 = acc.moment6 - minus.moment6;
        match acc.centroid_in(frame, var.lo, var.hi) {
            Some(c) => Sparse::Centroid(c),
            None => Sparse::NoArea,
        }
    }

    /// The exact centroid of the aggregate of `sets` over the range of `var`, or `None` if its
    /// area is zero. Every set's term must be piecewise linear (checked at configuration).
    /// (Chained outputs under max aggregation take [`Aggregate::chained_centroid`] instead.)
    pub(crate) fn exact_centroid<const K: usize>(&self, sets: &Vec<Implied<T>, K>) -> Option<T> {
        let frame = Frame::new(self.var.lo, self.var.hi);
        if !matches!(self.agg.shape(), AggShape::Polynomial) {
            match self.sparse_centroid(&frame, sets.iter().copied()) {
                Sparse::Centroid(c) => return Some(c),
                Sparse::NoArea => return None,
                Sparse::NeedsSweep => {}
            }
        }
        self.sweep_centroid(&frame, sets)
    }

    /// The exact centroid of the aggregate of `sets` (in order of their terms, none negated) for
    /// an output whose terms are chained (`config::chained`) under max or sum aggregation: the
    /// sum-of-sets path alone, streaming, without a working array. `None` if the area is zero.
    #[inline]
    pub(crate) fn chained_centroid(&self, sets: impl IntoIterator<Item = Implied<T>>) -> Option<T> {
        let frame = Frame::new(self.var.lo, self.var.hi);
        match self.sparse_centroid(&frame, sets) {
            Sparse::Centroid(c) => Some(c),
            // `NeedsSweep` is not reached for chained terms; nothing is the safe answer if it were.
            Sparse::NoArea | Sparse::NeedsSweep => None,
        }
    }
}
