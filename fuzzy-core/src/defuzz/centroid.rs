//! The exact centroid as a sum of sets: for sum aggregation, and for max where sets overlap
//! only their neighbours (chained outputs always), in closed form where they are trapezoids
//! overlapping edge to edge; the general sweep ([`super::sweep`]) takes the rest.

use heapless::Vec;

use super::moments::{Frame, Moments, Polyline};
use super::polyline::{IMPLIED_VERTICES, ImpliedSet};
use super::{Aggregate, Implied};
use crate::num::Real;
use crate::ops::{AggShape, Aggregation, Implication, ImpliedTrapezoid};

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

/// The exact centroid under max aggregation of the sets of an output on `[lo, hi]` whose
/// terms are edge-to-edge trapezoids (`config::trapezoids`) with the corners `corners`, term
/// `t` implied at strength `is[t]` (0: not at all) as `shape` says; `None` if the area is zero.
///
/// In closed form, as [`Aggregate::sparse_centroid`] sums them, with no polyline built or
/// walked: each implied set is the trapezoid (a, 0), (b′, h), (c′, h), (d, 0), its moments
/// two vertices' shares ([`Moments::vertex`]); where two neighbours overlap, the lower of
/// their two edges is subtracted. Clipped at heights hᵢ and hⱼ (min), that is the triangle
/// the falling edge and the rising one make (apex at height H = (dᵢ − aⱼ) / ((dᵢ − cᵢ) +
/// (bⱼ − aⱼ))) cut at min(hᵢ, hⱼ): the triangle itself when H is below, a trapezoid (no
/// division) otherwise. Scaled (product), the triangle of the two scaled edges, apex
/// H = hᵢhⱼ(dᵢ − aⱼ) / (hᵢ(bⱼ − aⱼ) + hⱼ(dᵢ − cᵢ)).
///
/// A function of the number type alone, of the corners and not of the variable: one copy
/// serves every output of every engine, and a `const` engine's variables need not be kept in
/// flash for it. Not inlined on 32-bit targets (on a Cortex-M0 each inlined copy is some
/// 1.4 KiB of flash).
#[cfg_attr(not(target_pointer_width = "64"), inline(never))]
#[cfg_attr(target_pointer_width = "64", inline(always))]
pub(crate) fn trapezoid_centroid<T: Real>(
    lo: T,
    hi: T,
    shape: ImpliedTrapezoid,
    corners: &[[T; 4]],
    is: &[T],
) -> Option<T> {
    let frame = Frame::new(lo, hi);
    let zero = T::ZERO;
    let clipped = matches!(shape, ImpliedTrapezoid::Clipped);
    let mut acc = Moments::ZERO;
    let mut minus = Moments::ZERO;
    // The last set: its corners in the frame and its strength.
    let mut prev: Option<([T; 4], T)> = None;
    for (corners, &h) in corners.iter().zip(is) {
        if h <= zero {
            continue;
        }
        let [a, b, c, d] = frame.each_to(*corners);
        // The top: from b′ to c′ at height h (clipped: h ≤ 1, the set's own top, as every
        // strength the engine computes is a degree in [0, 1]).
        let (b1, c1) = if clipped {
            (a + h * (b - a), d - h * (d - c))
        } else {
            (b, c)
        };
        acc.vertex(a, b1, c1, h);
        acc.vertex(b1, c1, d, h);
        if let Some(([_, _, pc, pd], ph)) = prev {
            // Overlapping: this set's rise (a to b) under the last one's fall (pc to pd).
            let span = pd - a;
            if span > zero {
                let (fall, rise) = (pd - pc, b - a);
                if clipped {
                    let m = h.min(ph);
                    if m * (fall + rise) >= span {
                        let apex = span / (fall + rise);
                        minus.vertex(a, a + apex * rise, pd, apex);
                    } else {
                        let (u, v) = (a + m * rise, pd - m * fall);
                        minus.vertex(a, u, v, m);
                        minus.vertex(u, v, pd, m);
                    }
                } else {
                    let across = ph * rise + h * fall;
                    if across > zero {
                        let r = span / across;
                        minus.vertex(a, a + ph * rise * r, pd, ph * h * r);
                    }
                }
            }
        }
        prev = Some(([a, b, c, d], h));
    }
    acc.area2 = acc.area2 - minus.area2;
    acc.moment6 = acc.moment6 - minus.moment6;
    acc.centroid_in(&frame, lo, hi)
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

    /// [`trapezoid_centroid`] over this output, its terms implied at strengths `is`, or
    /// `None` if the area is zero or a term is not a trapezoid (`config::trapezoids` rules
    /// that out).
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    pub(crate) fn trapezoid_centroid(&self, shape: ImpliedTrapezoid, is: &[T]) -> Option<T> {
        let var = self.var;
        let mut corners = Vec::<[T; 4], NT>::new();
        for term in var.terms() {
            let c = term.mf.trapezoid_in(var.lo, var.hi)?;
            // At most `NT` terms: `push` always succeeds.
            let _ = corners.push(c);
        }
        trapezoid_centroid(var.lo, var.hi, shape, &corners, is)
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
