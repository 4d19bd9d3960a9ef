//! The implied sets of the exact centroid as polylines ([`ImpliedSet`]): their vertices and
//! implication kinks, where they are non-zero, and their moments; and the cursor and piece
//! helpers of [`Pl`] that walk them.

use super::moments::{Frame, Moments, Polyline};
use crate::mf::{Pl, SHAPE_VERTICES};
use crate::num::Real;
use crate::ops::Implication;

/// The linear function `y0 + slope·(x − x0)` of one piece of a [`Pl`].
#[derive(Clone, Copy, Debug)]
pub(super) struct Segment<T> {
    pub(super) x0: T,
    pub(super) y0: T,
    pub(super) slope: T,
}

impl<T: Real> Segment<T> {
    #[inline]
    pub(super) fn at(&self, x: T) -> T {
        self.y0 + self.slope * (x - self.x0)
    }
}

impl<T: Real, const V: usize> Pl<T, V> {
    /// The index of the last vertex (below `V` whatever `n` says, so indexing cannot fail).
    #[inline]
    pub(super) fn last(&self) -> usize {
        self.n.clamp(1, V) - 1
    }

    /// The index of the first vertex right of `x`.
    #[inline]
    pub(super) fn after(&self, x: T) -> usize {
        self.after_from(0, x)
    }

    /// The index of the first vertex right of `x`, searching from vertex `c` (at or left of
    /// it): a cursor moved on as `x` grows.
    #[inline]
    pub(super) fn after_from(&self, mut c: usize, x: T) -> usize {
        while self.vertex(c).is_some_and(|v| v <= x) {
            c += 1;
        }
        c
    }

    /// Vertex `c`'s x, or `None` past the last vertex.
    #[inline]
    pub(super) fn vertex(&self, c: usize) -> Option<T> {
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
    pub(super) fn segment(&self, c: usize) -> Segment<T> {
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

/// The most vertices of one implied set: a shape's (4, or a `Discrete` term's), and one
/// implication kink (a clip point) in each of its pieces.
pub(super) const IMPLIED_VERTICES: usize = 2 * SHAPE_VERTICES - 1;

/// One implied set `imp(w, μ(x))` in the [`Frame`]'s coordinate, as a polyline: a shape's
/// vertices and its implication kinks, so that it is linear between vertices.
pub(super) type ImpliedSet<T> = Pl<T, IMPLIED_VERTICES>;

impl<T: Real> ImpliedSet<T> {
    /// `imp(w, μ)` for the piecewise-linear `pl`, its vertices moved into `frame`.
    #[inline]
    pub(super) fn implied<I: Implication<T>>(pl: &Pl<T>, w: T, imp: &I, frame: &Frame<T>) -> Self {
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
        let n = pl.n.clamp(1, SHAPE_VERTICES);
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
    pub(super) fn support(&self, lo: T, hi: T) -> (T, T) {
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
    pub(super) fn add_to(&self, acc: &mut Moments<T>, lo: T, hi: T) {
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
