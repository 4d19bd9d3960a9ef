//! The Mamdani engine.

use core::marker::PhantomData;

use heapless::Vec;

use crate::bounded::Bounded;
use crate::defuzz::{Aggregate, Defuzz, Implied};
use crate::engine::{
    Inference, InputPolicy, NoFire, RuleBase, State, Status, Strengths, fallback, impl_engine,
    settle,
};
use crate::num::{DefaultMath, Math, NoMath, Real};
use crate::ops::{AggShape, Aggregation, Implication, MamdaniOps, Ops};
use crate::rule::{Literal, Rule};
use crate::variable::Variable;

/// Run-time options of a Mamdani engine.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct Options<T, const NO: usize> {
    /// The defuzzifier of every output.
    pub defuzz: Defuzz,
    /// What to do with inputs outside their range.
    pub inputs: InputPolicy,
    /// Per output, what to do when no rule fires.
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub no_fire: [NoFire<T>; NO],
}

impl<T: Copy, const NO: usize> Options<T, NO> {
    /// `defuzz`, inputs as they are, midpoint when no rule fires.
    pub const fn new(defuzz: Defuzz) -> Self {
        Self {
            defuzz,
            inputs: InputPolicy::AsIs,
            no_fire: [NoFire::Midpoint; NO],
        }
    }
    /// MATLAB `evalfis`: 101-point centroid, inputs not clipped, midpoint when no rule fires.
    pub const fn matlab() -> Self {
        Self::new(Defuzz::MATLAB)
    }
    /// As [`Options::matlab`] but with the exact centroid.
    pub const fn exact() -> Self {
        Self::new(Defuzz::ExactCentroid)
    }
    /// The same options with input policy `p`.
    pub const fn with_inputs(mut self, p: InputPolicy) -> Self {
        self.inputs = p;
        self
    }
    /// The same options with no-fire policy `nf` for output `output` (ignored if out of range).
    pub const fn with_no_fire(mut self, output: usize, nf: NoFire<T>) -> Self {
        if output < NO {
            self.no_fire[output] = nf;
        }
        self
    }
    /// The same options with no-fire policy `nf` for every output.
    pub const fn with_no_fire_all(mut self, nf: NoFire<T>) -> Self {
        self.no_fire = [nf; NO];
        self
    }
}

/// A Mamdani fuzzy inference system with `NI` inputs, `NO` outputs, up to `NT` terms per
/// variable and `NR` rules.
///
/// The operators are one type parameter `P`, an operator set ([`Ops`], by default MATLAB's
/// min/max/min/max), so the hot path is monomorphic; `M` is the math backend for smooth
/// shapes. Build it with
/// `new` (a `const fn`: an invalid `const` engine fails to compile) or `try_new` (an error
/// that names the variable, term or rule and what is wrong); both exist for `f32` and `f64`.
/// After that, [`Mamdani::infer`] and friends are infallible and never panic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mamdani<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    P = Ops,
    M = DefaultMath,
> {
    pub(crate) base: RuleBase<T, NI, NO, NT, NR>,
    pub(crate) outputs: Bounded<Variable<T, NT>, NO>,
    pub(crate) ops: P,
    pub(crate) defuzz: Defuzz,
    pub(crate) no_fire: [NoFire<T>; NO],
    /// Whether every output's terms form a chain (see `config::chained`), set when the
    /// configuration is checked: the exact centroid then never needs its general sweep. One
    /// flag, not one per output, so that the optimiser can fold it for a `const` engine.
    pub(crate) chained: bool,
    /// Whether, besides, every output's terms are trapezoids that overlap edge to edge (see
    /// `config::trapezoids`): the exact centroid is then a sum of closed forms.
    pub(crate) trapezoids: bool,
    pub(crate) math: PhantomData<fn() -> M>,
}

impl<T: Copy, const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Mamdani<T, NI, NO, NT, NR, P, M>
{
    /// Puts the parts together without checking them.
    pub(crate) const fn assemble(
        inputs: Bounded<Variable<T, NT>, NI>,
        outputs: Bounded<Variable<T, NT>, NO>,
        rules: Bounded<Rule<T, NI, NO>, NR>,
        ops: P,
        options: Options<T, NO>,
    ) -> Self {
        Self {
            base: RuleBase {
                inputs,
                rules,
                input_policy: options.inputs,
                smooth: true,
                firing_floor: None,
                #[cfg(feature = "activation")]
                activation: crate::activation::Activation::General,
            },
            outputs,
            ops,
            defuzz: options.defuzz,
            no_fire: options.no_fire,
            chained: false,
            trapezoids: false,
            math: PhantomData,
        }
    }

    /// The input variables.
    pub fn inputs(&self) -> &[Variable<T, NT>] {
        self.base.inputs.as_slice()
    }
    /// The output variables.
    pub fn outputs(&self) -> &[Variable<T, NT>] {
        self.outputs.as_slice()
    }
    /// The rules.
    pub fn rules(&self) -> &[Rule<T, NI, NO>] {
        self.base.rules.as_slice()
    }
    /// The defuzzifier.
    pub const fn defuzz(&self) -> Defuzz {
        self.defuzz
    }
    /// The operator set.
    pub const fn ops(&self) -> &P {
        &self.ops
    }
    /// The input policy.
    pub const fn input_policy(&self) -> InputPolicy {
        self.base.input_policy
    }
    /// The no-fire policy of each output.
    pub const fn no_fire(&self) -> &[NoFire<T>; NO] {
        &self.no_fire
    }
    /// The strength a rule must exceed to fire, if one is set (see
    /// [`Mamdani::try_with_firing_floor`]).
    pub const fn firing_floor(&self) -> Option<T> {
        self.base.firing_floor
    }
    /// Its activation method (feature `activation`; see [`Mamdani::try_with_activation`]).
    #[cfg(feature = "activation")]
    pub const fn activation(&self) -> crate::activation::Activation<T>
    where
        T: Copy,
    {
        self.base.activation
    }
    /// The options the engine runs with.
    pub const fn options(&self) -> Options<T, NO> {
        Options {
            defuzz: self.defuzz,
            inputs: self.base.input_policy,
            no_fire: self.no_fire,
        }
    }
}

impl<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Mamdani<T, NI, NO, NT, NR, P, M>
where
    T: Real,
    P: MamdaniOps<T>,
    M: Math<T>,
{
    /// The crisp outputs for inputs `x` (stateless; [`NoFire::Hold`] gives the midpoint).
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    #[must_use]
    pub fn eval(&self, x: &[T; NI]) -> [T; NO] {
        self.run(x, None, false, &mut Strengths::new()).0
    }

    /// Outputs, their status and every rule's firing strength for inputs `x` (stateless;
    /// [`NoFire::Hold`] gives the midpoint).
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    #[must_use]
    pub fn infer(&self, x: &[T; NI]) -> Inference<T, NO, NR> {
        let mut strengths = Strengths::new();
        let (outputs, status) = self.run(x, None, true, &mut strengths);
        Inference::new(outputs, status, &strengths)
    }

    /// As [`Mamdani::infer`], holding outputs in `state` for [`NoFire::Hold`].
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    pub fn step(&self, state: &mut State<T, NO>, x: &[T; NI]) -> Inference<T, NO, NR> {
        let mut strengths = Strengths::new();
        let (outputs, status) = self.run(x, Some(&state.last), true, &mut strengths);
        state.last = outputs;
        Inference::new(outputs, status, &strengths)
    }

    /// A fresh [`State`]: each output's no-fire value (the midpoint for `Hold`).
    #[must_use]
    pub fn state(&self) -> State<T, NO> {
        let mut last = [T::ZERO; NO];
        for ((v, var), nf) in last.iter_mut().zip(&self.outputs).zip(&self.no_fire) {
            *v = fallback(*nf, var.lo, var.hi, None);
        }
        State { last }
    }

    /// The inference; `with_status: false` (for [`Mamdani::eval`], which drops the status) skips
    /// the scan that tells `NonFinite` from `NoRuleFired` (a call the optimiser cannot remove
    /// by itself: it adds some 90 bytes to a Cortex-M4F firmware that only calls `eval`).
    /// Returns the outputs and their status, and writes the rules' strengths to `strengths`.
    ///
    /// Scratch space is built at run time, not from constants, and written through `&mut`,
    /// not returned: a constant array of empty vectors is written out whole (every capacity)
    /// and a returned one copied whole, which made a model with 9 rules in an engine with
    /// room for 256 cost twice its own (measured, `benches/runtime.rs`).
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    fn run(
        &self,
        x: &[T; NI],
        previous: Option<&[T; NO]>,
        with_status: bool,
        strengths: &mut Strengths<T, NR>,
    ) -> ([T; NO], [Status; NO]) {
        let x = self.base.prepare(x);
        self.base.strengths::<_, _, _, M>(
            self.ops.and(),
            self.ops.or(),
            self.ops.agg(),
            &x,
            strengths,
        );
        let strengths = &*strengths;
        let mut outputs = [T::ZERO; NO];
        let mut status = [Status::NoRuleFired; NO];
        // Under max aggregation, max(imp(w1, μ), imp(w2, μ)) = imp(max(w1, w2), μ): one set per
        // term and output, gathered for all outputs in one pass over the rules.
        // Plain `if` and `matches!` (no `then`, no `PartialEq` call): the optimiser folds a
        // `const` engine's choices at every opt-level, "z" included.
        let envelope = matches!(self.ops.agg().shape(), AggShape::Envelope);
        let mut is: [Vec<T, NT>; NO] = core::array::from_fn(|_| Vec::new());
        let mut not: [Vec<T, NT>; NO] = core::array::from_fn(|_| Vec::new());
        if envelope {
            self.term_strengths(strengths, &mut is, &mut not);
        }
        for o in 0..self.outputs.len() {
            let var = &self.outputs[o];
            let raw = if envelope {
                self.output_per_term(o, &is[o], &not[o])
            } else {
                self.output(o, strengths)
            };
            // A held value (`State::last` is public) that is finite is limited to the range:
            // a Mamdani output never leaves it. `fallback` makes any other the midpoint.
            let held = || {
                let p = previous.map(|p| p[o]);
                p.filter(|p| p.is_finite())
                    .map(|p| p.clamp_to(var.lo, var.hi))
            };
            (outputs[o], status[o]) = settle(
                raw,
                || with_status && self.fired(o, strengths),
                || fallback(self.no_fire[o], var.lo, var.hi, held()),
            );
        }
        (outputs, status)
    }

    /// Whether a rule fired for output `o`: one whose strength in `w` is above 0 and that
    /// concludes a term of `o` (or its complement). Asked only when no value came about.
    ///
    /// Cold and not inlined: one small loop serves every output (inlined for a `const`
    /// engine, it unrolls over the rules and costs some 400 bytes of Cortex-M0 flash).
    #[cold]
    #[inline(never)]
    fn fired(&self, o: usize, w: &[T]) -> bool {
        self.base.rules.iter().zip(w).any(|(rule, &wr)| {
            wr > T::ZERO && !matches!(rule.consequent.get(o), Some(Literal::Any) | None)
        })
    }

    /// Per output and term, the largest strength of the rules that conclude the term (`is`)
    /// or its complement (`not`): one entry per term of each output, written to `is` and `not`
    /// (empty before).
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    fn term_strengths(&self, w: &[T], is: &mut [Vec<T, NT>; NO], not: &mut [Vec<T, NT>; NO]) {
        let zero = T::ZERO;
        for ((is, not), var) in is.iter_mut().zip(not.iter_mut()).zip(&self.outputs) {
            // At most `NT` terms: `resize` always succeeds.
            let _ = is.resize(var.terms().len(), zero);
            let _ = not.resize(var.terms().len(), zero);
        }
        for (rule, &wr) in self.base.rules.iter().zip(w) {
            // Most rules do not fire (a partition's terms overlap only neighbours).
            if wr <= zero {
                continue;
            }
            let consequent = rule.consequent.iter().take(self.outputs.len());
            for ((lit, is), not) in consequent.zip(is.iter_mut()).zip(not.iter_mut()) {
                match *lit {
                    Literal::Is(t) => raise(is, t, wr),
                    Literal::Not(t) => raise(not, t, wr),
                    // fuzzylite's consequent hedges: the rule's strength for this output.
                    #[cfg(feature = "hedges")]
                    Literal::Hedged(t, h) => raise(is, t, h.apply::<T, M>(wr)),
                    Literal::Any => {}
                }
            }
        }
    }

    /// The defuzzified output over `var` whose terms have strengths `is` (and complements
    /// `not`), or `None` if none is non-zero.
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    fn output_per_term(&self, o: usize, is: &[T], not: &[T]) -> Option<T> {
        let var = self.outputs.get(o)?;
        if self.chained && matches!(self.defuzz, Defuzz::ExactCentroid) && self.exact_ops() {
            // No rule negates a term of a chained output: `not` is all zero.
            if self.trapezoids {
                if let Some(shape) = self.ops.imp().trapezoid() {
                    return self.aggregate(var).trapezoid_centroid(shape, is);
                }
            }
            let sets = is.iter().enumerate().filter(|(_, w)| **w > T::ZERO);
            let sets = sets.map(|(term, &w)| Implied {
                term,
                negated: false,
                w,
            });
            return self.aggregate(var).chained_centroid(sets);
        }
        let count = is.iter().chain(not).filter(|&&s| s > T::ZERO).count();
        // Few sets (the usual case): smaller working arrays, measurably faster.
        if count <= SMALL {
            self.defuzz_sets(o, &implied_sets::<T, SMALL>(is, not))
        } else {
            self.defuzz_many(o, is, not)
        }
    }

    /// As `output_per_term` with more than `SMALL` sets. Out of line, as `output`: its
    /// working array has room for `NR` sets, and in the caller's frame it would be probed
    /// page by page on every call (a quarter of an inference of a 9-rule model in an engine
    /// with room for 4096 rules, measured).
    #[inline(never)]
    fn defuzz_many(&self, o: usize, is: &[T], not: &[T]) -> Option<T> {
        self.defuzz_sets(o, &implied_sets::<T, NR>(is, not))
    }

    /// The defuzzified output `o` under sum or probabilistic-sum aggregation (one implied set
    /// per rule), or `None` if no rule contributes to it. Out of line: see `defuzz_many`.
    #[inline(never)]
    fn output(&self, o: usize, w: &[T]) -> Option<T> {
        let zero = T::ZERO;
        let rules = self.base.rules.iter().zip(w);
        let consequent = |rule: &Rule<T, NI, NO>| rule.consequent.get(o).copied();
        // At most one set per rule: `NR` never fills up.
        let mut sets = Vec::<Implied<T>, NR>::new();
        for (rule, &wr) in rules {
            if wr <= zero {
                continue;
            }
            let (term, negated, wr) = match consequent(rule) {
                Some(Literal::Is(t)) => (t, false, wr),
                Some(Literal::Not(t)) => (t, true, wr),
                #[cfg(feature = "hedges")]
                Some(Literal::Hedged(t, h)) => (t, false, h.apply::<T, M>(wr)),
                _ => continue,
            };
            if wr > zero {
                let set = Implied {
                    term: usize::from(term),
                    negated,
                    w: wr,
                };
                if sets.push(set).is_err() {
                    break;
                }
            }
        }
        // Few sets (the usual case): smaller working arrays, measurably faster.
        match Vec::<Implied<T>, SMALL>::from_slice(&sets) {
            Ok(small) => self.defuzz_sets(o, &small),
            Err(_) => self.defuzz_sets(o, &sets),
        }
    }

    /// The defuzzified aggregate of `sets` of output `o`, or `None` if there are none or
    /// their area is zero.
    #[inline]
    fn defuzz_sets<const K: usize>(&self, o: usize, sets: &Vec<Implied<T>, K>) -> Option<T> {
        let var = self.outputs.get(o)?;
        if sets.is_empty() {
            return None;
        }
        let aggregate = self.aggregate(var);
        // Implied or aggregated sets the exact centroid does not integrate: `.fis` and FLL
        // systems are refused it at configuration; an engine assembled by hand samples finely.
        let defuzz = match self.defuzz {
            Defuzz::ExactCentroid if !self.exact_ops() => Defuzz::Centroid { points: 1001 },
            method => method,
        };
        match defuzz {
            Defuzz::ExactCentroid => aggregate.exact_centroid(sets),
            method if self.base.smooth => aggregate.sampled::<M, K>(method, sets),
            method => aggregate.sampled::<NoMath, K>(method, sets),
        }
    }

    /// Whether the implication and aggregation allow the exact centroid (piecewise-linear
    /// implied sets, an aggregation of a shape the exact centroid integrates).
    #[inline]
    pub(crate) fn exact_ops(&self) -> bool {
        self.ops.imp().piecewise_linear() && !matches!(self.ops.agg().shape(), AggShape::General)
    }

    /// The aggregate over output variable `var` under this engine's operators.
    #[inline]
    fn aggregate<'a>(&'a self, var: &'a Variable<T, NT>) -> Aggregate<'a, T, P::Imp, P::Agg, NT> {
        Aggregate {
            var,
            imp: self.ops.imp(),
            agg: self.ops.agg(),
        }
    }
}

impl_engine!(
    [T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M]
    Mamdani<T, NI, NO, NT, NR, P, M>
    where T: Real, P: MamdaniOps<T>, M: Math<T>
);

/// The implied sets of one output under max aggregation: term `t` with strength `is[t]`, and
/// its complement with `not[t]`, for every non-zero strength (the first `K` of them).
#[inline]
fn implied_sets<T: Real, const K: usize>(is: &[T], not: &[T]) -> Vec<Implied<T>, K> {
    let mut sets = Vec::new();
    for (t, (&a, &b)) in is.iter().zip(not).enumerate() {
        for (strength, negated) in [(a, false), (b, true)] {
            if strength > T::ZERO {
                let set = Implied {
                    term: t,
                    negated,
                    w: strength,
                };
                if sets.push(set).is_err() {
                    return sets;
                }
            }
        }
    }
    sets
}

/// The working-array size of the exact centroid when at most this many sets are implied.
const SMALL: usize = 4;

/// `strengths[t] = max(strengths[t], w)`.
#[inline]
fn raise<T: Real>(strengths: &mut [T], t: u8, w: T) {
    if let Some(s) = strengths.get_mut(usize::from(t)) {
        *s = s.max(w);
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;
    #[cfg(feature = "libm")]
    use crate::Connective;
    use crate::mf::Mf;
    use crate::ops::{Max, Min, ProbOr, Product, Sum};
    use crate::variable::Term;
    use crate::{ErrorKind, Place};

    type One<const NR: usize, I = Min, G = Max> = Mamdani<f64, 1, 1, 3, NR, Ops<Min, Max, I, G>>;

    /// One input `x` on [0, 1] with a single term that is 1 everywhere, so rule strengths are
    /// exactly the rule weights; one output on [0, 10] with the terms `out`.
    fn single<const NR: usize, I: Copy, G: Copy>(
        out: [Mf<f64>; 3],
        rules: [(u8, bool, f64); NR],
        ops: Ops<Min, Max, I, G>,
        defuzz: Defuzz,
    ) -> Mamdani<f64, 1, 1, 3, NR, Ops<Min, Max, I, G>> {
        let input =
            Variable::with_terms("x", 0.0, 1.0, &[Term::new("all", Mf::rectangle(-1e9, 1e9))]);
        let output = Variable::new(
            "y",
            0.0,
            10.0,
            [
                Term::new("a", out[0]),
                Term::new("b", out[1]),
                Term::new("c", out[2]),
            ],
        );
        let mut rs = [Rule::new([Literal::Is(0)], [Literal::Any]); NR];
        for (r, (t, neg, w)) in rs.iter_mut().zip(rules) {
            let lit = if neg { Literal::Not(t) } else { Literal::Is(t) };
            *r = Rule::new([Literal::Is(0)], [lit]).with_weight(w);
        }
        Mamdani::<f64, 1, 1, 3, NR, Ops<Min, Max, I, G>>::try_new(
            [input],
            [output],
            rs,
            ops,
            Options::new(defuzz),
        )
        .unwrap()
    }

    const SETS: [Mf<f64>; 3] = [
        Mf::triangle(0.0, 0.0, 3.0),
        Mf::triangle(2.0, 5.0, 8.0),
        Mf::triangle(6.0, 10.0, 10.0),
    ];

    /// The configuration records whether the output's terms are chained; a negated consequent
    /// or terms out of order or overlapping beyond their neighbours clear it, and either way
    /// the exact centroid is the same.
    #[test]
    fn chained_outputs_are_recognised() {
        let ops = Ops::MIN_MAX;
        let exact = Defuzz::ExactCentroid;
        let rules = [(0, false, 0.7), (1, false, 0.4), (2, false, 0.2)];
        assert!(single(SETS, rules, ops, exact).chained);
        let negated = [(0, false, 0.7), (1, true, 0.4), (2, false, 0.2)];
        assert!(!single(SETS, negated, ops, exact).chained);
        let unordered = [SETS[1], SETS[0], SETS[2]];
        assert!(!single(unordered, rules, ops, exact).chained);
        let wide = [SETS[0], SETS[1], Mf::triangle(1.0, 10.0, 10.0)];
        assert!(!single(wide, rules, ops, exact).chained);
        // Shoulders and a trapezoid that touch at a point are still a chain.
        let touching = [
            Mf::left_shoulder(2.0, 4.0),
            Mf::trapezoid(2.0, 4.0, 5.0, 7.0),
            Mf::right_shoulder(4.0, 7.0),
        ];
        assert!(single(touching, rules, ops, exact).chained);
        for (out, chained) in [(SETS, true), (unordered, false), (wide, false)] {
            let e = single(out, rules, ops, exact);
            assert_eq!(e.chained, chained);
            // Triangles overlapping edge to edge: the closed form.
            assert_eq!(e.trapezoids, chained);
            // The sum of sets and the sweep give the same centroid where the flags are
            // cleared by hand.
            let sparse = Mamdani {
                trapezoids: false,
                ..e
            };
            let general = Mamdani {
                chained: false,
                trapezoids: false,
                ..e
            };
            let a = e.eval(&[0.5])[0];
            for b in [sparse.eval(&[0.5])[0], general.eval(&[0.5])[0]] {
                assert!((a - b).abs() < 1e-12, "{a} vs {b}");
            }
        }
        // Chained but overlapping more than edge to edge: the sum of sets, not the closed form.
        let deep = [
            SETS[0],
            Mf::triangle(2.0, 4.0, 8.0),
            Mf::triangle(3.5, 6.0, 10.0),
        ];
        let e = single(deep, rules, ops, exact);
        assert!(e.chained && !e.trapezoids);
        // And under product implication the closed form of scaled sets.
        let product = Ops {
            and: Min,
            or: Max,
            imp: Product,
            agg: Max,
        };
        let e = single(SETS, rules, product, exact);
        let general = Mamdani {
            chained: false,
            trapezoids: false,
            ..e
        };
        assert!(e.trapezoids);
        let (a, b) = (e.eval(&[0.5])[0], general.eval(&[0.5])[0]);
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }

    #[test]
    fn exact_centroid_hand_computed() {
        // A symmetric triangle fully fired: its apex.
        let e: One<1> = single(SETS, [(1, false, 1.0)], Ops::MIN_MAX, Defuzz::ExactCentroid);
        assert!((e.eval(&[0.5])[0] - 5.0).abs() < 1e-12);
        // (0, 0, 3) clipped at 0.5: area 9/8, moment 21/16, centroid 7/6.
        let e: One<1> = single(SETS, [(0, false, 0.5)], Ops::MIN_MAX, Defuzz::ExactCentroid);
        assert!(
            (e.eval(&[0.5])[0] - 7.0 / 6.0).abs() < 1e-12,
            "{}",
            e.eval(&[0.5])[0]
        );
        // Scaled sets summed: the area-weighted mean of the centroids.
        let ops = Ops {
            and: Min,
            or: Max,
            imp: Product,
            agg: Sum,
        };
        let out = [
            Mf::triangle(0.0, 2.0, 4.0),
            Mf::triangle(3.0, 5.0, 7.0),
            SETS[2],
        ];
        let e: One<2, Product, Sum> = single(
            out,
            [(0, false, 0.5), (1, false, 1.0)],
            ops,
            Defuzz::ExactCentroid,
        );
        assert!((e.eval(&[0.5])[0] - 4.0).abs() < 1e-12);
    }

    /// The exact centroid against a fine sampled one, for every operator combination,
    /// negated consequents included (where μ is 0 at both range ends, a sampled centroid
    /// converges as h²).
    #[test]
    fn exact_matches_fine_sampling() {
        let fine = Defuzz::Centroid { points: 60001 };
        let sets = [
            Mf::triangle(1.0, 2.0, 4.0),
            SETS[1],
            Mf::trapezoid(6.0, 8.0, 9.0, 9.5),
        ];
        let rules = [
            (0, false, 0.7),
            (1, false, 0.4),
            (2, false, 0.9),
            (1, false, 0.6),
        ];
        macro_rules! check {
            ($imp:expr, $agg:expr) => {{
                let ops = Ops {
                    and: Min,
                    or: Max,
                    imp: $imp,
                    agg: $agg,
                };
                let a = single(sets, rules, ops, Defuzz::ExactCentroid).eval(&[0.5])[0];
                let b = single(sets, rules, ops, fine).eval(&[0.5])[0];
                assert!((a - b).abs() < 1e-7, "{:?}: exact {a} sampled {b}", ops);
            }};
        }
        check!(Min, Max);
        check!(Min, Sum);
        check!(Min, ProbOr);
        check!(Product, Max);
        check!(Product, Sum);
        check!(Product, ProbOr);
        // A negated consequent is 1 at the range ends: compare with a rectangle-rule error bound.
        let neg = [(1, true, 0.3), (2, false, 0.8)];
        let a = single(sets, neg, Ops::MIN_MAX, Defuzz::ExactCentroid).eval(&[0.5])[0];
        let b = single(sets, neg, Ops::MIN_MAX, fine).eval(&[0.5])[0];
        assert!((a - b).abs() < 1e-4, "exact {a} sampled {b}");
        // Curved implied or aggregated sets have no exact centroid: an engine assembled by
        // hand with one samples 1001 points instead.
        macro_rules! curved {
            ($imp:expr, $agg:expr) => {{
                let ops = Ops {
                    and: Min,
                    or: Max,
                    imp: $imp,
                    agg: $agg,
                };
                let a = single(sets, rules, ops, Defuzz::ExactCentroid).eval(&[0.5])[0];
                let b = single(sets, rules, ops, Defuzz::Centroid { points: 1001 }).eval(&[0.5])[0];
                assert_eq!(a, b, "{:?}", ops);
            }};
        }
        curved!(crate::HamacherProduct, Max);
        curved!(Min, crate::EinsteinSum);
        curved!(crate::ImpMethod::DrasticProduct, crate::AggMethod::Max);
        curved!(crate::ImpMethod::Min, crate::AggMethod::NormalizedSum);
    }

    #[test]
    fn sampled_defuzzifiers_follow_matlab() {
        // Output (2, 5, 8) clipped at 0.5 on [0, 10] with 11 points (x = 0, 1, ..., 10):
        // μ = 0 0 0 1/3 0.5 0.5 0.5 1/3 0 0 0.
        let run = |d| single(SETS, [(1, false, 0.5)], Ops::MIN_MAX, d).eval(&[0.5])[0];
        assert!((run(Defuzz::Centroid { points: 11 }) - 5.0).abs() < 1e-12);
        assert!((run(Defuzz::Bisector { points: 11 }) - 5.0).abs() < 1e-12);
        assert!((run(Defuzz::MeanOfMaximum { points: 11 }) - 5.0).abs() < 1e-12);
        assert!((run(Defuzz::SmallestOfMaximum { points: 11 }) - 4.0).abs() < 1e-12);
        assert!((run(Defuzz::LargestOfMaximum { points: 11 }) - 6.0).abs() < 1e-12);
    }

    /// Under max aggregation more than `SMALL` (4) implied sets of one output (three terms
    /// and two complements here) all count: MATLAB's 101-point centroid of
    /// max over the rules of min(w, μ), computed here sample by sample.
    #[test]
    fn more_sets_than_the_small_working_array() {
        let rules = [
            (0, false, 0.9),
            (1, false, 0.6),
            (2, false, 0.3),
            (0, true, 0.2),
            (1, true, 0.1),
        ];
        // Max, or (`sum`: the per-rule path) the sum.
        let matlab = |agg: fn(f64, f64) -> f64| {
            let (mut total, mut sum) = (0.0, 0.0);
            for i in 0..=100 {
                let x = 0.1 * f64::from(i);
                let mut mu = 0.0f64;
                for (t, negated, w) in rules {
                    let m = SETS[usize::from(t)].eval::<NoMath>(x);
                    mu = agg(mu, w.min(if negated { 1.0 - m } else { m }));
                }
                total += mu;
                sum += mu * x;
            }
            sum / total
        };
        let e: One<5> = single(SETS, rules, Ops::MIN_MAX, Defuzz::MATLAB);
        let (got, want) = (e.eval(&[0.5])[0], matlab(f64::max));
        assert!((got - want).abs() < 1e-12, "max: {got} vs {want}");
        let ops = Ops {
            and: Min,
            or: Max,
            imp: Min,
            agg: Sum,
        };
        let e: One<5, Min, Sum> = single(SETS, rules, ops, Defuzz::MATLAB);
        let (got, want) = (e.eval(&[0.5])[0], matlab(|a, b| a + b));
        assert!((got - want).abs() < 1e-12, "sum: {got} vs {want}");
    }

    /// A smooth output term is sampled with the engine's math backend: MATLAB's 101-point
    /// centroid of min(0.8, gaussmf(x, [1 3])) on [0, 10], computed here sample by sample.
    #[cfg(feature = "libm")]
    #[test]
    fn a_smooth_output_term_is_sampled_with_the_backend() {
        let gauss = Mf::gauss(1.0, 3.0);
        let (mut total, mut sum) = (0.0, 0.0);
        for i in 0..=100 {
            let x = 0.1 * f64::from(i);
            let mu = gauss.eval::<crate::num::Libm>(x).min(0.8);
            total += mu;
            sum += mu * x;
        }
        let want = sum / total;
        let out = [gauss, SETS[1], SETS[2]];
        let e: One<1> = single(out, [(0, false, 0.8)], Ops::MIN_MAX, Defuzz::MATLAB);
        let got = e.infer(&[0.5]);
        assert_eq!(got.status, [Status::Fired]);
        assert!((got.outputs[0] - want).abs() < 1e-12, "{got:?} vs {want}");
        // Slightly right of the centre 3: the left tail is cut at 0.
        assert!(want > 3.0 && want < 3.1, "{want}");
    }

    /// The input term of [`one_rule`] that fires below 0.5.
    const LOW: Mf<f64> = Mf::triangle(0.0, 0.0, 0.5);

    /// One input on [0, 1] whose one term is `input`, one output on [0, 10] whose one term is
    /// `SETS[1]`, one rule between them, min/max operators, `options`.
    fn one_rule(input: Mf<f64>, options: Options<f64, 1>) -> Mamdani<f64, 1, 1, 1, 1> {
        Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [Variable::new("x", 0.0, 1.0, [Term::new("t", input)])],
            [Variable::new("y", 0.0, 10.0, [Term::new("a", SETS[1])])],
            [Rule::new([Literal::Is(0)], [Literal::Is(0)])],
            Ops::MIN_MAX,
            options,
        )
        .unwrap()
    }

    /// An engine with only piecewise-linear shapes evaluates them without its math backend
    /// (`smooth` is cleared when it is checked), with the same results as with it; a smooth
    /// shape anywhere sets the flag.
    #[test]
    fn piecewise_linear_engines_need_no_math() {
        for defuzz in [Defuzz::ExactCentroid, Defuzz::MATLAB] {
            let e = one_rule(LOW, Options::new(defuzz));
            assert!(!e.base.smooth);
            let mut general = e;
            general.base.smooth = true;
            for x in [0.0, 0.1, 0.25, 0.49, 0.7] {
                assert_eq!(e.eval(&[x]), general.eval(&[x]), "{defuzz:?} {x}");
            }
        }
        // A smooth shape needs a math backend (none without the `libm` or `micromath` features).
        if <DefaultMath as Math<f64>>::AVAILABLE {
            let smooth = one_rule(Mf::gauss(0.2, 0.0), Options::new(Defuzz::MATLAB));
            assert!(smooth.base.smooth);
        }
    }

    #[test]
    fn no_fire_policies_and_status() {
        let mk = |nf| one_rule(LOW, Options::exact().with_no_fire(0, nf));
        let e = mk(NoFire::Midpoint);
        let out = e.infer(&[0.9]);
        assert_eq!((out.outputs[0], out.status[0]), (5.0, Status::NoRuleFired));
        assert_eq!(out.strengths, [0.0]);
        assert_eq!(mk(NoFire::Value(0.0)).eval(&[0.9]), [0.0]);
        let e = mk(NoFire::Hold);
        let mut s = e.state();
        assert_eq!(s.last, [5.0]);
        let fired = e.step(&mut s, &[0.2]);
        assert_eq!(fired.status[0], Status::Fired);
        let held = e.step(&mut s, &[0.9]);
        assert_eq!(held.outputs, fired.outputs);
        assert_eq!(held.status[0], Status::NoRuleFired);
        // NaN matches no term: the policy applies, never a NaN output.
        assert_eq!(mk(NoFire::Value(1.5)).eval(&[f64::NAN]), [1.5]);
    }

    /// Under `Hold`, a `State` built through its public field with NaN, ±∞ or a value
    /// outside the output range never comes back out: a finite value is limited to the range,
    /// any other gives the midpoint. A sane held value is kept as it is.
    #[test]
    fn hold_sanitises_a_bad_state() {
        for defuzz in [Defuzz::ExactCentroid, Defuzz::MATLAB] {
            let e = one_rule(LOW, Options::new(defuzz).with_no_fire_all(NoFire::Hold));
            for (held, want) in [
                (f64::NAN, 5.0),
                (f64::INFINITY, 5.0),
                (f64::NEG_INFINITY, 5.0),
                (12.0, 10.0),
                (-1.0, 0.0),
                (3.25, 3.25),
            ] {
                let mut state = State { last: [held] };
                // 0.9: no rule fires, the held value applies.
                let out = e.step(&mut state, &[0.9]);
                assert_eq!(
                    (out.outputs, out.status),
                    ([want], [Status::NoRuleFired]),
                    "{defuzz:?} {held}"
                );
                assert_eq!(state.last, [want], "{defuzz:?} {held}");
            }
        }
    }

    /// A rule whose strength is above 0 fired, whichever defuzzifier runs: a strength of one
    /// subnormal (5e-324) on a narrow set leaves the exact centroid no area (its moments
    /// underflow), so it has no value and says `NonFinite` (0/0), not `NoRuleFired`; the
    /// sampled centroid still sums a non-zero μ and gives a value. `NoRuleFired` only where
    /// no strength is above 0.
    #[test]
    fn a_rule_with_a_subnormal_strength_fired() {
        // Chained (the sum-of-sets path, as the paper's controller) and not (the sweep).
        let narrow = [SETS[0], Mf::triangle(4.9, 5.0, 5.3), SETS[2]];
        let unordered = [narrow[1], SETS[0], SETS[2]];
        let tiny = 5e-324;
        for (out, t, chained) in [(narrow, 1, true), (unordered, 0, false)] {
            let exact: One<1> =
                single(out, [(t, false, tiny)], Ops::MIN_MAX, Defuzz::ExactCentroid);
            assert_eq!(exact.chained, chained);
            let inf = exact.infer(&[0.5]);
            assert_eq!(inf.strengths, [tiny]);
            // The midpoint (the no-fire policy), not a range end.
            assert_eq!((inf.outputs, inf.status), ([5.0], [Status::NonFinite]));
        }
        let narrow = [narrow[1], SETS[0], SETS[2]];
        let sampled: One<1> = single(narrow, [(0, false, tiny)], Ops::MIN_MAX, Defuzz::MATLAB);
        assert_eq!(sampled.infer(&[0.5]).status, [Status::Fired]);
        // A set between the samples has no area at them either (4 points: 0, 3.3, 6.7, 10).
        let coarse = Defuzz::Centroid { points: 4 };
        let e: One<1> = single(narrow, [(0, false, 1.0)], Ops::MIN_MAX, coarse);
        assert_eq!(e.infer(&[0.5]).status, [Status::NonFinite]);
        // Sum aggregation takes the per-rule path: the same rule there.
        let ops = Ops {
            and: Min,
            or: Max,
            imp: Min,
            agg: Sum,
        };
        let e: One<1, Min, Sum> = single(narrow, [(0, false, tiny)], ops, Defuzz::ExactCentroid);
        assert_eq!(e.infer(&[0.5]).status, [Status::NonFinite]);
        // Weight 0: the rule did not fire.
        for d in [Defuzz::ExactCentroid, Defuzz::MATLAB] {
            let e: One<1> = single(narrow, [(0, false, 0.0)], Ops::MIN_MAX, d);
            assert_eq!(e.infer(&[0.5]).status, [Status::NoRuleFired], "{d:?}");
        }
        // The smallest normal strength has an area in both.
        for d in [Defuzz::ExactCentroid, Defuzz::MATLAB] {
            let e: One<1> = single(narrow, [(0, false, f64::MIN_POSITIVE)], Ops::MIN_MAX, d);
            assert_eq!(e.infer(&[0.5]).status, [Status::Fired], "{d:?}");
        }
    }

    /// Two inputs, two outputs, three rules, the first with a negated antecedent.
    fn two_by_two() -> Mamdani<f64, 2, 2, 2, 3> {
        let tri = |a, b, c| Mf::triangle(a, b, c);
        Mamdani::<f64, 2, 2, 2, 3>::try_new(
            [
                Variable::new(
                    "x0",
                    0.0,
                    10.0,
                    [
                        Term::new("low", Mf::left_shoulder(0.0, 10.0)),
                        Term::new("high", Mf::right_shoulder(0.0, 10.0)),
                    ],
                ),
                Variable::new(
                    "x1",
                    -1.0,
                    1.0,
                    [
                        Term::new("neg", Mf::left_shoulder(-1.0, 1.0)),
                        Term::new("pos", Mf::right_shoulder(-1.0, 1.0)),
                    ],
                ),
            ],
            [
                Variable::new(
                    "y0",
                    0.0,
                    30.0,
                    [
                        Term::new("a", tri(0.0, 10.0, 20.0)),
                        Term::new("b", tri(10.0, 20.0, 30.0)),
                    ],
                ),
                Variable::new(
                    "y1",
                    -5.0,
                    5.0,
                    [
                        Term::new("a", tri(-5.0, -2.0, 1.0)),
                        Term::new("b", tri(-1.0, 2.0, 5.0)),
                    ],
                ),
            ],
            [
                Rule::new(
                    [Literal::Not(0), Literal::Any],
                    [Literal::Is(0), Literal::Any],
                ),
                Rule::new(
                    [Literal::Is(0), Literal::Is(1)],
                    [Literal::Is(1), Literal::Is(0)],
                ),
                Rule::new(
                    [Literal::Any, Literal::Is(0)],
                    [Literal::Any, Literal::Is(1)],
                ),
            ],
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap()
    }

    /// A negated antecedent's degree is 1 − μ: "x0 is not low" at 2.5, where low is 0.75.
    #[test]
    fn a_negated_antecedent_is_the_complement() {
        let e = two_by_two();
        // Rule 1: min(low 0.75, pos 0.5); rule 2: neg 0.5.
        assert_eq!(e.infer(&[2.5, 0.0]).strengths, [0.25, 0.5, 0.5]);
        assert_eq!(e.infer(&[10.0, 0.0]).strengths, [1.0, 0.0, 0.5]);
    }

    /// A reference to an engine is an engine ([`Engine`] for `&E`) that answers as the engine
    /// itself: its counts, its variables' ranges (`None` past the last), and its results.
    #[test]
    #[expect(
        clippy::needless_borrows_for_generic_args,
        reason = "the implementation for references is what is checked"
    )]
    fn a_reference_is_the_same_engine() {
        type Ranges = [Option<(f64, f64)>; 3];
        fn describe<E: crate::Engine<2, 2, Num = f64>>(
            e: E,
        ) -> (usize, usize, usize, Ranges, Ranges) {
            (
                e.input_count(),
                e.output_count(),
                e.rule_count(),
                core::array::from_fn(|i| e.input_range(i)),
                core::array::from_fn(|o| e.output_range(o)),
            )
        }
        fn results<E: crate::Engine<2, 2, Num = f64>>(
            e: E,
            x: [f64; 2],
        ) -> ([f64; 2], E::Inference) {
            let mut state = e.state();
            (e.eval(&x), e.step(&mut state, &x))
        }
        let e = two_by_two();
        let want = (
            2,
            2,
            3,
            [Some((0.0, 10.0)), Some((-1.0, 1.0)), None],
            [Some((0.0, 30.0)), Some((-5.0, 5.0)), None],
        );
        assert_eq!(describe(&e), want);
        assert_eq!(describe(&&e), want);
        let x = [2.5, 0.0];
        let (eval, step) = results(&e, x);
        assert_eq!(eval, e.eval(&x));
        assert_eq!(step, e.infer(&x));
    }

    /// `Options::with_no_fire` sets one output's policy and ignores an output past the last.
    #[test]
    fn with_no_fire_ignores_an_output_out_of_range() {
        let o = Options::<f64, 2>::exact().with_no_fire(1, NoFire::Hold);
        assert_eq!(o.no_fire, [NoFire::Midpoint, NoFire::Hold]);
        let o = o.with_no_fire(2, NoFire::Value(1.0));
        assert_eq!(o.no_fire, [NoFire::Midpoint, NoFire::Hold]);
    }

    #[test]
    fn input_policy_clamp() {
        let e = |p| one_rule(Mf::triangle(0.5, 1.0, 1.5), Options::exact().with_inputs(p));
        // 1.4 is outside the range: MATLAB evaluates it as is (μ = 0.2), Clamp uses 1.0 (μ = 1).
        assert!((e(InputPolicy::AsIs).infer(&[1.4]).strengths[0] - 0.2).abs() < 1e-12);
        assert_eq!(e(InputPolicy::Clamp).infer(&[1.4]).strengths[0], 1.0);
        assert_eq!(
            e(InputPolicy::Clamp).infer(&[f64::INFINITY]).strengths[0],
            1.0
        );
    }

    /// MATLAB's tipper (`mamdani/matlab/tipper.fis`): OR rules, don't care, gaussmf inputs.
    /// `evalfis` documentation values: 7.0169, 14.4585, 20.3414.
    #[cfg(feature = "libm")]
    #[test]
    fn matlab_tipper_documentation_values() {
        let service = Variable::new(
            "service",
            0.0,
            10.0,
            [
                Term::new("poor", Mf::gauss(1.5, 0.0)),
                Term::new("good", Mf::gauss(1.5, 5.0)),
                Term::new("excellent", Mf::gauss(1.5, 10.0)),
            ],
        );
        let food = Variable::with_terms(
            "food",
            0.0,
            10.0,
            &[
                Term::new("rancid", Mf::trapezoid(0.0, 0.0, 1.0, 3.0)),
                Term::new("delicious", Mf::trapezoid(7.0, 9.0, 10.0, 10.0)),
            ],
        );
        let tip = Variable::new(
            "tip",
            0.0,
            30.0,
            [
                Term::new("cheap", Mf::triangle(0.0, 5.0, 10.0)),
                Term::new("average", Mf::triangle(10.0, 15.0, 20.0)),
                Term::new("generous", Mf::triangle(20.0, 25.0, 30.0)),
            ],
        );
        let rules = [
            Rule::new([Literal::Is(0), Literal::Is(0)], [Literal::Is(0)])
                .with_connective(Connective::Or),
            Rule::new([Literal::Is(1), Literal::Any], [Literal::Is(1)]),
            Rule::new([Literal::Is(2), Literal::Is(1)], [Literal::Is(2)])
                .with_connective(Connective::Or),
        ];
        let e = Mamdani::<f64, 2, 1, 3, 3>::try_new(
            [service, food],
            [tip],
            rules,
            Ops::MIN_MAX,
            Options::matlab(),
        )
        .unwrap();
        for (x, want) in [
            ([2.0, 1.0], 7.0169),
            ([4.0, 5.0], 14.4585),
            ([7.0, 8.0], 20.3414),
        ] {
            let got = e.eval(&x)[0];
            assert!((got - want).abs() < 5e-5, "{x:?}: {got}");
        }
    }

    #[test]
    fn errors_name_the_place() {
        let good = Variable::new("x", 0.0, 1.0, [Term::new("t", Mf::triangle(0.0, 0.5, 1.0))]);
        let bad = Variable::new(
            "y",
            0.0,
            10.0,
            [Term::new("oops", Mf::triangle(5.0, 2.0, 8.0))],
        );
        let rules = [Rule::new([Literal::Is(0)], [Literal::Is(0)])];
        let err = Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [good],
            [bad],
            rules,
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap_err();
        assert_eq!(
            err.place,
            Place::Output {
                index: 0,
                term: Some(0)
            }
        );
        assert_eq!(err.kind, ErrorKind::Unordered);
        assert_eq!(err.term.as_str(), "oops");

        let gauss_out = Variable::new("y", 0.0, 10.0, [Term::new("g", Mf::gauss(1.0, 5.0))]);
        let err = Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [good],
            [gauss_out],
            rules,
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap_err();
        let expected = if <crate::DefaultMath as crate::Math<f64>>::AVAILABLE {
            ErrorKind::NotPiecewiseLinear
        } else {
            ErrorKind::NeedsMathBackend
        };
        assert_eq!(err.kind, expected);

        let out = Variable::new("y", 0.0, 10.0, [Term::new("a", SETS[1])]);
        let bad_rule = [Rule::new([Literal::Is(3)], [Literal::Is(0)])];
        let err = Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [good],
            [out],
            bad_rule,
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap_err();
        assert_eq!(
            (err.place, err.kind),
            (Place::Rule { index: 0 }, ErrorKind::NoSuchTerm)
        );

        let heavy = [Rule::new([Literal::Is(0)], [Literal::Is(0)]).with_weight(1.5)];
        let err = Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [good],
            [out],
            heavy,
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap_err();
        assert_eq!(err.kind, ErrorKind::WeightOutOfRange);

        let nan_range = Variable::new(
            "x",
            f64::NAN,
            1.0,
            [Term::new("t", Mf::triangle(0.0, 0.5, 1.0))],
        );
        let err = Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [nan_range],
            [out],
            rules,
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap_err();
        assert_eq!(
            (err.place, err.kind),
            (
                Place::Input {
                    index: 0,
                    term: None
                },
                ErrorKind::NonFinite
            )
        );

        let err = Mamdani::<f64, 1, 1, 1, 1>::try_new(
            [good],
            [out],
            rules,
            Ops::MIN_MAX,
            Options::new(Defuzz::Centroid { points: 1 }),
        )
        .unwrap_err();
        assert_eq!(err.kind, ErrorKind::TooFewPoints);

        let err = Mamdani::<f64, 1, 1, 1, 1, Ops, crate::NoMath>::try_new(
            [Variable::new(
                "x",
                0.0,
                1.0,
                [Term::new("g", Mf::gauss(1.0, 0.0))],
            )],
            [out],
            rules,
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap_err();
        assert_eq!(err.kind, ErrorKind::NeedsMathBackend);
    }

    #[test]
    fn ranges_and_points_the_number_type_cannot_hold() {
        let term = [Term::new("t", Mf::triangle(-1.0, 0.0, 1.0))];
        fn rules<T: crate::Real>() -> [Rule<T, 1, 1>; 1] {
            [Rule::new([Literal::Is(0)], [Literal::Is(0)])]
        }
        // f32: both ends finite, the width is not.
        let wide = Variable::<f32, 1>::with_terms(
            "y",
            -3e38,
            3e38,
            &[Term::new("t", Mf::triangle(-1.0, 0.0, 1.0))],
        );
        let x = Variable::<f32, 1>::with_terms(
            "x",
            -1.0,
            1.0,
            &[Term::new("t", Mf::triangle(-1.0, 0.0, 1.0))],
        );
        let err = Mamdani::<f32, 1, 1, 1, 1>::try_new(
            [x],
            [wide],
            rules(),
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap_err();
        assert_eq!(
            (err.kind, err.place),
            (
                ErrorKind::RangeTooWide,
                Place::Output {
                    index: 0,
                    term: None
                }
            )
        );
        // The same range is fine in f64.
        let wide = Variable::<f64, 1>::with_terms("y", -3e38, 3e38, &term);
        let x = Variable::<f64, 1>::with_terms("x", -1.0, 1.0, &term);
        assert!(
            Mamdani::<f64, 1, 1, 1, 1>::try_new(
                [x],
                [wide],
                rules(),
                Ops::MIN_MAX,
                Options::exact()
            )
            .is_ok()
        );
        #[cfg(feature = "fixed")]
        {
            use crate::Q16;
            let q = |v: f64| Q16::from_f64(v);
            let t = [Term::new("t", Mf::triangle(q(-1.0), q(0.0), q(1.0)))];
            let x = Variable::<Q16, 1>::with_terms("x", q(-1.0), q(1.0), &t);
            let wide = Variable::<Q16, 1>::with_terms("y", q(-20000.0), q(20000.0), &t);
            type E = Mamdani<Q16, 1, 1, 1, 1, Ops, crate::NoMath>;
            let err = E::try_new([x], [wide], rules(), Ops::MIN_MAX, Options::exact()).unwrap_err();
            assert_eq!(err.kind, ErrorKind::RangeTooWide);
            let y = Variable::<Q16, 1>::with_terms("y", q(0.0), q(20000.0), &t);
            let ok = E::try_new(
                [x],
                [y],
                rules(),
                Ops::MIN_MAX,
                Options::new(Defuzz::Centroid { points: 4095 }),
            );
            assert!(ok.is_ok());
            let err = E::try_new(
                [x],
                [y],
                rules(),
                Ops::MIN_MAX,
                Options::new(Defuzz::Centroid { points: 4096 }),
            )
            .unwrap_err();
            assert_eq!(err.kind, ErrorKind::TooManyPoints);
        }
    }
}
