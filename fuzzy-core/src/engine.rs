//! What Mamdani and Sugeno engines share: inputs, rules, policies and the inference result.

use crate::num::{Math, Real};
use crate::ops::{SNorm, TNorm};
use crate::rule::{Connective, Literal, Rule};
use crate::variable::Variable;

/// What the engine does with an input value outside its variable's range.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum InputPolicy {
    /// Use the value as it is, as MATLAB does (shapes are evaluated beyond the range).
    #[default]
    AsIs,
    /// Clamp it to the range first (±∞ become the range ends).
    Clamp,
}

/// What an output becomes when no rule fires for it (or its value would not be finite).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum NoFire<T> {
    /// The midpoint of the output range, as MATLAB does.
    #[default]
    Midpoint,
    /// A fixed value (for example 0: stop the motors).
    Value(T),
    /// The previous output, kept in a [`State`]; the midpoint before the first output.
    Hold,
}

/// How an output value came about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// At least one rule fired for it.
    Fired,
    /// No rule fired: the output's [`NoFire`] policy gave the value.
    NoRuleFired,
    /// The computed value was not finite (a Sugeno consequent overflowed or met a NaN or
    /// infinite input): the [`NoFire`] policy gave the value.
    NonFinite,
}

/// The result of one inference: the outputs, how each came about and every rule's strength.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inference<T, const NO: usize, const NR: usize> {
    /// The crisp outputs (entries past the output count are 0).
    pub outputs: [T; NO],
    /// Per output, whether rules fired.
    pub status: [Status; NO],
    /// Per rule, the firing strength (antecedent degree × weight); entries past the rule count
    /// are 0.
    pub strengths: [T; NR],
}

/// Per-controller memory for [`NoFire::Hold`]: the last outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<T, const NO: usize> {
    /// The outputs of the previous step.
    pub last: [T; NO],
}

/// The inputs and rules of an engine, with the input policy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RuleBase<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize> {
    pub(crate) inputs: [Variable<T, NT>; NI],
    pub(crate) n_inputs: usize,
    pub(crate) rules: [Rule<T, NI, NO>; NR],
    pub(crate) n_rules: usize,
    pub(crate) input_policy: InputPolicy,
}

impl<T: Real, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    RuleBase<T, NI, NO, NT, NR>
{
    /// The inputs after the input policy.
    #[inline]
    pub(crate) fn prepare(&self, x: &[T; NI]) -> [T; NI] {
        let mut out = *x;
        if self.input_policy == InputPolicy::Clamp {
            for (xi, var) in out.iter_mut().zip(&self.inputs) {
                // NaN stays NaN: it matches no term under either policy.
                if !xi.is_nan() {
                    *xi = xi.clamp_to(var.lo, var.hi);
                }
            }
        }
        out
    }

    /// Fuzzifies the prepared inputs `x` and returns every rule's firing strength.
    #[inline]
    pub(crate) fn strengths<A: TNorm<T>, O: SNorm<T>, M: Math<T>>(
        &self,
        and: &A,
        or: &O,
        x: &[T; NI],
    ) -> [T; NR] {
        let mut mu = [[T::ZERO; NT]; NI];
        for ((m, var), &xi) in mu.iter_mut().zip(&self.inputs).zip(x).take(self.n_inputs) {
            *m = var.degrees::<M>(xi);
        }
        let mut w = [T::ZERO; NR];
        let degree = |lit: Literal, mu_i: &[T; NT]| match lit {
            Literal::Any => None,
            Literal::Is(t) => Some(mu_i.get(usize::from(t)).copied().unwrap_or(T::ZERO)),
            Literal::Not(t) => Some(T::ONE - mu_i.get(usize::from(t)).copied().unwrap_or(T::ZERO)),
        };
        for (wr, rule) in w.iter_mut().zip(&self.rules).take(self.n_rules) {
            let literals = rule.antecedent.iter().zip(&mu);
            let acc = match rule.connective {
                Connective::And => literals
                    .filter_map(|(&lit, m)| degree(lit, m))
                    .fold(T::ONE, |acc, d| and.and(acc, d)),
                Connective::Or => literals
                    .filter_map(|(&lit, m)| degree(lit, m))
                    .fold(T::ZERO, |acc, d| or.or(acc, d)),
            };
            // Weights are usually 1: no multiplication then.
            *wr = if rule.weight == T::ONE {
                acc
            } else {
                acc * rule.weight
            };
        }
        w
    }
}

/// The fallback value of an output with range `(lo, hi)` under policy `nf`.
#[inline]
pub(crate) fn fallback<T: Real>(nf: NoFire<T>, lo: T, hi: T, previous: Option<T>) -> T {
    let mid = lo + (hi - lo).half();
    match nf {
        NoFire::Midpoint => mid,
        NoFire::Value(v) => v,
        NoFire::Hold => previous.unwrap_or(mid),
    }
}

/// Turns a raw output (`None`: nothing fired) into a value and a status.
#[inline]
pub(crate) fn settle<T: Real>(raw: Option<T>, fallback: impl FnOnce() -> T) -> (T, Status) {
    match raw {
        Some(v) if v.is_finite() => (v, Status::Fired),
        Some(_) => (fallback(), Status::NonFinite),
        None => (fallback(), Status::NoRuleFired),
    }
}
