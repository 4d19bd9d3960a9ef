//! Fuzzy operators, chosen at compile time.
//!
//! Each operator is a zero-sized type ([`Min`], [`Product`], [`Max`], [`ProbOr`],
//! [`BoundedSum`], [`Sum`]; for AND and OR also fuzzylite's and Octave's other norms, Einstein,
//! Hamacher, drastic, nilpotent, bounded difference and normalized sum) that the engine takes
//! as a type parameter, so the hot path has no
//! dispatch at all. For configurations read at run time (a `.fis` file) the enums
//! [`AndMethod`], [`OrMethod`], [`ImpMethod`] and [`AggMethod`] implement the same traits with
//! one `match`.
//!
//! An engine takes its operators as **one** type parameter, an operator set: [`Ops`] (AND, OR,
//! implication, aggregation) for [`crate::Mamdani`], [`AndOr`] (AND, OR) for
//! [`crate::Sugeno`]. Both default to MATLAB's (`mamfis`: min/max/min/max; `sugfis`:
//! product/probabilistic OR), so `Mamdani<f32, 2, 2, 3, 9>` is the common case. The traits
//! [`RuleOps`] and [`MamdaniOps`] are what the engines ask of an operator set.

use crate::num::Real;

/// A t-norm: the AND of two membership degrees.
pub trait TNorm<T>: Copy {
    /// `a AND b`.
    fn and(&self, a: T, b: T) -> T;

    /// Runs `task` with this t-norm as a type of its own. A t-norm chosen at run time
    /// ([`AndMethod`]) makes its choice once, here, rather than at every [`TNorm::and`] of the
    /// task (the engines' rule loop: one dispatch per inference instead of one per literal).
    /// The default runs `task` with `self`.
    #[inline(always)]
    fn with_type<K: TNormTask<T>>(&self, task: K) -> K::Output {
        task.run(*self)
    }
}

/// Work generic over a t-norm, for [`TNorm::with_type`].
pub trait TNormTask<T> {
    /// What the task gives.
    type Output;
    /// Runs the task with `and`.
    fn run<A: TNorm<T>>(self, and: A) -> Self::Output;
}

/// An s-norm: the OR of two membership degrees.
pub trait SNorm<T>: Copy {
    /// `a OR b`.
    fn or(&self, a: T, b: T) -> T;
}

/// Mamdani implication: shapes a consequent's membership `mu` by the rule's strength `w`.
///
/// Implementations must be non-decreasing in `w` and give 0 where `mu` is 0 (both of ours do):
/// the engine relies on the first to merge rules that share a consequent under max
/// aggregation, and on the second for where an implied set is non-zero (the exact centroid).
pub trait Implication<T>: Copy {
    /// The implied membership.
    fn imply(&self, w: T, mu: T) -> T;
    /// Where, as a fraction `t ∈ (0, 1)` of a segment on which μ runs linearly from `mu0` to
    /// `mu1`, the implied membership has a kink, and its value there; `None` if it is linear
    /// there.
    fn kink(&self, w: T, mu0: T, mu1: T) -> Option<(T, T)>;
    /// Whether the exact centroid integrates the implied sets: they are piecewise linear where
    /// μ is, with the kinks [`Implication::kink`] gives (min and product). `false` for the
    /// other t-norms: curved sets (Einstein, Hamacher), jumps (drastic, nilpotent), or kinks
    /// the exact centroid does not track (bounded difference).
    fn piecewise_linear(&self) -> bool;
    /// What this implication makes of a trapezoid of height 1 (a triangle, shoulder or
    /// rectangle too) at strength `w`, if that is a trapezoid again: its top cut at `w`
    /// (min) or every height times `w` (product). The exact centroid then integrates it in
    /// closed form. `None`, the default: vertex by vertex, as any piecewise-linear set.
    #[inline]
    fn trapezoid(&self) -> Option<ImpliedTrapezoid> {
        None
    }
    /// `mu[j] = self.imply(w, mu[j])` for every `j`: for a choice made at run time
    /// ([`ImpMethod`]), one dispatch for a whole run of samples instead of one per sample.
    #[inline]
    fn imply_all(&self, w: T, mu: &mut [T])
    where
        T: Copy,
    {
        for m in mu {
            *m = self.imply(w, *m);
        }
    }
}

/// The implied set of a trapezoid of height 1 ([`Implication::trapezoid`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ImpliedTrapezoid {
    /// The top cut at the strength (min).
    Clipped,
    /// Every height times the strength (product).
    Scaled,
}

/// How an aggregated set behaves between the kinks of its members (for the exact centroid).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AggShape {
    /// The upper envelope (max): piecewise linear, with kinks where members cross.
    Envelope,
    /// A linear combination (sum): linear wherever every member is.
    Linear,
    /// A polynomial in the members (probabilistic sum): degree = number of members.
    Polynomial,
    /// Neither (fuzzylite's and Octave's other s-norms: Einstein, Hamacher, bounded, drastic,
    /// nilpotent, normalized): no exact centroid, only the sampled defuzzifiers.
    General,
}

/// Mamdani aggregation of the implied sets of several rules.
pub trait Aggregation<T>: Copy {
    /// Combines the running aggregate `acc` with one more implied membership `mu`.
    fn aggregate(&self, acc: T, mu: T) -> T;
    /// The shape class of the result.
    fn shape(&self) -> AggShape;
    /// `acc[j] = self.aggregate(acc[j], mu[j])` for every `j` (see
    /// [`Implication::imply_all`]).
    #[inline]
    fn aggregate_all(&self, acc: &mut [T], mu: &[T])
    where
        T: Copy,
    {
        for (a, &m) in acc.iter_mut().zip(mu) {
            *a = self.aggregate(*a, m);
        }
    }
}

/// Minimum: AND (t-norm) and clipping implication.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Min;
/// Algebraic product: AND (t-norm) and scaling implication.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Product;
/// Maximum: OR (s-norm) and aggregation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Max;
/// Probabilistic OR `a + b − ab`: OR (s-norm) and aggregation (MATLAB `probor`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ProbOr;
/// Bounded sum `min(1, a + b)`: OR (s-norm).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BoundedSum;
/// Plain sum, not clipped (MATLAB's `sum` aggregation): aggregation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Sum;

/// Einstein product `ab / (2 − (a + b − ab))`: AND (t-norm; Octave's `einstein_product`,
/// fuzzylite's `EinsteinProduct`). Between the product and the drastic product.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct EinsteinProduct;
/// Einstein sum `(a + b) / (1 + ab)`: OR (s-norm; Octave's `einstein_sum`, fuzzylite's
/// `EinsteinSum`). Between the probabilistic OR and the bounded sum.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct EinsteinSum;

/// Hamacher product `ab / (a + b − ab)` (0 when a = b = 0): AND (t-norm; Octave's and
/// fuzzylite's `hamacher_product`, `HamacherProduct.cpp`). Between the Einstein product and
/// the product.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct HamacherProduct;
/// Hamacher sum `(a + b − 2ab) / (1 − ab)` (1 when ab = 1): OR (s-norm; `hamacher_sum`,
/// `HamacherSum.cpp`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct HamacherSum;
/// Bounded difference (Łukasiewicz t-norm) `max(0, a + b − 1)`: AND (t-norm; fuzzylite's
/// `BoundedDifference`, `.fis` `bounded_difference`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BoundedDifference;
/// Drastic product: `min(a, b)` if `max(a, b) = 1`, else 0 (the smallest t-norm; fuzzylite's
/// `DrasticProduct`, `.fis` `drastic_product`). fuzzylite compares with 1 within its tolerance
/// of 1e-6; this is the exact definition.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DrasticProduct;
/// Drastic sum: `max(a, b)` if `min(a, b) = 0`, else 1 (the largest s-norm; `DrasticSum`,
/// `drastic_sum`; exact, as [`DrasticProduct`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DrasticSum;
/// Nilpotent minimum: `min(a, b)` if `a + b > 1`, else 0 (fuzzylite's `NilpotentMinimum`,
/// `.fis` `nilpotent_minimum`; exact, as [`DrasticProduct`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct NilpotentMinimum;
/// Nilpotent maximum: `max(a, b)` if `a + b < 1`, else 1 (`NilpotentMaximum`,
/// `nilpotent_maximum`; exact).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct NilpotentMaximum;
/// Normalized sum `(a + b) / max(1, a + b)`: OR (fuzzylite's `NormalizedSum`, `.fis`
/// `normalized_sum`). On two degrees it is the bounded sum `min(1, a + b)`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct NormalizedSum;

impl<T: Real> TNorm<T> for HamacherProduct {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        // 1 is neutral exactly (the engine folds AND from 1; the formula may round).
        if a >= T::ONE {
            return b;
        }
        if b >= T::ONE {
            return a;
        }
        let d = a + b - a * b;
        // d = 0 only for a = b = 0 (on degrees).
        if d > T::ZERO { a * b / d } else { T::ZERO }
    }
}
impl<T: Real> SNorm<T> for HamacherSum {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        // 1 absorbs exactly (the formula would be 1 only up to rounding).
        if a.max(b) >= T::ONE {
            return T::ONE;
        }
        // 0 is neutral exactly.
        if a.min(b) <= T::ZERO {
            return a.max(b);
        }
        // In the dual form 1 − (1 − a)(1 − b) / (1 − ab), with 1 − ab = u + v − uv: the
        // quotient of the formula above divides by 1 − ab, which cancels for a, b near 1
        // (its associativity was 1e-12 off there); symmetric in a and b, so exactly
        // commutative.
        let (u, v) = (T::ONE - a, T::ONE - b);
        let uv = u * v;
        T::ONE - uv / (u + v - uv)
    }
}
impl<T: Real> TNorm<T> for BoundedDifference {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        // 1 is neutral exactly (the engine folds AND from 1; a + 1 − 1 may round).
        if a >= T::ONE {
            b
        } else if b >= T::ONE {
            a
        } else {
            (a + b - T::ONE).max(T::ZERO)
        }
    }
}
impl<T: Real> TNorm<T> for DrasticProduct {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        if a.max(b) >= T::ONE {
            a.min(b)
        } else {
            T::ZERO
        }
    }
}
impl<T: Real> SNorm<T> for DrasticSum {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        if a.min(b) <= T::ZERO {
            a.max(b)
        } else {
            T::ONE
        }
    }
}
impl<T: Real> TNorm<T> for NilpotentMinimum {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        // 1 is neutral exactly: the engine folds AND from 1, and 1 + b > 1 is false for a b
        // below the rounding step (a Gaussian tail would otherwise not fire).
        if a >= T::ONE {
            b
        } else if b >= T::ONE || a + b > T::ONE {
            a.min(b)
        } else {
            T::ZERO
        }
    }
}
impl<T: Real> SNorm<T> for NilpotentMaximum {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        if a + b < T::ONE { a.max(b) } else { T::ONE }
    }
}
impl<T: Real> SNorm<T> for NormalizedSum {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        let s = a + b;
        s / s.max(T::ONE)
    }
}

impl<T: Real> TNorm<T> for EinsteinProduct {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        // For degrees in [0, 1] the denominator is in [1, 2]: never 0.
        let ab = a * b;
        ab / (T::ONE + T::ONE - (a + b - ab))
    }
}
impl<T: Real> SNorm<T> for EinsteinSum {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        (a + b) / (T::ONE + a * b)
    }
}

impl<T: Real> TNorm<T> for Min {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        a.min(b)
    }
}
impl<T: Real> TNorm<T> for Product {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        a * b
    }
}
impl<T: Real> SNorm<T> for Max {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        a.max(b)
    }
}
impl<T: Real> SNorm<T> for ProbOr {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        a + b - a * b
    }
}
impl<T: Real> SNorm<T> for BoundedSum {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        (a + b).min(T::ONE)
    }
}

impl<T: Real> Implication<T> for Min {
    fn piecewise_linear(&self) -> bool {
        true
    }
    #[inline]
    fn trapezoid(&self) -> Option<ImpliedTrapezoid> {
        Some(ImpliedTrapezoid::Clipped)
    }
    #[inline]
    fn imply(&self, w: T, mu: T) -> T {
        w.min(mu)
    }
    #[inline]
    fn kink(&self, w: T, mu0: T, mu1: T) -> Option<(T, T)> {
        let (d0, d1) = (mu0 - w, mu1 - w);
        if (d0 < T::ZERO && d1 > T::ZERO) || (d0 > T::ZERO && d1 < T::ZERO) {
            // μ crosses w: the clip point, at height w.
            Some((d0 / (d0 - d1), w))
        } else {
            None
        }
    }
}
impl<T: Real> Implication<T> for Product {
    fn piecewise_linear(&self) -> bool {
        true
    }
    #[inline]
    fn trapezoid(&self) -> Option<ImpliedTrapezoid> {
        Some(ImpliedTrapezoid::Scaled)
    }
    #[inline]
    fn imply(&self, w: T, mu: T) -> T {
        w * mu
    }
    #[inline]
    fn kink(&self, _: T, _: T, _: T) -> Option<(T, T)> {
        None
    }
}

impl<T: Real> Aggregation<T> for Max {
    #[inline]
    fn aggregate(&self, acc: T, mu: T) -> T {
        acc.max(mu)
    }
    #[inline]
    fn shape(&self) -> AggShape {
        AggShape::Envelope
    }
}
impl<T: Real> Aggregation<T> for Sum {
    #[inline]
    fn aggregate(&self, acc: T, mu: T) -> T {
        acc + mu
    }
    #[inline]
    fn shape(&self) -> AggShape {
        AggShape::Linear
    }
}
impl<T: Real> Aggregation<T> for ProbOr {
    #[inline]
    fn aggregate(&self, acc: T, mu: T) -> T {
        acc + mu - acc * mu
    }
    #[inline]
    fn shape(&self) -> AggShape {
        AggShape::Polynomial
    }
}

/// The other t-norms imply with `t(w, μ)`: sets the exact centroid does not integrate
/// ([`Implication::piecewise_linear`]).
macro_rules! curved_implication {
    ($($t:ident),*) => {$(
        impl<T: Real> Implication<T> for $t {
            #[inline]
            fn imply(&self, w: T, mu: T) -> T {
                self.and(w, mu)
            }
            #[inline]
            fn kink(&self, _: T, _: T, _: T) -> Option<(T, T)> {
                None
            }
            fn piecewise_linear(&self) -> bool {
                false
            }
        }
    )*};
}
curved_implication!(
    EinsteinProduct,
    HamacherProduct,
    BoundedDifference,
    DrasticProduct,
    NilpotentMinimum
);

/// The other s-norms aggregate pairwise, rule by rule: [`AggShape::General`].
macro_rules! general_aggregation {
    ($($t:ident),*) => {$(
        impl<T: Real> Aggregation<T> for $t {
            #[inline]
            fn aggregate(&self, acc: T, mu: T) -> T {
                self.or(acc, mu)
            }
            #[inline]
            fn shape(&self) -> AggShape {
                AggShape::General
            }
        }
    )*};
}
general_aggregation!(
    BoundedSum,
    EinsteinSum,
    HamacherSum,
    DrasticSum,
    NilpotentMaximum,
    NormalizedSum
);

/// AND chosen at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum AndMethod {
    /// [`Min`].
    Min,
    /// [`Product`].
    Product,
    /// [`EinsteinProduct`].
    EinsteinProduct,
    /// [`HamacherProduct`].
    HamacherProduct,
    /// [`BoundedDifference`].
    BoundedDifference,
    /// [`DrasticProduct`].
    DrasticProduct,
    /// [`NilpotentMinimum`].
    NilpotentMinimum,
}
/// OR chosen at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum OrMethod {
    /// [`Max`].
    Max,
    /// [`ProbOr`].
    ProbOr,
    /// [`BoundedSum`].
    BoundedSum,
    /// [`EinsteinSum`].
    EinsteinSum,
    /// [`HamacherSum`].
    HamacherSum,
    /// [`DrasticSum`].
    DrasticSum,
    /// [`NilpotentMaximum`].
    NilpotentMaximum,
    /// [`NormalizedSum`].
    NormalizedSum,
}
/// Implication chosen at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
///
/// The other t-norms (fuzzylite's and Octave's) imply with `t(w, μ)`; the exact centroid
/// does not integrate their implied sets (curved or with jumps): a `.fis` or FLL system with
/// one is refused [`Defuzz::ExactCentroid`](crate::Defuzz::ExactCentroid), and an engine
/// assembled by hand with one and the exact centroid uses a 1001-point sampled centroid.
pub enum ImpMethod {
    /// [`Min`] (clip).
    Min,
    /// [`Product`] (scale).
    Product,
    /// [`EinsteinProduct`].
    EinsteinProduct,
    /// [`HamacherProduct`].
    HamacherProduct,
    /// [`BoundedDifference`].
    BoundedDifference,
    /// [`DrasticProduct`].
    DrasticProduct,
    /// [`NilpotentMinimum`].
    NilpotentMinimum,
}
/// Aggregation chosen at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
///
/// The other s-norms (fuzzylite's and Octave's) aggregate pairwise, rule by rule;
/// [`AggShape::General`]: no exact centroid (see [`ImpMethod`]).
pub enum AggMethod {
    /// [`Max`].
    Max,
    /// [`Sum`].
    Sum,
    /// [`ProbOr`].
    ProbOr,
    /// [`BoundedSum`].
    BoundedSum,
    /// [`EinsteinSum`].
    EinsteinSum,
    /// [`HamacherSum`].
    HamacherSum,
    /// [`DrasticSum`].
    DrasticSum,
    /// [`NilpotentMaximum`].
    NilpotentMaximum,
    /// [`NormalizedSum`].
    NormalizedSum,
}

impl<T: Real> TNorm<T> for AndMethod {
    #[inline]
    fn and(&self, a: T, b: T) -> T {
        match self {
            Self::Min => Min.and(a, b),
            Self::Product => Product.and(a, b),
            Self::EinsteinProduct => EinsteinProduct.and(a, b),
            Self::HamacherProduct => HamacherProduct.and(a, b),
            Self::BoundedDifference => BoundedDifference.and(a, b),
            Self::DrasticProduct => DrasticProduct.and(a, b),
            Self::NilpotentMinimum => NilpotentMinimum.and(a, b),
        }
    }
    #[inline]
    fn with_type<K: TNormTask<T>>(&self, task: K) -> K::Output {
        match self {
            Self::Min => task.run(Min),
            Self::Product => task.run(Product),
            Self::EinsteinProduct => task.run(EinsteinProduct),
            Self::HamacherProduct => task.run(HamacherProduct),
            Self::BoundedDifference => task.run(BoundedDifference),
            Self::DrasticProduct => task.run(DrasticProduct),
            Self::NilpotentMinimum => task.run(NilpotentMinimum),
        }
    }
}
impl<T: Real> SNorm<T> for OrMethod {
    #[inline]
    fn or(&self, a: T, b: T) -> T {
        match self {
            Self::Max => Max.or(a, b),
            Self::ProbOr => ProbOr.or(a, b),
            Self::BoundedSum => BoundedSum.or(a, b),
            Self::EinsteinSum => EinsteinSum.or(a, b),
            Self::HamacherSum => HamacherSum.or(a, b),
            Self::DrasticSum => DrasticSum.or(a, b),
            Self::NilpotentMaximum => NilpotentMaximum.or(a, b),
            Self::NormalizedSum => NormalizedSum.or(a, b),
        }
    }
}
impl<T: Real> Implication<T> for ImpMethod {
    #[inline]
    fn imply(&self, w: T, mu: T) -> T {
        match self {
            Self::Min => Min.imply(w, mu),
            Self::Product => Product.imply(w, mu),
            Self::EinsteinProduct => EinsteinProduct.imply(w, mu),
            Self::HamacherProduct => HamacherProduct.imply(w, mu),
            Self::BoundedDifference => BoundedDifference.imply(w, mu),
            Self::DrasticProduct => DrasticProduct.imply(w, mu),
            Self::NilpotentMinimum => NilpotentMinimum.imply(w, mu),
        }
    }
    #[inline]
    fn kink(&self, w: T, mu0: T, mu1: T) -> Option<(T, T)> {
        match self {
            Self::Min => Implication::kink(&Min, w, mu0, mu1),
            Self::Product => Implication::kink(&Product, w, mu0, mu1),
            // Curved (no exact centroid: `piecewise_linear`).
            _ => None,
        }
    }
    fn piecewise_linear(&self) -> bool {
        matches!(self, Self::Min | Self::Product)
    }
    #[inline]
    fn trapezoid(&self) -> Option<ImpliedTrapezoid> {
        match self {
            Self::Min => Some(ImpliedTrapezoid::Clipped),
            Self::Product => Some(ImpliedTrapezoid::Scaled),
            _ => None,
        }
    }
    #[inline]
    fn imply_all(&self, w: T, mu: &mut [T]) {
        match self {
            Self::Min => Min.imply_all(w, mu),
            Self::Product => Product.imply_all(w, mu),
            Self::EinsteinProduct => EinsteinProduct.imply_all(w, mu),
            Self::HamacherProduct => HamacherProduct.imply_all(w, mu),
            Self::BoundedDifference => BoundedDifference.imply_all(w, mu),
            Self::DrasticProduct => DrasticProduct.imply_all(w, mu),
            Self::NilpotentMinimum => NilpotentMinimum.imply_all(w, mu),
        }
    }
}
impl<T: Real> Aggregation<T> for AggMethod {
    #[inline]
    fn aggregate(&self, acc: T, mu: T) -> T {
        match self {
            Self::Max => Max.aggregate(acc, mu),
            Self::Sum => Sum.aggregate(acc, mu),
            Self::ProbOr => ProbOr.aggregate(acc, mu),
            Self::BoundedSum => BoundedSum.aggregate(acc, mu),
            Self::EinsteinSum => EinsteinSum.aggregate(acc, mu),
            Self::HamacherSum => HamacherSum.aggregate(acc, mu),
            Self::DrasticSum => DrasticSum.aggregate(acc, mu),
            Self::NilpotentMaximum => NilpotentMaximum.aggregate(acc, mu),
            Self::NormalizedSum => NormalizedSum.aggregate(acc, mu),
        }
    }
    #[inline]
    fn shape(&self) -> AggShape {
        match self {
            Self::Max => AggShape::Envelope,
            Self::Sum => AggShape::Linear,
            Self::ProbOr => AggShape::Polynomial,
            _ => AggShape::General,
        }
    }
    #[inline]
    fn aggregate_all(&self, acc: &mut [T], mu: &[T]) {
        match self {
            Self::Max => Max.aggregate_all(acc, mu),
            Self::Sum => Sum.aggregate_all(acc, mu),
            Self::ProbOr => ProbOr.aggregate_all(acc, mu),
            Self::BoundedSum => BoundedSum.aggregate_all(acc, mu),
            Self::EinsteinSum => EinsteinSum.aggregate_all(acc, mu),
            Self::HamacherSum => HamacherSum.aggregate_all(acc, mu),
            Self::DrasticSum => DrasticSum.aggregate_all(acc, mu),
            Self::NilpotentMaximum => NilpotentMaximum.aggregate_all(acc, mu),
            Self::NormalizedSum => NormalizedSum.aggregate_all(acc, mu),
        }
    }
}

/// The Mamdani operator set: AND `A`, OR `O`, implication `I`, aggregation `G`, defaulting
/// to MATLAB's `mamfis` (min, max, min, max). With zero-sized operators it is zero-sized.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Ops<A = Min, O = Max, I = Min, G = Max> {
    /// AND ([`TNorm`]).
    pub and: A,
    /// OR ([`SNorm`]).
    pub or: O,
    /// Implication ([`Implication`]).
    pub imp: I,
    /// Aggregation ([`Aggregation`]).
    pub agg: G,
}

impl Ops {
    /// min AND, max OR, min implication, max aggregation: MATLAB's `mamfis` defaults.
    pub const MIN_MAX: Self = Self {
        and: Min,
        or: Max,
        imp: Min,
        agg: Max,
    };
}

/// The operators of a rule base without implication (a Sugeno engine): AND `A` and OR `O`,
/// defaulting to MATLAB's `sugfis` (product, probabilistic OR).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct AndOr<A = Product, O = ProbOr> {
    /// AND ([`TNorm`]).
    pub and: A,
    /// OR ([`SNorm`]).
    pub or: O,
}

impl AndOr {
    /// Product AND, probabilistic OR: MATLAB's `sugfis` defaults.
    pub const PRODUCT_PROBOR: Self = Self {
        and: Product,
        or: ProbOr,
    };
}

/// What a rule base needs of its operator set: the AND and OR of antecedents.
pub trait RuleOps<T>: Copy {
    /// The AND.
    type And: TNorm<T>;
    /// The OR.
    type Or: SNorm<T>;
    /// The AND operator.
    fn and(&self) -> &Self::And;
    /// The OR operator.
    fn or(&self) -> &Self::Or;
}

/// What a Mamdani engine needs of its operator set: [`RuleOps`] plus implication and
/// aggregation.
pub trait MamdaniOps<T>: RuleOps<T> {
    /// The implication.
    type Imp: Implication<T>;
    /// The aggregation.
    type Agg: Aggregation<T>;
    /// The implication operator.
    fn imp(&self) -> &Self::Imp;
    /// The aggregation operator.
    fn agg(&self) -> &Self::Agg;
}

/// The accessors of an operator set's fields, `name: Type` each.
macro_rules! fields {
    ($($name:ident: $ty:ident),*) => {
        $(
            #[inline]
            fn $name(&self) -> &$ty {
                &self.$name
            }
        )*
    };
}

impl<T, A: TNorm<T>, O: SNorm<T>, I: Copy, G: Copy> RuleOps<T> for Ops<A, O, I, G> {
    type And = A;
    type Or = O;
    fields!(and: A, or: O);
}

impl<T, A: TNorm<T>, O: SNorm<T>, I: Implication<T>, G: Aggregation<T>> MamdaniOps<T>
    for Ops<A, O, I, G>
{
    type Imp = I;
    type Agg = G;
    fields!(imp: I, agg: G);
}

impl<T, A: TNorm<T>, O: SNorm<T>> RuleOps<T> for AndOr<A, O> {
    type And = A;
    type Or = O;
    fields!(and: A, or: O);
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;

    /// The branches of the norms that switch on a sum: below, at and above 1, and a tail
    /// below the rounding step of 1 (each case one a wrong comparison or sum would change).
    #[test]
    fn thresholds_of_the_nilpotent_and_bounded_norms() {
        assert_eq!(BoundedDifference.and(0.75f64, 0.5), 0.25);
        assert_eq!(BoundedDifference.and(0.25f64, 0.5), 0.0);
        assert_eq!(NilpotentMinimum.and(0.75f64, 0.5), 0.5);
        assert_eq!(NilpotentMinimum.and(0.5f64, 0.5), 0.0);
        assert_eq!(NilpotentMinimum.and(0.25f64, 0.5), 0.0);
        assert_eq!(NilpotentMinimum.and(1e-20f64, 1.0), 1e-20);
        assert_eq!(NilpotentMaximum.or(0.25f64, 0.5), 0.5);
        assert_eq!(NilpotentMaximum.or(0.5f64, 0.5), 1.0);
        assert_eq!(NilpotentMaximum.or(0.75f64, 0.5), 1.0);
        assert_eq!(HamacherProduct.and(0.0f64, 0.0), 0.0);
    }

    /// `with_type` hands the task the t-norm the run-time choice names: the same AND, bit for
    /// bit, on degrees that tell the seven apart.
    #[test]
    fn run_time_and_dispatches_once_to_its_own_norm() {
        struct Table;
        impl TNormTask<f64> for Table {
            type Output = [f64; 6];
            fn run<A: TNorm<f64>>(self, and: A) -> [f64; 6] {
                let pairs = [
                    (0.75, 0.5),
                    (0.25, 0.5),
                    (0.5, 0.5),
                    (1.0, 0.3),
                    (0.9, 0.8),
                    (0.0, 0.7),
                ];
                pairs.map(|(a, b)| and.and(a, b))
            }
        }
        let methods = [
            AndMethod::Min,
            AndMethod::Product,
            AndMethod::EinsteinProduct,
            AndMethod::HamacherProduct,
            AndMethod::BoundedDifference,
            AndMethod::DrasticProduct,
            AndMethod::NilpotentMinimum,
        ];
        let mut tables = [[0.0; 6]; 7];
        for (method, table) in methods.iter().zip(&mut tables) {
            *table = method.with_type(Table);
            let direct = Table.run(*method);
            assert_eq!(
                table.map(f64::to_bits),
                direct.map(f64::to_bits),
                "{method:?}"
            );
        }
        // Seven different tables: each arm runs its own norm, not one of the others.
        for (i, a) in tables.iter().enumerate() {
            for b in &tables[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }

    /// The run-time choice finds the same kinks (where the implied set's polyline bends) as
    /// the operator it names: the exact centroid of a `.fis` model needs them.
    #[test]
    fn run_time_kinks_are_the_operators() {
        for (w, mu0, mu1) in [
            (0.5f64, 0.0, 1.0),
            (0.5, 1.0, 0.0),
            (0.25, 0.5, 1.0),
            (1.0, 0.0, 1.0),
        ] {
            assert_eq!(ImpMethod::Min.kink(w, mu0, mu1), Min.kink(w, mu0, mu1));
            assert_eq!(
                ImpMethod::Product.kink(w, mu0, mu1),
                Product.kink(w, mu0, mu1)
            );
        }
        assert_eq!(ImpMethod::Min.kink(0.5f64, 0.0, 1.0), Some((0.5, 0.5)));
    }

    #[test]
    fn vectors() {
        let (a, b) = (0.25f64, 0.5f64);
        assert_eq!(Min.and(a, b), 0.25);
        assert_eq!(Product.and(a, b), 0.125);
        assert_eq!(Max.or(a, b), 0.5);
        assert_eq!(ProbOr.or(a, b), 0.625);
        assert_eq!(BoundedSum.or(0.75, 0.5), 1.0);
        assert_eq!(Sum.aggregate(0.75, 0.5), 1.25);
        assert_eq!(Min.imply(0.3, 0.8), 0.3);
        assert_eq!(Product.imply(0.5, 0.8), 0.4);
        assert_eq!(Implication::kink(&Min, 0.5, 0.0, 1.0), Some((0.5, 0.5)));
        assert_eq!(Implication::kink(&Min, 0.5, 0.6, 1.0), None);
        assert_eq!(AndMethod::Product.and(a, b), 0.125);
        assert_eq!(OrMethod::ProbOr.or(a, b), 0.625);
        assert_eq!(AggMethod::Sum.aggregate(a, b), 0.75);
        assert_eq!(
            Aggregation::<f64>::shape(&AggMethod::ProbOr),
            AggShape::Polynomial
        );
    }
}
