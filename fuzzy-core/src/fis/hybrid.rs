//! fuzzylite's hybrid engines (feature `hybrid`): [`FisHybrid`].

use crate::bounded::Bounded;
use crate::engine::{Inference, State};
use crate::mf::Mf;
use crate::num::{DefaultMath, Math};
use crate::rule::{Literal, Rule};
use crate::sugeno::{Crisp, SugenoOutput, SugenoTerm};
use crate::variable::{Term, Variable};

use super::{FisMamdani, FisReal, FisSugeno};

/// fuzzylite's hybrid engines (feature `hybrid`): Mamdani and Takagi-Sugeno outputs in one
/// system.
///
/// fuzzylite gives every output its own defuzzifier: integral ones (`Centroid`, …) make an
/// output Mamdani, weighted ones (`WeightedAverage`, `WeightedSum`) Takagi-Sugeno, and an
/// engine with both kinds is "hybrid" (`Engine::Hybrid`; its examples `hybrid/tipper` and
/// `hybrid/ObstacleAvoidance`). A [`FisHybrid`] is two engines over the same inputs: a
/// [`FisMamdani`] for the Mamdani outputs and a [`FisSugeno`] for the Takagi-Sugeno ones, each
/// with the rules that conclude its outputs, in order. Both have every output, so that output
/// `o` is output `o` of each: an output of the other kind is a placeholder there, of its name
/// and range, that no rule concludes. A rule concludes outputs of one kind (fuzzylite's
/// examples put each kind's rules in a block of their own), and its links (feature
/// `chained`) name outputs of that kind.
///
/// Both engines have one AND and one OR (the system's); the Mamdani one also the implication,
/// aggregation and defuzzifier of the Mamdani outputs, the Sugeno one the weighted
/// defuzzifier of the others (which, as in fuzzylite, use neither implication nor
/// aggregation). Inference runs both on the same inputs and takes each output from its
/// engine, each rule's strength from the engine that holds it.
///
/// Read from FLL, FCL or fuzzylite's `Type='hybrid'` `.fis`; built from its two engines with
/// [`FisHybrid::try_new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FisHybrid<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M = DefaultMath,
> {
    mamdani: FisMamdani<T, NI, NO, NT, NR, M>,
    sugeno: FisSugeno<T, NI, NO, NT, NR, M>,
    /// Per output, whether it is Takagi-Sugeno's (its value comes from `sugeno`).
    weighted: [bool; NO],
    /// Every rule, in order (each engine holds those of its kind, in the same order).
    rules: Bounded<Rule<T, NI, NO>, NR>,
    /// Per rule, whether the Sugeno engine holds it.
    in_sugeno: [bool; NR],
}

/// Why two engines do not make a hybrid system ([`FisHybrid::try_new`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum HybridError {
    /// The engines' inputs, input policies, firing floors, operators AND and OR, or
    /// output names differ, they have different numbers of outputs, an engine holds a
    /// rule that is not in the list, or (feature `activation`) an engine's activation is not
    /// `General`.
    Mismatch,
    /// Rule `index` (of the whole system, 0-based) concludes outputs of both kinds, names an
    /// output of the other kind in a link, or no output at all.
    Rule {
        /// The rule's index.
        index: usize,
    },
    /// A formula of Takagi-Sugeno output `output` (feature `function`) reads a Mamdani
    /// output, which the Sugeno engine does not compute.
    Formula {
        /// The output whose term the formula is.
        output: usize,
    },
}

/// Whether both engines fire every rule (feature `activation`: their activation is `General`).
#[cfg_attr(not(feature = "activation"), expect(unused_variables))]
fn same_activation<
    T: FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M,
>(
    m: &FisMamdani<T, NI, NO, NT, NR, M>,
    s: &FisSugeno<T, NI, NO, NT, NR, M>,
) -> bool {
    // (fuzzylite activates each rule block apart; a hybrid system has one of each kind at
    // least, so only `General`, which is the same for any split into blocks.)
    #[cfg(feature = "activation")]
    return matches!(m.base.activation, crate::activation::Activation::General)
        && matches!(s.base.activation, crate::activation::Activation::General);
    #[cfg(not(feature = "activation"))]
    true
}

/// A placeholder for a Takagi-Sugeno output in the Mamdani engine: its name and range (or
/// [0, 1] if the range is empty, which a Mamdani output cannot have), one triangle falling over
/// the range, concluded by no rule.
pub(crate) fn mamdani_placeholder<T: FisReal, const NI: usize, const NT: usize>(
    out: &SugenoOutput<T, NI, NT>,
) -> Variable<T, NT> {
    let (lo, hi) = if out.lo < out.hi {
        (out.lo, out.hi)
    } else {
        (T::ZERO, T::ONE)
    };
    let mut v = Variable::with_terms("", lo, hi, &[Term::new("", Mf::triangle(lo, lo, hi))]);
    v.name = out.name;
    v
}

/// A placeholder for a Mamdani output in the Sugeno engine: its name and range, one constant
/// term (its low end: no rule concludes it).
pub(crate) fn sugeno_placeholder<T: FisReal, const NI: usize, const NT: usize>(
    out: &Variable<T, NT>,
) -> SugenoOutput<T, NI, NT> {
    let constant = SugenoTerm::new("", Crisp::Constant(out.lo));
    let mut s = SugenoOutput::with_terms("", out.lo, out.hi, &[constant]);
    s.name = out.name;
    s
}

/// Whether `rule` concludes a Takagi-Sugeno output (`weighted`), `None` if its conclusions
/// and links are not all of one kind (or it concludes nothing).
pub(crate) fn rule_kind<T, const NI: usize, const NO: usize>(
    rule: &Rule<T, NI, NO>,
    weighted: &[bool; NO],
    n_outputs: usize,
) -> Option<bool> {
    let mut kind = None;
    let named = rule
        .consequent
        .iter()
        .zip(weighted)
        .take(n_outputs)
        .filter(|(l, _)| !matches!(l, Literal::Any));
    for (_, &w) in named {
        match kind {
            Some(k) if k != w => return None,
            _ => kind = Some(w),
        }
    }
    #[cfg(feature = "chained")]
    for (l, &w) in rule.links.iter().zip(weighted).take(n_outputs) {
        if !matches!(l, Literal::Any) && Some(w) != kind {
            return None;
        }
    }
    kind
}

impl<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>
    FisHybrid<T, NI, NO, NT, NR, M>
where
    T: FisReal,
    M: Math<T>,
{
    /// The hybrid system of `rules` (every rule, in order), whose outputs `o` with
    /// `weighted[o]` are `sugeno`'s and the others `mamdani`'s. Each engine must hold, in
    /// order, exactly the rules of `rules` that conclude its outputs; both must have the same
    /// inputs, input policy, firing floor, AND and OR, and outputs of the same names (the
    /// other kind's as placeholders no rule concludes).
    ///
    /// # Errors
    /// [`HybridError`] naming what does not fit.
    pub fn try_new(
        mamdani: FisMamdani<T, NI, NO, NT, NR, M>,
        sugeno: FisSugeno<T, NI, NO, NT, NR, M>,
        weighted: [bool; NO],
        rules: &[Rule<T, NI, NO>],
    ) -> Result<Self, HybridError> {
        let n_out = mamdani.outputs().len();
        let same_outputs = n_out == sugeno.outputs().len()
            && mamdani
                .outputs()
                .iter()
                .zip(sugeno.outputs())
                .all(|(m, s)| m.name == s.name);
        let same = mamdani.inputs() == sugeno.inputs()
            && mamdani.base.input_policy == sugeno.base.input_policy
            && mamdani.base.firing_floor == sugeno.base.firing_floor
            && same_activation(&mamdani, &sugeno)
            && mamdani.ops().and == sugeno.ops().and
            && mamdani.ops().or == sugeno.ops().or
            && same_outputs
            && rules.len() <= NR;
        if !same {
            return Err(HybridError::Mismatch);
        }
        let (mut m_rules, mut s_rules) = (mamdani.rules().iter(), sugeno.rules().iter());
        for (index, rule) in rules.iter().enumerate() {
            let held = match rule_kind(rule, &weighted, n_out) {
                Some(true) => s_rules.next(),
                Some(false) => m_rules.next(),
                None => None,
            };
            if held != Some(rule) {
                return Err(HybridError::Rule { index });
            }
        }
        if m_rules.next().is_some() || s_rules.next().is_some() {
            return Err(HybridError::Mismatch);
        }
        #[cfg(feature = "function")]
        for (output, v) in sugeno.outputs().iter().enumerate() {
            let reads_mamdani = |f: &crate::formula::Formula| {
                f.operands().any(|v| {
                    matches!(v, crate::formula::Operand::Output(j)
                        if weighted.get(usize::from(j)) != Some(&true))
                })
            };
            let bad = v
                .terms()
                .iter()
                .any(|t| matches!(&t.f, crate::Crisp::Function(f) if reads_mamdani(f)));
            if bad && weighted.get(output) == Some(&true) {
                return Err(HybridError::Formula { output });
            }
        }
        let mut all = [Rule::new([Literal::Any; NI], [Literal::Any; NO]); NR];
        let mut in_sugeno = [false; NR];
        for ((slot, s), rule) in all.iter_mut().zip(&mut in_sugeno).zip(rules) {
            *slot = *rule;
            *s = rule_kind(rule, &weighted, n_out) == Some(true);
        }
        Ok(Self {
            mamdani,
            sugeno,
            weighted,
            rules: Bounded::first(all, rules.len()),
            in_sugeno,
        })
    }

    /// The crisp outputs for inputs `x`.
    #[must_use]
    pub fn eval(&self, x: &[T; NI]) -> [T; NO] {
        let (m, s) = (self.mamdani.eval(x), self.sugeno.eval(x));
        core::array::from_fn(|o| if self.weighted[o] { s[o] } else { m[o] })
    }

    /// Outputs, their status and every rule's strength for inputs `x`.
    #[must_use]
    pub fn infer(&self, x: &[T; NI]) -> Inference<T, NO, NR> {
        self.merge(&self.mamdani.infer(x), &self.sugeno.infer(x))
    }

    /// As [`FisHybrid::infer`], holding outputs in `state` for
    /// [`NoFire::Hold`](crate::NoFire::Hold).
    pub fn step(&self, state: &mut State<T, NO>, x: &[T; NI]) -> Inference<T, NO, NR> {
        // Each engine writes every output's slot (placeholders too): each on its own copy; what
        // each holds is the outputs taken from it.
        let (mut sm, mut ss) = (*state, *state);
        let inference = self.merge(
            &self.mamdani.step(&mut sm, x),
            &self.sugeno.step(&mut ss, x),
        );
        state.last = inference.outputs;
        inference
    }

    /// A fresh [`State`]: each output's no-fire value.
    #[must_use]
    pub fn state(&self) -> State<T, NO> {
        let (m, s) = (self.mamdani.state(), self.sugeno.state());
        State {
            last: core::array::from_fn(|o| {
                if self.weighted[o] {
                    s.last[o]
                } else {
                    m.last[o]
                }
            }),
        }
    }

    /// Each output from its engine, each rule's strength from the engine that holds it.
    fn merge(&self, m: &Inference<T, NO, NR>, s: &Inference<T, NO, NR>) -> Inference<T, NO, NR> {
        let pick = |o: usize| if self.weighted[o] { s } else { m };
        let mut out = Inference {
            outputs: core::array::from_fn(|o| pick(o).outputs[o]),
            status: core::array::from_fn(|o| pick(o).status[o]),
            strengths: [T::ZERO; NR],
        };
        let (mut im, mut is) = (0, 0);
        let n = self.rules.as_slice().len();
        for (w, &sugeno) in out.strengths.iter_mut().zip(&self.in_sugeno).take(n) {
            let from = if sugeno {
                is += 1;
                s.strengths.get(is - 1)
            } else {
                im += 1;
                m.strengths.get(im - 1)
            };
            *w = from.copied().unwrap_or(T::ZERO);
        }
        out
    }
}

impl<T: Copy, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>
    FisHybrid<T, NI, NO, NT, NR, M>
{
    /// The engine of the Mamdani outputs (the others are placeholders in it).
    pub const fn mamdani(&self) -> &FisMamdani<T, NI, NO, NT, NR, M> {
        &self.mamdani
    }
    /// The engine of the Takagi-Sugeno outputs (the others are placeholders in it).
    pub const fn sugeno(&self) -> &FisSugeno<T, NI, NO, NT, NR, M> {
        &self.sugeno
    }
    /// Per output, whether it is a Takagi-Sugeno one.
    pub const fn weighted(&self) -> &[bool; NO] {
        &self.weighted
    }
    /// Every rule, in order.
    pub fn rules(&self) -> &[Rule<T, NI, NO>] {
        self.rules.as_slice()
    }
    /// The same system with both engines changed by `f` (options, defuzzifier, floor, shapes:
    /// what keeps the split).
    pub(crate) fn map_engines<E>(
        self,
        f: impl FnOnce(
            FisMamdani<T, NI, NO, NT, NR, M>,
            FisSugeno<T, NI, NO, NT, NR, M>,
        ) -> Result<
            (
                FisMamdani<T, NI, NO, NT, NR, M>,
                FisSugeno<T, NI, NO, NT, NR, M>,
            ),
            E,
        >,
    ) -> Result<Self, E> {
        let (mamdani, sugeno) = f(self.mamdani, self.sugeno)?;
        Ok(Self {
            mamdani,
            sugeno,
            ..self
        })
    }
}
