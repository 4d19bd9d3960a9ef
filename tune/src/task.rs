//! Tasks (a cost over a built system) and spaces (how a vector becomes a system), and
//! [`tune`], which joins them through the optimiser.
//!
//! The split lets one task score any kind of system: the data-fitting task scores a `.fis`
//! system; a closed-loop task (go-to-goal, later tracking) scores whatever drives the
//! robot, a fuzzy controller built by a [`FisSpace`] or a classical law whose gains come
//! from a [`VectorSpace`], on the same cost and budget.

use crate::TuneError;
use crate::optim::{Bounds, Outcome, Progress, Settings, minimize};
use crate::space::FisSpace;
use fuzzy_core::fis::Fis;

/// A cost to minimise over systems of type `S` (lower is better; +∞ for a system that must
/// not be chosen). Called from several threads at once: it must not depend on call order.
pub trait Task<S>: Sync {
    /// The cost of `system`.
    fn cost(&self, system: &S) -> f64;
}

/// How a bounded vector becomes a system.
pub trait Space: Sync {
    /// What is built.
    type System;
    /// The bounds of the vector.
    fn bounds(&self) -> &Bounds;
    /// The starting vector.
    fn start(&self) -> Vec<f64>;
    /// The system for `x`, or `None` if `x` breaks a hard constraint (infinite cost).
    fn build(&self, x: &[f64]) -> Option<Self::System>;
}

impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize> Space
    for FisSpace<NI, NO, NT, NR>
{
    type System = Fis<f64, NI, NO, NT, NR>;
    fn bounds(&self) -> &Bounds {
        FisSpace::bounds(self)
    }
    fn start(&self) -> Vec<f64> {
        FisSpace::start(self)
    }
    fn build(&self, x: &[f64]) -> Option<Self::System> {
        FisSpace::build(self, x)
    }
}

/// Any bounded vector with a builder: a classical law's gains, for example.
pub struct VectorSpace<F> {
    bounds: Bounds,
    start: Vec<f64>,
    build: F,
}

impl<F> VectorSpace<F> {
    /// The space of `bounds`, starting at `start`, whose systems `build` makes.
    pub fn new(bounds: Bounds, start: Vec<f64>, build: F) -> Self {
        Self {
            bounds,
            start,
            build,
        }
    }
}

impl<S, F: Fn(&[f64]) -> Option<S> + Sync> Space for VectorSpace<F> {
    type System = S;
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn start(&self) -> Vec<f64> {
        self.start.clone()
    }
    fn build(&self, x: &[f64]) -> Option<S> {
        (self.build)(x)
    }
}

/// A tuning result: the best system and how it was found.
#[derive(Clone, Debug)]
pub struct Tuned<S> {
    /// The best system found.
    pub system: S,
    /// Its vector, costs, evaluations and time.
    pub outcome: Outcome,
}

/// Minimises `task`'s cost over `space` with `settings`; `progress` is called once per
/// generation.
///
/// # Errors
/// As [`minimize`]; [`TuneError::Model`] if the best vector cannot be built (only possible
/// if every candidate, the start included, was rejected).
pub fn tune<Sp, T>(
    space: &Sp,
    task: &T,
    settings: &Settings,
    progress: &mut (dyn FnMut(&Progress) + Send),
) -> Result<Tuned<Sp::System>, TuneError>
where
    Sp: Space,
    T: Task<Sp::System>,
{
    let cost = |x: &[f64]| space.build(x).map_or(f64::INFINITY, |s| task.cost(&s));
    let outcome = minimize(cost, space.bounds(), &space.start(), settings, progress)?;
    let system = space.build(&outcome.x).ok_or_else(|| {
        TuneError::Model("every candidate was rejected, the starting system included".into())
    })?;
    Ok(Tuned { system, outcome })
}
