//! Defuzzification of a Mamdani output: exact centroid and MATLAB's sampled methods.

use crate::mf::{Mf, Pl};
use crate::num::{Math, Real};
use crate::ops::{AggShape, Aggregation, Implication};
use crate::variable::Variable;

/// How a Mamdani output's aggregated set becomes one number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Defuzz {
    /// The centroid ∫x·μ(x)dx / ∫μ(x)dx over the output range, integrated analytically between
    /// every vertex, clip point and crossing of the aggregated set: no sampling error.
    /// Needs piecewise-linear output terms.
    ExactCentroid,
    /// MATLAB's `centroid`: Σ μ(xᵢ)·xᵢ / Σ μ(xᵢ) over `points` evenly spaced points, both range
    /// ends included. `points: 101` is MATLAB `evalfis`'s default.
    Centroid {
        /// Number of samples (≥ 2).
        points: u16,
    },
    /// MATLAB's `bisector`: the first sample where the running sum of μ reaches half the total.
    Bisector {
        /// Number of samples (≥ 2).
        points: u16,
    },
    /// MATLAB's `mom`: the mean of the samples where μ is largest.
    MeanOfMaximum {
        /// Number of samples (≥ 2).
        points: u16,
    },
    /// MATLAB's `som`: of the samples where μ is largest, the one with the smallest absolute
    /// value (ties: the lowest), as MATLAB's `defuzz.m` of 2014–2017 computes it.
    SmallestOfMaximum {
        /// Number of samples (≥ 2).
        points: u16,
    },
    /// MATLAB's `lom`: of the samples where μ is largest, the one with the largest absolute
    /// value (ties: the lowest).
    LargestOfMaximum {
        /// Number of samples (≥ 2).
        points: u16,
    },
}

impl Defuzz {
    /// MATLAB `evalfis`'s default: the centroid over 101 points.
    pub const MATLAB: Self = Self::Centroid { points: 101 };

    /// The number of samples, or `None` for the exact centroid.
    pub const fn points(&self) -> Option<u16> {
        match *self {
            Self::ExactCentroid => None,
            Self::Centroid { points }
            | Self::Bisector { points }
            | Self::MeanOfMaximum { points }
            | Self::SmallestOfMaximum { points }
            | Self::LargestOfMaximum { points } => Some(points),
        }
    }
}

/// One implied set of an output: term `term` (complemented if `negated`) shaped by strength `w`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Implied<T> {
    pub(crate) term: usize,
    pub(crate) negated: bool,
    pub(crate) w: T,
}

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

/// Running ∫μ and ∫xμ (kept as 2∫μ and 6∫xμ so that linear pieces need no division).
///
/// A polyline is added point by point ([`Polyline`]): summed over its pieces, the moments of
/// a piecewise-linear μ through (x₀, y₀) … (xₙ, yₙ) regroup by vertex as
///
/// 2∫μ = Σₖ yₖ·(xₖ₊₁ − xₖ₋₁) and 6∫xμ = Σₖ yₖ·(xₖ₊₁ − xₖ₋₁)·(xₖ₋₁ + xₖ + xₖ₊₁)
///
/// (x₋₁ = x₀ and xₙ₊₁ = xₙ; a jump is two points at one x). That is two multiplications per
/// vertex, none where μ is 0 (a set's feet), instead of four per piece.
struct Moments<T> {
    area2: T,
    moment6: T,
}

impl<T: Real> Moments<T> {
    /// No area, no moment.
    const ZERO: Self = Self {
        area2: T::ZERO,
        moment6: T::ZERO,
    };

    /// Adds vertex `x` at height `y` between its neighbours `before` and `after`.
    #[inline]
    fn vertex(&mut self, before: T, x: T, after: T, y: T) {
        if y == T::ZERO {
            return;
        }
        let w = y * (after - before);
        self.area2 = self.area2 + w;
        self.moment6 = self.moment6 + w * (before + x + after);
    }

    /// Adds the linear piece from (x0, y0) to (x1, y1).
    #[inline]
    fn linear(&mut self, x0: T, x1: T, y0: T, y1: T) {
        let mut line = Polyline::start(x0, y0);
        line.to(self, x1, y1);
        line.end(self);
    }

    /// ∫xμ / ∫μ, or `None` for a zero area.
    fn centroid(&self) -> Option<T> {
        (self.area2 > T::ZERO).then(|| self.moment6 / (self.area2 + self.area2 + self.area2))
    }
}

/// A polyline being added to [`Moments`], left to right: its last point and the one before.
/// A point's share is added once its right neighbour is known ([`Polyline::to`]) or the line
/// ends ([`Polyline::end`]).
#[derive(Clone, Copy)]
struct Polyline<T> {
    before: T,
    x: T,
    y: T,
}

impl<T: Real> Polyline<T> {
    /// A polyline from (x, y).
    #[inline]
    fn start(x: T, y: T) -> Self {
        Self { before: x, x, y }
    }

    /// Continues the line to (x, y), at or right of its last point (at it: a jump, or a
    /// repeated point, which adds nothing).
    #[inline]
    fn to(&mut self, acc: &mut Moments<T>, x: T, y: T) {
        acc.vertex(self.before, self.x, x, self.y);
        (self.before, self.x, self.y) = (self.x, x, y);
    }

    /// Ends the line at its last point.
    #[inline]
    fn end(self, acc: &mut Moments<T>) {
        acc.vertex(self.before, self.x, self.x, self.y);
    }
}

/// The coordinate the exact centroid integrates in: u = (x − mid)·scale, with `mid` the middle
/// of the output range and `scale` a power of two that brings the half-range to at most 8.
///
/// The moments then stay small for every number type: |6∫uμ| ≤ 12·8²·(max μ) and
/// |2∫μ| ≤ 32·(max μ), far inside the ±32768 of [`Q16`](crate::Q16), whatever the output
/// range. For floats the shift only reduces cancellation, and a power-of-two scale is exact.
#[derive(Clone, Copy, Debug)]
struct Frame<T> {
    mid: T,
    scale: T,
    inverse: T,
}

impl<T: Real> Frame<T> {
    fn new(lo: T, hi: T) -> Self {
        // Halves first: `hi − lo` may not be representable in a bounded type.
        let (a, b) = (lo.half(), hi.half());
        let mut half = b - a;
        let (mut scale, mut inverse) = (T::ONE, T::ONE);
        let eight = T::from_u32(8);
        // At most ~1000 halvings for f64 (a finite range), ~12 for Q16.
        while half > eight {
            half = half.half();
            scale = scale.half();
            inverse = inverse + inverse;
        }
        Self {
            mid: a + b,
            scale,
            inverse,
        }
    }

    #[inline]
    fn to(&self, x: T) -> T {
        // A scale of 1 (a half-range of at most 8) is common: no multiplication then.
        let u = x - self.mid;
        if self.scale == T::ONE {
            u
        } else {
            u * self.scale
        }
    }

    #[inline]
    fn back(&self, u: T) -> T {
        if self.inverse == T::ONE {
            return self.mid + u;
        }
        self.mid + u * self.inverse
    }
}

/// The linear function `y0 + slope·(x − x0)` of one piece of a [`Pl`].
#[derive(Clone, Copy, Debug)]
struct Segment<T> {
    x0: T,
    y0: T,
    slope: T,
}

impl<T: Real> Segment<T> {
    #[inline]
    fn at(&self, x: T) -> T {
        self.y0 + self.slope * (x - self.x0)
    }
}

impl<T: Real, const V: usize> Pl<T, V> {
    /// The index of the last vertex (below `V` whatever `n` says, so indexing cannot fail).
    #[inline]
    fn last(&self) -> usize {
        self.n.clamp(1, V) - 1
    }

    /// The index of the first vertex right of `x`.
    #[inline]
    fn after(&self, x: T) -> usize {
        self.after_from(0, x)
    }

    /// The index of the first vertex right of `x`, searching from vertex `c` (at or left of
    /// it): a cursor moved on as `x` grows.
    #[inline]
    fn after_from(&self, mut c: usize, x: T) -> usize {
        while self.vertex(c).is_some_and(|v| v <= x) {
            c += 1;
        }
        c
    }

    /// Vertex `c`'s x, or `None` past the last vertex.
    #[inline]
    fn vertex(&self, c: usize) -> Option<T> {
        // `get`, not indexing: no bounds check to panic on, whatever `n` says.
        if c <= self.last() {
            self.xs.get(c).copied()
        } else {
            None
        }
    }

    /// The piece between vertices `c − 1` and `c` (before the first vertex or after the last:
    /// the constant end value). Only called where `xs[c − 1] < xs[c]` or `c` is 0 or `n`.
    /// Not inlined on 32-bit targets: it is needed where sets overlap or cross an end of the
    /// range, not on every inference, and each copy would carry a division.
    #[cfg_attr(not(target_pointer_width = "64"), inline(never))]
    fn segment(&self, c: usize) -> Segment<T> {
        let n = self.n.clamp(1, V);
        let constant = |y| Segment {
            x0: T::ZERO,
            y0: y,
            slope: T::ZERO,
        };
        if c == 0 {
            return constant(self.ys[0]);
        }
        if c >= n {
            return constant(self.ys[n - 1]);
        }
        let (x0, y0, x1, y1) = (self.xs[c - 1], self.ys[c - 1], self.xs[c], self.ys[c]);
        let dx = x1 - x0;
        let slope = if dx > T::ZERO {
            (y1 - y0) / dx
        } else {
            T::ZERO
        };
        Segment { x0, y0, slope }
    }
}

/// The most vertices of one implied set: a shape's 4, and one implication kink (a clip point)
/// in each of its 3 pieces.
const IMPLIED_VERTICES: usize = 7;

/// One implied set `imp(w, μ(x))` in the [`Frame`]'s coordinate, as a polyline: a shape's
/// vertices and its implication kinks, so that it is linear between vertices.
type ImpliedSet<T> = Pl<T, IMPLIED_VERTICES>;

impl<T: Real> ImpliedSet<T> {
    /// `imp(w, μ)` for the piecewise-linear `pl`, its vertices moved into `frame`.
    #[inline]
    fn implied<I: Implication<T>>(pl: &Pl<T>, w: T, imp: &I, frame: &Frame<T>) -> Self {
        let mut out = Self {
            xs: [T::ZERO; IMPLIED_VERTICES],
            ys: [T::ZERO; IMPLIED_VERTICES],
            n: 0,
        };
        let mut push = |x: T, y: T| {
            if let (Some(px), Some(py)) = (out.xs.get_mut(out.n), out.ys.get_mut(out.n)) {
                (*px, *py) = (x, y);
                out.n += 1;
            }
        };
        let n = pl.n.clamp(1, 4);
        let (mut x0, mut y0) = (frame.to(pl.xs[0]), pl.ys[0]);
        push(x0, imp.imply(w, y0));
        for c in 1..n {
            let (x1, y1) = (frame.to(pl.xs[c]), pl.ys[c]);
            if x1 > x0 {
                if let Some((t, y)) = imp.kink(w, y0, y1) {
                    push(x0 + (x1 - x0) * t, y);
                }
            }
            push(x1, imp.imply(w, y1));
            (x0, y0) = (x1, y1);
        }
        out
    }

    /// Where the set can be non-zero, within `[lo, hi]`.
    #[inline]
    fn support(&self, lo: T, hi: T) -> (T, T) {
        let last = self.last();
        let s0 = if self.ys[0] > T::ZERO { lo } else { self.xs[0] };
        let s1 = if self.ys[last] > T::ZERO {
            hi
        } else {
            self.xs[last]
        };
        (s0.max(lo), s1.min(hi))
    }

    /// Adds ∫ of the set over `[lo, hi]`: one polyline from `lo` through the vertices in
    /// `[lo, hi]` to `hi`.
    #[inline]
    fn add_to(&self, acc: &mut Moments<T>, lo: T, hi: T) {
        let (xs, ys, last) = (&self.xs, &self.ys, self.last());
        // The values at the ends. A set inside the range (the usual case) is constant beyond
        // its first and last vertex. Otherwise an end cuts a piece (the vertices at the end
        // itself follow or precede it, so the value there may be either side's).
        let start = if xs[0] >= lo {
            ys[0]
        } else {
            self.segment(self.after(lo)).at(lo)
        };
        let end = if xs[last] <= hi {
            ys[last]
        } else {
            self.segment(self.after(hi)).at(hi)
        };
        let mut line = Polyline::start(lo, start);
        // `c < IMPLIED_VERTICES` bounds the indices for the compiler; `last` ends the loop.
        for c in 0..IMPLIED_VERTICES {
            if c > last {
                break;
            }
            if xs[c] >= lo && xs[c] <= hi {
                line.to(acc, xs[c], ys[c]);
            }
        }
        line.to(acc, hi, end);
        line.end(acc);
    }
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

/// The exact centroid for sum aggregation, and for max where the sets come in order of where
/// they start and no set overlaps any but its neighbours (as the terms of a partition do): the
/// sum of each implied set's moments, less, for max, ∫ min of each overlapping pair
/// (max(a, b) = a + b − min(a, b) wherever only a and b are non-zero). `None` where that does
/// not hold (the sweep handles it); `Some(None)` for a zero area.
///
/// Not inlined on 32-bit targets: one copy serves every output (on a Cortex-M0 each inlined
/// copy is some 4 KiB of flash, for the cost of a call).
#[cfg_attr(not(target_pointer_width = "64"), inline(never))]
fn sparse_centroid<T, I, G, const NT: usize>(
    var: &Variable<T, NT>,
    frame: &Frame<T>,
    sets: impl IntoIterator<Item = Implied<T>>,
    imp: &I,
    agg: &G,
) -> Option<Option<T>>
where
    T: Real,
    I: Implication<T>,
    G: Aggregation<T>,
{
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
                    return None;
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
    Some(
        acc.centroid()
            .map(|u| frame.back(u).clamp_to(var.lo, var.hi)),
    )
}

/// Per-output working memory of the exact centroid: at most `K` sets are live at once.
struct Scratch<T, const K: usize> {
    mu0: [T; K],
    mu1: [T; K],
    w: [T; K],
    kinks: [T; K],
    ga: [T; K],
    gb: [T; K],
}

/// The exact centroid of the aggregate of `sets[..k]` over the range of `var`, or `None` if
/// its area is zero. Every set's term must be piecewise linear (checked at configuration).
/// (Chained outputs under max aggregation take [`chained_centroid`] instead.)
pub(crate) fn exact_centroid<T, I, G, const NT: usize, const K: usize>(
    var: &Variable<T, NT>,
    sets: &[Implied<T>; K],
    k: usize,
    imp: &I,
    agg: &G,
) -> Option<T>
where
    T: Real,
    I: Implication<T>,
    G: Aggregation<T>,
{
    let frame = Frame::new(var.lo, var.hi);
    if !matches!(agg.shape(), AggShape::Polynomial) {
        if let Some(c) = sparse_centroid(var, &frame, sets.iter().take(k).copied(), imp, agg) {
            return c;
        }
    }
    sweep_centroid(var, &frame, sets, k, imp, agg)
}

/// The exact centroid of the aggregate of `sets` (in order of their terms, none negated) for
/// an output whose terms are chained (`config::chained`) under max or sum aggregation: the
/// sum-of-sets path alone, streaming, without a working array. `None` if the area is zero.
#[inline]
pub(crate) fn chained_centroid<T, I, G, const NT: usize>(
    var: &Variable<T, NT>,
    sets: impl IntoIterator<Item = Implied<T>>,
    imp: &I,
    agg: &G,
) -> Option<T>
where
    T: Real,
    I: Implication<T>,
    G: Aggregation<T>,
{
    let frame = Frame::new(var.lo, var.hi);
    // `None` is not reached for chained terms; nothing is the safe answer if it were.
    sparse_centroid(var, &frame, sets, imp, agg).flatten()
}

/// The exact centroid by a sweep over every vertex of every set: any aggregation, any number
/// of overlapping sets.
fn sweep_centroid<T, I, G, const NT: usize, const K: usize>(
    var: &Variable<T, NT>,
    frame: &Frame<T>,
    sets: &[Implied<T>; K],
    k: usize,
    imp: &I,
    agg: &G,
) -> Option<T>
where
    T: Real,
    I: Implication<T>,
    G: Aggregation<T>,
{
    let (lo, hi) = (frame.to(var.lo), frame.to(var.hi));
    let zero = T::ZERO;
    let empty = Pl {
        xs: [zero; 4],
        ys: [zero; 4],
        n: 1,
    };
    let mut pls = [empty; K];
    let mut seg = [Segment {
        x0: zero,
        y0: zero,
        slope: zero,
    }; K];
    let mut w = [zero; K];
    let mut cursor = [0usize; K];
    let k = k.min(K);
    for j in 0..k {
        let set = sets[j];
        let pl = var
            .terms
            .get(set.term)
            .and_then(|t| t.mf.piecewise_linear())
            .unwrap_or(empty);
        let mut pl = if set.negated { pl.complement() } else { pl };
        for x in &mut pl.xs {
            *x = frame.to(*x);
        }
        let c = pl.after(lo);
        (pls[j], cursor[j], seg[j], w[j]) = (pl, c, pl.segment(c), set.w);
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
        for j in 0..k {
            if let Some(x) = pls[j].vertex(cursor[j]) {
                q = q.min(x);
            }
        }
        if q > p {
            // Only sets that are non-zero somewhere here matter: 0 is neutral for max, sum
            // and probor.
            let mut n = 0;
            for j in 0..k {
                let (a, b) = (seg[j].at(p), seg[j].at(q));
                // n ≤ j < K always; `n < K` only lets the compiler see it.
                if (a > zero || b > zero) && n < K {
                    (s.mu0[n], s.mu1[n], s.w[n]) = (a, b, w[j]);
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
        for j in 0..k {
            let c = pls[j].after_from(cursor[j], p);
            if c != cursor[j] {
                (cursor[j], seg[j]) = (c, pls[j].segment(c));
            }
        }
    }
    acc.centroid()
        .map(|u| frame.back(u).clamp_to(var.lo, var.hi))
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
        AggShape::Polynomial => {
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

/// A sampled defuzzifier (MATLAB's `fis.c` semantics) of the aggregate of `sets[..k]`, or
/// `None` if μ is zero at every sample.
pub(crate) fn sampled<T, I, G, M, const NT: usize, const K: usize>(
    method: Defuzz,
    var: &Variable<T, NT>,
    sets: &[Implied<T>; K],
    k: usize,
    imp: &I,
    agg: &G,
) -> Option<T>
where
    T: Real,
    I: Implication<T>,
    G: Aggregation<T>,
    M: Math<T>,
{
    let points = u32::from(method.points().unwrap_or(2).max(2));
    let (lo, hi) = (var.lo, var.hi);
    let step = (hi - lo) / T::from_u32(points - 1);
    let k = k.min(K);
    // Per set: its shape, strength, negation and where it can be non-zero. A piecewise-linear
    // term that is 0 at both ends is 0 outside its first and last vertex, and 0 is neutral for
    // every aggregation, so those samples need no evaluation.
    let filler = (Mf::Singleton { c: lo }, T::ZERO, false, lo, hi);
    let mut live = [filler; K];
    for (l, set) in live.iter_mut().zip(&sets[..k]) {
        let Some(term) = var.terms.get(set.term) else {
            continue;
        };
        let (mut s0, mut s1) = (lo, hi);
        if let Some(pl) = term.mf.piecewise_linear() {
            if !set.negated && pl.ys[0] <= T::ZERO && pl.ys[pl.n - 1] <= T::ZERO {
                (s0, s1) = (pl.xs[0], pl.xs[pl.n - 1]);
            }
        }
        *l = (term.mf, set.w, set.negated, s0, s1);
    }
    let live = &live[..k];
    let mu = |i: u32| {
        let x = T::grid_point(lo, hi, step, i, points - 1);
        let mut y = T::ZERO;
        for &(mf, w, negated, s0, s1) in live {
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
            if total <= T::ZERO {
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
                best = best.max(mu(i).1);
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
            match method {
                Defuzz::MeanOfMaximum { .. } => {
                    Some(lo + step * (T::from_u32(sum_i) / T::from_u32(count.max(1))))
                }
                _ => chosen,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mf::Mf;
    use crate::ops::{Max, Min, Product, Sum};
    use crate::variable::Term;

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
            let mut sets = [Implied {
                term: 0,
                negated: false,
                w: 0.0,
            }; 4];
            for (j, s) in sets.iter_mut().enumerate().take(k) {
                *s = Implied {
                    term: (j + (r.unit() * 2.0) as usize) % 4,
                    negated: r.unit() < 0.1,
                    w: 0.05 + 0.95 * r.unit(),
                };
            }
            let frame = Frame::new(var.lo, var.hi);
            macro_rules! compare {
                ($imp:expr, $agg:expr) => {{
                    let sweep = sweep_centroid(&var, &frame, &sets, k, &$imp, &$agg);
                    match sparse_centroid(&var, &frame, sets.iter().take(k).copied(), &$imp, &$agg)
                    {
                        Some(sparse) => {
                            sparse_used += 1;
                            match (sparse, sweep) {
                                (Some(a), Some(b)) => {
                                    assert!((a - b).abs() < 1e-9, "case {case}: {a} vs {b}")
                                }
                                (a, b) => assert!(
                                    a.is_none() == b.is_none(),
                                    "case {case}: {a:?} vs {b:?}"
                                ),
                            }
                        }
                        None => fallback += 1,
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
                    sparse_centroid(&var, &frame, sets.iter().take(k).copied(), &Min, &Max),
                ),
                (
                    "product",
                    sparse_centroid(&var, &frame, sets.iter().take(k).copied(), &Product, &Max),
                ),
            ] {
                assert!(sparse.is_some(), "case {case} ({imp}): {mfs:?} {sets:?}");
            }
        }
        assert!(
            chained_cases > partitions + 100,
            "{chained_cases} {partitions}"
        );
    }
}
