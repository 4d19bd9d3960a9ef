//! The Sugeno (Takagi–Sugeno–Kang) engine, zero- and first-order.

use core::marker::PhantomData;

use crate::bounded::Bounded;
use crate::engine::{
    Inference, InputPolicy, NoFire, RuleBase, State, Status, Strengths, fallback, impl_engine,
    settle,
};
use crate::name::Name;
use crate::num::{DefaultMath, Math, Real};
use crate::ops::{AndOr, RuleOps, Sum};
use crate::rule::{Literal, Rule};
use crate::variable::Variable;

/// A Sugeno rule output: a constant (zero order), linear in the inputs (first order), a
/// monotonic shape inverted at the rule's strength (Tsukamoto inference), or (feature
/// `function`) a formula.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
// (A crate enabling `function` cannot break another's `match`.)
#[non_exhaustive]
pub enum Crisp<T, const NI: usize> {
    /// `z = c`.
    Constant(T),
    /// `z = Σ coeffs[i]·x[i] + offset` (MATLAB's `linear [p₁ … pₙ c]`).
    Linear {
        /// One coefficient per input.
        #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
        coeffs: [T; NI],
        /// The constant term.
        offset: T,
    },
    /// Tsukamoto: `z` is where the monotonic shape has the rule's strength as its degree
    /// ([`Mf::tsukamoto`](crate::Mf::tsukamoto)); fuzzylite's Tsukamoto engine and `.fis`
    /// `Type='tsukamoto'`. The shape must be monotonic ([`Mf::is_monotonic`](crate::Mf::is_monotonic)).
    Tsukamoto(crate::mf::Mf<T>),
    /// fuzzylite's `Function`: `z` is the formula's value for the inputs, the outputs
    /// defuzzified before this one (an engine defuzzifies its outputs in order) and `x` = the
    /// rule's strength, computed in `f64` ([`crate::formula`]). A value that is not finite
    /// makes the output's value not finite: its no-fire policy applies
    /// ([`Status::NonFinite`](crate::Status::NonFinite)).
    #[cfg(feature = "function")]
    Function(crate::formula::Formula),
}

/// A named Sugeno output term.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SugenoTerm<T, const NI: usize> {
    /// The term's name.
    pub name: Name,
    /// Its function of the inputs.
    pub f: Crisp<T, NI>,
}

/// An unnamed constant 0: what a deserialised output's unused slots hold.
impl<T: Default, const NI: usize> Default for SugenoTerm<T, NI> {
    fn default() -> Self {
        Self {
            name: Name::EMPTY,
            f: Crisp::Constant(T::default()),
        }
    }
}

impl<T, const NI: usize> SugenoTerm<T, NI> {
    /// A term.
    ///
    /// # Panics
    /// If `name` is too long (a compile error in a `const`).
    pub const fn new(name: &str, f: Crisp<T, NI>) -> Self {
        Self {
            name: Name::new(name),
            f,
        }
    }
}

/// A Sugeno output: a name, a range (for the no-fire midpoint; outputs are not clipped to it,
/// as in MATLAB) and up to `NT` terms.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// The unused slots of a deserialised `terms` hold `Default` terms.
#[cfg_attr(
    feature = "serde",
    serde(bound(deserialize = "T: serde::Deserialize<'de> + Copy + Default"))
)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SugenoOutput<T, const NI: usize, const NT: usize> {
    pub(crate) name: Name,
    pub(crate) lo: T,
    pub(crate) hi: T,
    pub(crate) terms: Bounded<SugenoTerm<T, NI>, NT>,
}

impl<T: Copy, const NI: usize, const NT: usize> SugenoOutput<T, NI, NT> {
    /// An output with exactly `NT` terms.
    ///
    /// # Panics
    /// If `name` is too long (a compile error in a `const`).
    pub const fn new(name: &str, lo: T, hi: T, terms: [SugenoTerm<T, NI>; NT]) -> Self {
        Self {
            name: Name::new(name),
            lo,
            hi,
            terms: Bounded::full(terms),
        }
    }

    /// An output with `terms.len()` terms (fewer than `NT` is fine; more is reported when the
    /// engine is built).
    ///
    /// # Panics
    /// If `name` is too long (a compile error in a `const`).
    pub const fn with_terms(name: &str, lo: T, hi: T, terms: &[SugenoTerm<T, NI>]) -> Self {
        let filler = SugenoTerm {
            name: Name::EMPTY,
            f: Crisp::Constant(lo),
        };
        Self {
            name: Name::new(name),
            lo,
            hi,
            terms: Bounded::from_slice(terms, filler),
        }
    }

    /// The output's name.
    pub const fn name(&self) -> &Name {
        &self.name
    }
    /// The range `(lo, hi)`.
    pub const fn range(&self) -> (T, T) {
        (self.lo, self.hi)
    }
    /// The terms in use.
    pub const fn terms(&self) -> &[SugenoTerm<T, NI>] {
        self.terms.as_slice()
    }
}

/// How rule outputs combine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum SugenoMethod {
    /// `Σ wᵣ·zᵣ / Σ wᵣ` (MATLAB's `wtaver`, the default).
    #[default]
    WeightedAverage,
    /// `Σ wᵣ·zᵣ` (MATLAB's `wtsum`).
    WeightedSum,
}

/// Run-time options of a Sugeno engine.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: serde::Serialize + serde::de::DeserializeOwned")
)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SugenoOptions<T, const NO: usize> {
    /// How rule outputs combine.
    pub method: SugenoMethod,
    /// What to do with inputs outside their range.
    pub inputs: InputPolicy,
    /// Per output, what to do when no rule fires.
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub no_fire: [NoFire<T>; NO],
}

impl<T: Copy, const NO: usize> SugenoOptions<T, NO> {
    /// MATLAB `evalfis`: weighted average, inputs not clipped, midpoint when no rule fires.
    pub const fn matlab() -> Self {
        Self {
            method: SugenoMethod::WeightedAverage,
            inputs: InputPolicy::AsIs,
            no_fire: [NoFire::Midpoint; NO],
        }
    }
    /// The same options with method `m`.
    pub const fn with_method(mut self, m: SugenoMethod) -> Self {
        self.method = m;
        self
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

/// A Sugeno fuzzy inference system: `NI` inputs, `NO` outputs, up to `NT` terms per variable,
/// `NR` rules; operator set `P` ([`AndOr`], by default MATLAB's `sugfis` product AND and
/// probabilistic OR).
///
/// Built with `new`/`try_new` for `f32` and `f64` like [`crate::Mamdani`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sugeno<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    P = AndOr,
    M = DefaultMath,
> {
    pub(crate) base: RuleBase<T, NI, NO, NT, NR>,
    pub(crate) outputs: Bounded<SugenoOutput<T, NI, NT>, NO>,
    pub(crate) ops: P,
    pub(crate) method: SugenoMethod,
    pub(crate) no_fire: [NoFire<T>; NO],
    pub(crate) math: PhantomData<fn() -> M>,
}

impl<T: Copy, const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Sugeno<T, NI, NO, NT, NR, P, M>
{
    pub(crate) const fn assemble(
        inputs: Bounded<Variable<T, NT>, NI>,
        outputs: Bounded<SugenoOutput<T, NI, NT>, NO>,
        rules: Bounded<Rule<T, NI, NO>, NR>,
        ops: P,
        options: SugenoOptions<T, NO>,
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
            method: options.method,
            no_fire: options.no_fire,
            math: PhantomData,
        }
    }

    /// The input variables.
    pub fn inputs(&self) -> &[Variable<T, NT>] {
        self.base.inputs.as_slice()
    }
    /// The outputs.
    pub fn outputs(&self) -> &[SugenoOutput<T, NI, NT>] {
        self.outputs.as_slice()
    }
    /// The rules.
    pub fn rules(&self) -> &[Rule<T, NI, NO>] {
        self.base.rules.as_slice()
    }
    /// How rule outputs combine.
    pub const fn method(&self) -> SugenoMethod {
        self.method
    }
    /// The operator set.
    pub const fn ops(&self) -> &P {
        &self.ops
    }
    /// The input policy.
    pub const fn input_policy(&self) -> InputPolicy {
        self.base.input_policy
    }
    /// The strength a rule must exceed to fire, if one is set (see
    /// [`Sugeno::try_with_firing_floor`]).
    pub const fn firing_floor(&self) -> Option<T> {
        self.base.firing_floor
    }
    /// Its activation method (feature `activation`; see [`Sugeno::try_with_activation`]).
    #[cfg(feature = "activation")]
    pub const fn activation(&self) -> crate::activation::Activation<T>
    where
        T: Copy,
    {
        self.base.activation
    }
    /// The options the engine runs with.
    pub const fn options(&self) -> SugenoOptions<T, NO> {
        SugenoOptions {
            method: self.method,
            inputs: self.base.input_policy,
            no_fire: self.no_fire,
        }
    }
    /// The no-fire policy of each output.
    pub const fn no_fire(&self) -> &[NoFire<T>; NO] {
        &self.no_fire
    }
}

impl<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Sugeno<T, NI, NO, NT, NR, P, M>
where
    T: Real,
    P: RuleOps<T>,
    M: Math<T>,
{
    /// The crisp outputs for inputs `x` (stateless).
    #[inline]
    #[must_use]
    pub fn eval(&self, x: &[T; NI]) -> [T; NO] {
        self.run(x, None, &mut Strengths::new()).0
    }

    /// Outputs, their status and every rule's firing strength (stateless).
    #[inline]
    #[must_use]
    pub fn infer(&self, x: &[T; NI]) -> Inference<T, NO, NR> {
        let mut strengths = Strengths::new();
        let (outputs, status) = self.run(x, None, &mut strengths);
        Inference::new(outputs, status, &strengths)
    }

    /// As [`Sugeno::infer`], holding outputs in `state` for [`NoFire::Hold`].
    #[inline]
    pub fn step(&self, state: &mut State<T, NO>, x: &[T; NI]) -> Inference<T, NO, NR> {
        let mut strengths = Strengths::new();
        let (outputs, status) = self.run(x, Some(&state.last), &mut strengths);
        state.last = outputs;
        Inference::new(outputs, status, &strengths)
    }

    /// A fresh [`State`].
    #[must_use]
    pub fn state(&self) -> State<T, NO> {
        let mut last = [T::ZERO; NO];
        for ((v, var), nf) in last.iter_mut().zip(&self.outputs).zip(&self.no_fire) {
            *v = fallback(*nf, var.lo, var.hi, None);
        }
        State { last }
    }

    /// The outputs and their status; the rules' strengths are written to `strengths` (see
    /// `Mamdani::run`).
    fn run(
        &self,
        x: &[T; NI],
        previous: Option<&[T; NO]>,
        strengths: &mut Strengths<T, NR>,
    ) -> ([T; NO], [Status; NO]) {
        let x = &self.base.prepare(x);
        self.base
            .strengths::<_, _, _, M>(self.ops.and(), self.ops.or(), &Sum, x, strengths);
        let mut outputs = [T::ZERO; NO];
        let mut status = [Status::NoRuleFired; NO];
        let n_inputs = self.base.inputs.len();
        for o in 0..self.outputs.len() {
            let var = &self.outputs[o];
            let (mut num, mut den) = (T::ZERO, T::ZERO);
            #[cfg(feature = "function")]
            let mut undefined = false;
            for (rule, &w) in self.base.rules.iter().zip(strengths.iter()) {
                if w <= T::ZERO {
                    continue;
                }
                let (t, w) = match rule.consequent[o] {
                    Literal::Is(t) => (t, w),
                    // fuzzylite's consequent hedges: the rule's strength for this output.
                    #[cfg(feature = "hedges")]
                    Literal::Hedged(t, h) => (t, h.apply::<T, M>(w)),
                    _ => continue,
                };
                let Some(term) = var.terms().get(usize::from(t)) else {
                    continue;
                };
                // (A hedge may round a strength to 0: it then adds nothing.)
                let z = match term.f {
                    Crisp::Constant(c) => c,
                    Crisp::Tsukamoto(mf) => mf.tsukamoto::<M>(w, var.lo, var.hi),
                    Crisp::Linear { coeffs, offset } => {
                        let mut z = offset;
                        for (c, &xi) in coeffs.iter().zip(x).take(n_inputs) {
                            z = z + *c * xi;
                        }
                        z
                    }
                    #[cfg(feature = "function")]
                    Crisp::Function(f) => {
                        let z = f.eval(x, outputs.get(..o).unwrap_or(&[]), w);
                        // (A type without NaN or infinities, `Q16`, would saturate.)
                        undefined |= !z.is_finite();
                        T::from_f64(z)
                    }
                };
                num = num + w * z;
                den = den + w;
            }
            let raw = (den > T::ZERO).then(|| match self.method {
                SugenoMethod::WeightedAverage => num / den,
                SugenoMethod::WeightedSum => num,
            });
            // A formula that is not finite for these inputs: the output is not.
            #[cfg(feature = "function")]
            let raw = raw.filter(|_| !undefined);
            let prev = previous.map(|p| p[o]);
            // `den > 0` exactly when a rule fired: with none, `raw` is `None` for that reason.
            // A held value is not limited to the range (Sugeno outputs may leave it, as in
            // MATLAB); `fallback` makes one that is not finite the midpoint.
            #[cfg(feature = "function")]
            let fired = undefined;
            #[cfg(not(feature = "function"))]
            let fired = false;
            (outputs[o], status[o]) = settle(
                raw,
                || fired,
                || fallback(self.no_fire[o], var.lo, var.hi, prev),
            );
        }
        (outputs, status)
    }
}

impl_engine!(
    [T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M]
    Sugeno<T, NI, NO, NT, NR, P, M>
    where T: Real, P: RuleOps<T>, M: Math<T>
);

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;
    use crate::mf::Mf;
    use crate::ops::{Max, Min};
    use crate::variable::Term;

    type E = Sugeno<f64, 1, 1, 2, 2, AndOr<Min, Max>>;

    fn engine(method: SugenoMethod, first_order: bool) -> E {
        let x = Variable::new(
            "x",
            0.0,
            10.0,
            [
                Term::new("lo", Mf::triangle(0.0, 0.0, 10.0)),
                Term::new("hi", Mf::right_shoulder(0.0, 10.0)),
            ],
        );
        let f = |c: f64| {
            if first_order {
                Crisp::Linear {
                    coeffs: [2.0],
                    offset: c,
                }
            } else {
                Crisp::Constant(c)
            }
        };
        let y = SugenoOutput::new(
            "y",
            0.0,
            100.0,
            [SugenoTerm::new("a", f(1.0)), SugenoTerm::new("b", f(5.0))],
        );
        let rules = [
            Rule::new([Literal::Is(0)], [Literal::Is(0)]),
            Rule::new([Literal::Is(1)], [Literal::Is(1)]),
        ];
        E::try_new(
            [x],
            [y],
            rules,
            AndOr { and: Min, or: Max },
            SugenoOptions::matlab().with_method(method),
        )
        .unwrap()
    }

    #[test]
    fn zero_and_first_order() {
        // x = 2.5: w = (0.75, 0.25).
        let e = engine(SugenoMethod::WeightedAverage, false);
        assert_eq!(e.eval(&[2.5]), [0.75 * 1.0 + 0.25 * 5.0]);
        let e = engine(SugenoMethod::WeightedAverage, true);
        assert_eq!(e.eval(&[2.5]), [0.75 * 6.0 + 0.25 * 10.0]);
        let e = engine(SugenoMethod::WeightedSum, true);
        assert_eq!(e.eval(&[5.0]), [0.5 * 11.0 + 0.5 * 15.0]);
        let out = e.infer(&[5.0]);
        assert_eq!(out.strengths, [0.5, 0.5]);
        assert_eq!(out.status, [Status::Fired]);
    }

    /// The weighted average divides by the sum of the strengths where it is not 1: with the
    /// first rule's weight 0.5, x = 2.5 gives w = (0.375, 0.25) and
    /// (0.375 · 1 + 0.25 · 5) / 0.625 = 2.6; the weighted sum is 1.625.
    #[test]
    fn weighted_average_divides_by_the_total_strength() {
        for (method, want) in [
            (SugenoMethod::WeightedAverage, 2.6),
            (SugenoMethod::WeightedSum, 1.625),
        ] {
            let e = engine(method, false);
            let mut rules = [e.rules()[0], e.rules()[1]];
            rules[0] = rules[0].with_weight(0.5);
            let e = E::try_new(
                [e.inputs()[0]],
                [e.outputs()[0]],
                rules,
                *e.ops(),
                e.options(),
            )
            .unwrap();
            let out = e.infer(&[2.5]);
            assert_eq!(out.strengths, [0.375, 0.25]);
            assert_eq!(out.outputs, [want], "{method:?}");
        }
    }

    /// `SugenoOptions::with_no_fire` sets one output's policy and ignores an output past the
    /// last.
    #[test]
    fn with_no_fire_ignores_an_output_out_of_range() {
        let o = SugenoOptions::<f64, 2>::matlab().with_no_fire(1, NoFire::Hold);
        assert_eq!(o.no_fire, [NoFire::Midpoint, NoFire::Hold]);
        let o = o
            .with_no_fire(0, NoFire::Value(1.0))
            .with_no_fire(2, NoFire::Midpoint);
        assert_eq!(o.no_fire, [NoFire::Value(1.0), NoFire::Hold]);
    }

    #[test]
    fn no_fire_and_non_finite() {
        let e = engine(SugenoMethod::WeightedAverage, true);
        // Outside the supports nothing fires: MATLAB's midpoint (50).
        let out = e.infer(&[-5.0]);
        assert_eq!((out.outputs, out.status), ([50.0], [Status::NoRuleFired]));
        // NaN matches no term.
        assert_eq!(e.infer(&[f64::NAN]).status, [Status::NoRuleFired]);
        // A huge input overflows the linear consequent (2·x): the policy applies.
        let big = e.infer(&[f64::MAX]);
        assert_eq!((big.outputs, big.status), ([50.0], [Status::NonFinite]));
        let mut state = e.state();
        assert_eq!(state.last, [50.0]);
        let _ = e.step(&mut state, &[2.5]);
        assert_eq!(state.last, [7.0]);
    }

    /// A real NaN: two rules fire on a huge input with consequents 2x and −2x, which
    /// overflow to +∞ and −∞; their weighted sum is NaN. It reaches the last step as not
    /// finite: the no-fire value, `NonFinite`.
    #[test]
    fn a_nan_consequent_sum_gives_the_no_fire_value() {
        let x = Variable::new(
            "x",
            0.0,
            10.0,
            [
                Term::new("hi", Mf::right_shoulder(0.0, 10.0)),
                Term::new("lo", Mf::triangle(0.0, 0.0, 10.0)),
            ],
        );
        let linear = |c: f64| Crisp::Linear {
            coeffs: [c],
            offset: 0.0,
        };
        let y = SugenoOutput::new(
            "y",
            -4.0,
            6.0,
            [
                SugenoTerm::new("up", linear(2.0)),
                SugenoTerm::new("down", linear(-2.0)),
            ],
        );
        let rules = [
            Rule::new([Literal::Is(0)], [Literal::Is(0)]),
            Rule::new([Literal::Is(0)], [Literal::Is(1)]),
        ];
        for method in [SugenoMethod::WeightedAverage, SugenoMethod::WeightedSum] {
            for (nf, want) in [(NoFire::Midpoint, 1.0), (NoFire::Value(0.0), 0.0)] {
                let options = SugenoOptions::matlab()
                    .with_method(method)
                    .with_no_fire_all(nf);
                let e = E::try_new([x], [y], rules, AndOr { and: Min, or: Max }, options).unwrap();
                let out = e.infer(&[f64::MAX]);
                assert_eq!(out.strengths, [1.0, 1.0]);
                assert_eq!(
                    (out.outputs, out.status),
                    ([want], [Status::NonFinite]),
                    "{method:?}"
                );
                // In range: 2x − 2x = 0.
                assert_eq!(e.infer(&[5.0]).outputs, [0.0]);
            }
        }
    }

    /// Under `Hold`, a `State` built through its public field with NaN or ±∞ gives the
    /// midpoint instead; a finite held value is kept, even outside the range (a Sugeno output
    /// may leave its range, as in MATLAB).
    #[test]
    fn hold_replaces_a_held_value_that_is_not_finite() {
        let e = engine(SugenoMethod::WeightedAverage, true);
        let e = E {
            no_fire: [NoFire::Hold],
            ..e
        };
        for (held, want) in [
            (f64::NAN, 50.0),
            (f64::INFINITY, 50.0),
            (f64::NEG_INFINITY, 50.0),
            (120.0, 120.0),
            (7.0, 7.0),
        ] {
            let mut state = State { last: [held] };
            // −5: no rule fires.
            let out = e.step(&mut state, &[-5.0]);
            assert_eq!((out.outputs, out.status), ([want], [Status::NoRuleFired]));
            assert_eq!(state.last, [want]);
        }
    }
}
