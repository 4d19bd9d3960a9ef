//! The moments ∫μ and ∫xμ of piecewise-linear sets, added vertex by vertex, and the frame
//! (a shifted, power-of-two scaled coordinate) they are integrated in.

use crate::num::Real;

/// Running ∫μ and ∫xμ (kept as 2∫μ and 6∫xμ so that linear pieces need no division).
///
/// A polyline is added point by point ([`Polyline`]): summed over its pieces, the moments of
/// a piecewise-linear μ through (x₀, y₀) … (xₙ, yₙ) regroup by vertex as
///
/// 2∫μ = Σₖ yₖ·(xₖ₊₁ − xₖ₋₁) and 6∫xμ = Σₖ yₖ·(xₖ₊₁ − xₖ₋₁)·(xₖ₋₁ + xₖ + xₖ₊₁)
///
/// (x₋₁ = x₀ and xₙ₊₁ = xₙ; a jump is two points at one x). That is two multiplications per
/// vertex, none where μ is 0 (a set's feet), instead of four per piece.
pub(super) struct Moments<T> {
    pub(super) area2: T,
    pub(super) moment6: T,
}

impl<T: Real> Moments<T> {
    /// No area, no moment.
    pub(super) const ZERO: Self = Self {
        area2: T::ZERO,
        moment6: T::ZERO,
    };

    /// Adds vertex `x` at height `y` between its neighbours `before` and `after`.
    #[inline]
    pub(super) fn vertex(&mut self, before: T, x: T, after: T, y: T) {
        if y == T::ZERO {
            return;
        }
        let w = y * (after - before);
        self.area2 = self.area2 + w;
        self.moment6 = self.moment6 + w * (before + x + after);
    }

    /// Adds the linear piece from (x0, y0) to (x1, y1).
    #[inline]
    pub(super) fn linear(&mut self, x0: T, x1: T, y0: T, y1: T) {
        let mut line = Polyline::start(x0, y0);
        line.to(self, x1, y1);
        line.end(self);
    }

    /// ∫xμ / ∫μ, or `None` for a zero area.
    pub(super) fn centroid(&self) -> Option<T> {
        (self.area2 > T::ZERO).then(|| self.moment6 / (self.area2 + self.area2 + self.area2))
    }

    /// The centroid of moments taken in `frame`, back in the output's coordinates and within
    /// `[lo, hi]`; `None` for a zero area. A NaN stays NaN (defensive: none is known to
    /// arise), so that the engine gives the output's no-fire value with
    /// [`Status::NonFinite`](crate::Status::NonFinite) rather than a range end.
    #[inline]
    pub(super) fn centroid_in(&self, frame: &Frame<T>, lo: T, hi: T) -> Option<T> {
        self.centroid().map(|u| frame.back(u).clamp_to(lo, hi))
    }
}

/// A polyline being added to [`Moments`], left to right: its last point and the one before.
/// A point's share is added once its right neighbour is known ([`Polyline::to`]) or the line
/// ends ([`Polyline::end`]).
#[derive(Clone, Copy)]
pub(super) struct Polyline<T> {
    before: T,
    x: T,
    y: T,
}

impl<T: Real> Polyline<T> {
    /// A polyline from (x, y).
    #[inline]
    pub(super) fn start(x: T, y: T) -> Self {
        Self { before: x, x, y }
    }

    /// Continues the line to (x, y), at or right of its last point (at it: a jump, or a
    /// repeated point, which adds nothing).
    #[inline]
    pub(super) fn to(&mut self, acc: &mut Moments<T>, x: T, y: T) {
        acc.vertex(self.before, self.x, x, self.y);
        (self.before, self.x, self.y) = (self.x, x, y);
    }

    /// Ends the line at its last point.
    #[inline]
    pub(super) fn end(self, acc: &mut Moments<T>) {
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
pub(super) struct Frame<T> {
    mid: T,
    scale: T,
    inverse: T,
}

impl<T: Real> Frame<T> {
    pub(super) fn new(lo: T, hi: T) -> Self {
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
    pub(super) fn to(&self, x: T) -> T {
        // A scale of 1 (a half-range of at most 8) is common: no multiplication then.
        let u = x - self.mid;
        if self.scale == T::ONE {
            u
        } else {
            u * self.scale
        }
    }

    /// [`Frame::to`] of each of `xs`, the scale asked once.
    #[inline]
    pub(super) fn each_to<const K: usize>(&self, xs: [T; K]) -> [T; K] {
        if self.scale == T::ONE {
            xs.map(|x| x - self.mid)
        } else {
            xs.map(|x| (x - self.mid) * self.scale)
        }
    }

    #[inline]
    pub(super) fn back(&self, u: T) -> T {
        if self.inverse == T::ONE {
            return self.mid + u;
        }
        self.mid + u * self.inverse
    }
}
