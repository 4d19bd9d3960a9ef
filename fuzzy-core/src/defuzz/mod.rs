//! Defuzzification of a Mamdani output: exact centroid and MATLAB's sampled methods.
//!
//! The exact centroid integrates the aggregated set analytically: the moments of polylines
//! ([`moments`]), the implied sets as polylines ([`polyline`]), a sum of sets where they
//! overlap only pairwise ([`centroid`]; in closed form for trapezoids that overlap edge to
//! edge) and a general sweep otherwise ([`sweep`]). MATLAB's
//! methods sample the set ([`sampled`]).

mod centroid;
mod moments;
mod polyline;
mod sampled;
mod sweep;
#[cfg(test)]
mod tests;

use crate::variable::Variable;

/// The aggregate of implied sets over an output variable under an implication and an
/// aggregation: what every defuzzifier reads (the sets themselves are each method's argument).
#[derive(Clone, Copy)]
pub(crate) struct Aggregate<'a, T, I, G, const NT: usize> {
    /// The output variable: its range and terms.
    pub(crate) var: &'a Variable<T, NT>,
    /// How a rule's strength shapes its term.
    pub(crate) imp: &'a I,
    /// How the implied sets combine.
    pub(crate) agg: &'a G,
}

/// How a Mamdani output's aggregated set becomes one number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
