//! What Mamdani and Sugeno engines share: the [`Engine`] trait, inputs, rules, policies and the
//! inference result.

use core::fmt;

use heapless::Vec;

use crate::bounded::Bounded;
use crate::num::{Math, NoMath, Real};
use crate::ops::{Aggregation, SNorm, TNorm, TNormTask};
use crate::rule::{Connective, Literal, Rule};
use crate::variable::Variable;

/// A fuzzy inference engine with `NI` inputs and `NO` outputs: what analyses
/// ([`crate::monotone::check_surface`]), adapters (a robot controller), tools and generic code
/// need of one. Implemented by [`crate::Mamdani`], [`crate::Sugeno`], the run-time
/// [`crate::fis::Fis`] and by references to any of them (so a `static` engine in flash is used
/// without a copy).
///
/// Every method is infallible and never panics; `eval`, `infer` and `step` are the per-step
/// hot path. The engines also have these methods inherently (no import needed); the trait is
/// for code that is generic over the engine.
///
/// ```
/// use fuzzy_core::{Engine, Mamdani, Mf, Ops, Options, Rule, Literal, Term, Variable};
/// /// The output at the middle of every input's range, for any engine.
/// fn at_middle<E: Engine<1, 1, Num = f64>>(e: &E) -> f64 {
///     let (lo, hi) = e.input_range(0).unwrap();
///     e.eval(&[(lo + hi) / 2.0])[0]
/// }
/// let term = |n, a, b, c| Term::new(n, Mf::triangle(a, b, c));
/// let x = Variable::new("x", 0.0, 1.0, [term("lo", -1.0, 0.0, 1.0), term("hi", 0.0, 1.0, 2.0)]);
/// let y = Variable::new("y", 0.0, 1.0, [term("lo", -1.0, 0.0, 1.0), term("hi", 0.0, 1.0, 2.0)]);
/// let rules = [
///     Rule::new([Literal::Is(0)], [Literal::Is(0)]),
///     Rule::new([Literal::Is(1)], [Literal::Is(1)]),
/// ];
/// type Ramp = Mamdani<f64, 1, 1, 2, 2>; // min/max operators, the default math backend
/// let e = Ramp::new([x], [y], rules, Ops::MIN_MAX, Options::exact());
/// assert!((at_middle(&e) - 0.5).abs() < 1e-12);
/// assert_eq!((e.input_count(), e.output_count(), e.rule_count()), (1, 1, 2));
/// ```
pub trait Engine<const NI: usize, const NO: usize> {
    /// The number type of inputs and outputs.
    type Num: Real;
    /// What [`Engine::infer`] returns: an [`Inference`]`<Self::Num, NO, NR>` with the engine's
    /// rule capacity `NR`.
    type Inference: Copy + fmt::Debug;

    /// The crisp outputs for inputs `x` (stateless; [`NoFire::Hold`] gives the midpoint).
    #[must_use]
    fn eval(&self, x: &[Self::Num; NI]) -> [Self::Num; NO];
    /// Outputs, their status and every rule's firing strength for inputs `x` (stateless).
    #[must_use]
    fn infer(&self, x: &[Self::Num; NI]) -> Self::Inference;
    /// As [`Engine::infer`], holding outputs in `state` for [`NoFire::Hold`].
    fn step(&self, state: &mut State<Self::Num, NO>, x: &[Self::Num; NI]) -> Self::Inference;
    /// A fresh [`State`]: each output's no-fire value (the midpoint for `Hold`).
    #[must_use]
    fn state(&self) -> State<Self::Num, NO>;
    /// The number of inputs in use (≤ `NI`).
    fn input_count(&self) -> usize;
    /// The number of outputs in use (≤ `NO`).
    fn output_count(&self) -> usize;
    /// The number of rules.
    fn rule_count(&self) -> usize;
    /// The range `(lo, hi)` of input `i`, if it exists.
    fn input_range(&self, i: usize) -> Option<(Self::Num, Self::Num)>;
    /// The range `(lo, hi)` of output `o`, if it exists.
    fn output_range(&self, o: usize) -> Option<(Self::Num, Self::Num)>;
}

impl<E: Engine<NI, NO> + ?Sized, const NI: usize, const NO: usize> Engine<NI, NO> for &E {
    type Num = E::Num;
    type Inference = E::Inference;
    #[inline]
    fn eval(&self, x: &[Self::Num; NI]) -> [Self::Num; NO] {
        (**self).eval(x)
    }
    #[inline]
    fn infer(&self, x: &[Self::Num; NI]) -> Self::Inference {
        (**self).infer(x)
    }
    #[inline]
    fn step(&self, state: &mut State<Self::Num, NO>, x: &[Self::Num; NI]) -> Self::Inference {
        (**self).step(state, x)
    }
    fn state(&self) -> State<Self::Num, NO> {
        (**self).state()
    }
    fn input_count(&self) -> usize {
        (**self).input_count()
    }
    fn output_count(&self) -> usize {
        (**self).output_count()
    }
    fn rule_count(&self) -> usize {
        (**self).rule_count()
    }
    fn input_range(&self, i: usize) -> Option<(Self::Num, Self::Num)> {
        (**self).input_range(i)
    }
    fn output_range(&self, o: usize) -> Option<(Self::Num, Self::Num)> {
        (**self).output_range(o)
    }
}

/// Implements [`Engine`] for an engine type whose inherent methods have the trait's names
/// (`eval`, `infer`, `step`, `state`, `inputs`, `outputs`, `rules`; outputs with `range`).
macro_rules! impl_engine {
    ([$($generics:tt)*] $ty:ty where $($bounds:tt)*) => {
        impl<$($generics)*> $crate::Engine<NI, NO> for $ty
        where
            $($bounds)*
        {
            type Num = T;
            type Inference = $crate::Inference<T, NO, NR>;
            #[inline]
            fn eval(&self, x: &[T; NI]) -> [T; NO] {
                Self::eval(self, x)
            }
            #[inline]
            fn infer(&self, x: &[T; NI]) -> Self::Inference {
                Self::infer(self, x)
            }
            #[inline]
            fn step(&self, state: &mut $crate::State<T, NO>, x: &[T; NI]) -> Self::Inference {
                Self::step(self, state, x)
            }
            fn state(&self) -> $crate::State<T, NO> {
                Self::state(self)
            }
            fn input_count(&self) -> usize {
                self.inputs().len()
            }
            fn output_count(&self) -> usize {
                self.outputs().len()
            }
            fn rule_count(&self) -> usize {
                self.rules().len()
            }
            fn input_range(&self, i: usize) -> Option<(T, T)> {
                self.inputs().get(i).map(|v| v.range())
            }
            fn output_range(&self, o: usize) -> Option<(T, T)> {
                self.outputs().get(o).map(|v| v.range())
            }
        }
    };
}
pub(crate) use impl_engine;

/// What the engine does with an input value outside its variable's range.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum InputPolicy {
    /// Use the value as it is, as MATLAB does (shapes are evaluated beyond the range).
    #[default]
    AsIs,
    /// Clamp it to the range first (±∞ become the range ends).
    Clamp,
}

/// What an output becomes when no rule fires for it (or its value would not be finite).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
///
/// A rule *fired* for an output if its firing strength is above 0 and it concludes a term of
/// that output. The status says whether that happened and whether a value came of it:
///
/// | status | a rule fired | the value |
/// |---|---|---|
/// | `Fired` | yes | computed (a Mamdani output within its range) |
/// | `NoRuleFired` | no | the [`NoFire`] policy's |
/// | `NonFinite` | yes | the [`NoFire`] policy's: the computed one was not a finite number |
///
/// `NonFinite` covers every value that could not be computed although rules fired: a Sugeno
/// consequent that overflowed or met a NaN or infinite input, a NaN inside a defuzzifier
/// (none is known to arise; the path is defensive), and a centroid of 0/0, where the fired
/// rules' aggregated set has no area at the number type's precision (strengths so small that
/// the area underflows, for example subnormal ones in `f32`/`f64` or a few 2⁻¹⁶ in
/// [`Q16`](crate::Q16); sets that lie outside the output range, or between a sampled
/// defuzzifier's points). The exact and the sampled
/// centroid follow the same rule; they differ only in which tiny sets still have an area (the
/// sampled one sums μ at points, the exact one integrates it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Status {
    /// At least one rule fired for it, and its value was computed.
    Fired,
    /// No rule fired (none with a strength above 0 concludes a term of this output): the
    /// output's [`NoFire`] policy gave the value.
    NoRuleFired,
    /// Rules fired, but the computed value was not a finite number (overflow, NaN, or a
    /// centroid of 0/0): the [`NoFire`] policy gave the value.
    NonFinite,
}

/// The result of one inference: the outputs, how each came about and every rule's strength.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: serde::Serialize + serde::de::DeserializeOwned")
)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Inference<T, const NO: usize, const NR: usize> {
    /// The crisp outputs (entries past the output count are 0).
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub outputs: [T; NO],
    /// Per output, whether rules fired.
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub status: [Status; NO],
    /// Per rule, the firing strength (antecedent degree × weight); entries past the rule count
    /// are 0.
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub strengths: [T; NR],
}

/// Per-controller memory for [`NoFire::Hold`]: the last outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: serde::Serialize + serde::de::DeserializeOwned")
)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct State<T, const NO: usize> {
    /// The outputs of the previous step.
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub last: [T; NO],
}

/// The inputs and rules of an engine, with the input policy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RuleBase<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize> {
    pub(crate) inputs: Bounded<Variable<T, NT>, NI>,
    pub(crate) rules: Bounded<Rule<T, NI, NO>, NR>,
    pub(crate) input_policy: InputPolicy,
    /// Whether any membership function of the engine (inputs, and a Mamdani engine's outputs)
    /// is smooth, set when the configuration is checked. Without one, the engine evaluates its
    /// shapes with [`NoMath`]: a `const` engine folds the flag, and then links no math backend
    /// whatever `M` is (its smooth arms are never reached). One flag, as `Mamdani::chained`.
    pub(crate) smooth: bool,
    /// A rule fires only if its strength (weight included) is above this; `None`, the
    /// default, is 0, as in MATLAB. fuzzylite fires a rule only from its tolerance, 10⁻⁶, up:
    /// the FLL reader sets the largest `f64` below it. Applied after the rule loop, to the
    /// strengths, so an engine without one pays a single branch per inference (a `const`
    /// engine none).
    pub(crate) firing_floor: Option<T>,
    /// Which rules fire once every strength is known (feature `activation`; `General`, every
    /// rule, by default). Applied after the firing floor.
    #[cfg(feature = "activation")]
    pub(crate) activation: crate::activation::Activation<T>,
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
                // NaN stays NaN (`clamp_to` keeps it): it matches no term under either policy.
                *xi = xi.clamp_to(var.lo, var.hi);
            }
        }
        out
    }

    /// Fuzzifies the prepared inputs `x` and writes every rule's firing strength to `w`
    /// (emptied first). `agg` combines the strengths of earlier rules into an output term's
    /// degree for a rule's links (feature `chained`, `Rule::with_links`).
    ///
    /// The work and the memory written follow the model's own counts (inputs, terms, rules),
    /// not the capacities: an engine with room for 256 rules that holds 9 fills 9 strengths.
    /// Written through `&mut`, not returned: a returned vector is copied whole.
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    pub(crate) fn strengths<A: TNorm<T>, O: SNorm<T>, G: Aggregation<T>, M: Math<T>>(
        &self,
        and: &A,
        or: &O,
        agg: &G,
        x: &[T; NI],
        w: &mut Strengths<T, NR>,
    ) {
        // Built at run time, not from a constant: a constant array of empty vectors is written
        // out whole (every capacity), a vector built here sets its length alone.
        let mut mu: [Vec<T, NT>; NI] = core::array::from_fn(|_| Vec::new());
        for ((m, var), &xi) in mu.iter_mut().zip(&self.inputs).zip(x) {
            if self.smooth {
                var.degrees_into::<M>(xi, m);
            } else {
                var.degrees_into::<NoMath>(xi, m);
            }
        }
        // The rule loop with the t-norm as a type: a run-time `AndMethod` picks it once.
        and.with_type(RuleLoop {
            base: self,
            or,
            agg,
            mu: &mu,
            w: &mut *w,
            math: core::marker::PhantomData::<M>,
        });
        if let Some(floor) = self.firing_floor {
            for wr in w.iter_mut() {
                if *wr <= floor {
                    *wr = T::ZERO;
                }
            }
        }
        #[cfg(feature = "activation")]
        self.activation.apply(w);
    }

    /// Every rule's firing strength from the degrees `mu`, into `w` (emptied first).
    #[cfg_attr(
        not(any(feature = "hedges", feature = "chained")),
        expect(
            clippy::extra_unused_type_parameters,
            reason = "hedges take roots from `M`"
        )
    )]
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    fn rule_strengths<A: TNorm<T>, O: SNorm<T>, G: Aggregation<T>, M: Math<T>>(
        &self,
        (and, or, agg): (&A, &O, &G),
        mu: &[Vec<T, NT>; NI],
        w: &mut Strengths<T, NR>,
    ) {
        #[cfg(not(feature = "chained"))]
        let _ = agg;
        w.clear();
        let degree = |lit: Literal, mu_i: &[T]| match lit {
            Literal::Any => None,
            Literal::Is(t) => Some(mu_i.get(usize::from(t)).copied().unwrap_or(T::ZERO)),
            Literal::Not(t) => Some(T::ONE - mu_i.get(usize::from(t)).copied().unwrap_or(T::ZERO)),
            #[cfg(feature = "hedges")]
            Literal::Hedged(t, h) => {
                Some(h.apply::<T, M>(mu_i.get(usize::from(t)).copied().unwrap_or(T::ZERO)))
            }
        };
        let n_inputs = self.inputs.len();
        for rule in &self.rules {
            let literals = rule.antecedent.iter().zip(mu).take(n_inputs);
            let acc = match rule.connective {
                Connective::And => literals
                    .filter_map(|(&lit, m)| degree(lit, m))
                    .fold(T::ONE, |acc, d| and.and(acc, d)),
                Connective::Or => literals
                    .filter_map(|(&lit, m)| degree(lit, m))
                    .fold(T::ZERO, |acc, d| or.or(acc, d)),
            };
            #[cfg(feature = "chained")]
            let acc = if rule.has_links() {
                self.linked::<A, O, G, M>(rule, acc, (and, or, agg), w)
            } else {
                acc
            };
            // Weights are usually 1: no multiplication then.
            let wr = if rule.weight == T::ONE {
                acc
            } else {
                acc * rule.weight
            };
            // At most `NR` rules: never full.
            let _ = w.push(wr);
        }
    }
}

/// [`RuleBase::rule_strengths`] as a [`TNormTask`], for [`TNorm::with_type`].
struct RuleLoop<'a, T, O, G, M, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
{
    base: &'a RuleBase<T, NI, NO, NT, NR>,
    or: &'a O,
    agg: &'a G,
    mu: &'a [Vec<T, NT>; NI],
    w: &'a mut Strengths<T, NR>,
    math: core::marker::PhantomData<M>,
}

impl<
    T: Real,
    O: SNorm<T>,
    G: Aggregation<T>,
    M: Math<T>,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
> TNormTask<T> for RuleLoop<'_, T, O, G, M, NI, NO, NT, NR>
{
    type Output = ();
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    fn run<A: TNorm<T>>(self, and: A) {
        self.base
            .rule_strengths::<A, O, G, M>((&and, self.or, self.agg), self.mu, self.w);
    }
}

#[cfg(feature = "chained")]
impl<T: Real, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    RuleBase<T, NI, NO, NT, NR>
{
    /// `acc`, a rule's degree from its inputs, joined with the degrees of its links: each
    /// output term's activation by the rules before this one (`w`, their strengths so far,
    /// weights included), combined by `agg` (fuzzylite's `Aggregated::activationDegree`).
    #[cfg_attr(
        not(feature = "hedges"),
        expect(
            clippy::extra_unused_type_parameters,
            reason = "hedges take roots from `M`"
        )
    )]
    fn linked<A: TNorm<T>, O: SNorm<T>, G: Aggregation<T>, M: Math<T>>(
        &self,
        rule: &Rule<T, NI, NO>,
        mut acc: T,
        (and, or, agg): (&A, &O, &G),
        w: &[T],
    ) -> T {
        for (o, &lit) in rule.links.iter().enumerate() {
            let t = match lit {
                Literal::Any => continue,
                Literal::Is(t) | Literal::Not(t) => t,
                #[cfg(feature = "hedges")]
                Literal::Hedged(t, _) => t,
            };
            let mut activation = T::ZERO;
            for (earlier, &we) in self.rules.iter().zip(w) {
                // The floor is applied to the strengths after the loop: here, by hand.
                if we <= T::ZERO || self.firing_floor.is_some_and(|f| we <= f) {
                    continue;
                }
                let d = match earlier.consequent.get(o) {
                    Some(&Literal::Is(u)) if u == t => we,
                    #[cfg(feature = "hedges")]
                    Some(&Literal::Hedged(u, h)) if u == t => h.apply::<T, M>(we),
                    _ => continue,
                };
                activation = agg.aggregate(activation, d);
            }
            // A degree: a Sugeno engine's sum of strengths above 1 counts as 1 (so that
            // strengths stay degrees, finite, whatever the chain of links).
            let activation = activation.min(T::ONE);
            let d = match lit {
                Literal::Not(_) => T::ONE - activation,
                #[cfg(feature = "hedges")]
                Literal::Hedged(_, h) => h.apply::<T, M>(activation),
                _ => activation,
            };
            acc = match rule.connective {
                Connective::And => and.and(acc, d),
                Connective::Or => or.or(acc, d),
            };
        }
        acc
    }
}

/// Every rule's firing strength, in rule order: as many as the engine has rules.
pub(crate) type Strengths<T, const NR: usize> = Vec<T, NR>;

impl<T: Real, const NO: usize, const NR: usize> Inference<T, NO, NR> {
    /// The inference of `outputs` with `status` and rule `strengths` (strengths past the rule
    /// count are 0).
    #[inline]
    pub(crate) fn new(outputs: [T; NO], status: [Status; NO], strengths: &[T]) -> Self {
        let mut all = [T::ZERO; NR];
        for (a, &w) in all.iter_mut().zip(strengths) {
            *a = w;
        }
        Self {
            outputs,
            status,
            strengths: all,
        }
    }
}

/// The fallback value of an output with range `(lo, hi)` under policy `nf`; `previous` is the
/// held output for [`NoFire::Hold`] (`None`: the midpoint).
///
/// A held value that is not finite (a [`State`] built through its public field) gives the
/// midpoint, so that NaN or ∞ never comes back out of the engine. Range limits for held values
/// are the caller's: Mamdani outputs stay within their range, Sugeno outputs need not.
#[inline]
pub(crate) fn fallback<T: Real>(nf: NoFire<T>, lo: T, hi: T, previous: Option<T>) -> T {
    let mid = lo + (hi - lo).half();
    match nf {
        NoFire::Midpoint => mid,
        NoFire::Value(v) => v,
        NoFire::Hold => match previous {
            Some(p) if p.is_finite() => p,
            _ => mid,
        },
    }
}

/// Turns a raw output into a value and a [`Status`]: `raw` is the computed value, `None` if
/// none came about; `fired` says (called only then) whether a rule fired for the output.
#[cfg_attr(target_pointer_width = "64", inline(always))]
#[cfg_attr(not(target_pointer_width = "64"), inline)]
pub(crate) fn settle<T: Real>(
    raw: Option<T>,
    fired: impl FnOnce() -> bool,
    fallback: impl FnOnce() -> T,
) -> (T, Status) {
    match raw {
        Some(v) if v.is_finite() => (v, Status::Fired),
        Some(_) => (fallback(), Status::NonFinite),
        None if fired() => (fallback(), Status::NonFinite),
        None => (fallback(), Status::NoRuleFired),
    }
}

/// Links (feature `chained`): an output's term in an antecedent is the activation of that term
/// by the rules before, combined by the output's aggregation.
#[cfg(all(test, feature = "chained"))]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod chained_tests {
    use crate::ops::{AndOr, BoundedSum, Max, Min, Ops, Product, Sum};
    use crate::{
        Connective, Crisp, ErrorKind, Literal, Mamdani, Mf, Options, Rule, Sugeno, SugenoOptions,
        SugenoOutput, SugenoTerm, Term, Variable,
    };

    /// `x` on [0, 1] with `lo` = 1 − x and `hi` = x there.
    fn input() -> Variable<f64, 2> {
        Variable::new(
            "x",
            0.0,
            1.0,
            [
                Term::new("lo", Mf::triangle(-1.0, 0.0, 1.0)),
                Term::new("hi", Mf::triangle(0.0, 1.0, 2.0)),
            ],
        )
    }

    fn output(name: &str) -> Variable<f64, 2> {
        Variable::new(
            name,
            0.0,
            1.0,
            [
                Term::new("a", Mf::triangle(0.0, 0.25, 0.5)),
                Term::new("b", Mf::triangle(0.5, 0.75, 1.0)),
            ],
        )
    }

    const ANY: [Literal; 1] = [Literal::Any];
    const Y_A: [Literal; 2] = [Literal::Is(0), Literal::Any];
    const Y_B: [Literal; 2] = [Literal::Is(1), Literal::Any];
    const Z_A: [Literal; 2] = [Literal::Any, Literal::Is(0)];
    const Z_B: [Literal; 2] = [Literal::Any, Literal::Is(1)];

    fn mamdani<G: crate::ops::Aggregation<f64>, const NR: usize>(
        rules: [Rule<f64, 1, 2>; NR],
        agg: G,
    ) -> Mamdani<f64, 1, 2, 2, NR, Ops<Min, Max, Min, G>> {
        Mamdani::<f64, 1, 2, 2, NR, Ops<Min, Max, Min, G>>::try_new(
            [input()],
            [output("y"), output("z")],
            rules,
            Ops {
                and: Min,
                or: Max,
                imp: Min,
                agg,
            },
            Options::exact(),
        )
        .unwrap()
    }

    /// A Sugeno engine of `rules` over `x`, with outputs `y` and `z` whose terms `a` and `b`
    /// are the constants 0 and 1; product AND, max OR.
    fn sugeno<const NR: usize>(
        rules: [Rule<f64, 1, 2>; NR],
    ) -> Sugeno<f64, 1, 2, 2, NR, AndOr<Product, Max>> {
        let out = |name| {
            SugenoOutput::new(
                name,
                0.0,
                1.0,
                [
                    SugenoTerm::new("a", Crisp::Constant(0.0)),
                    SugenoTerm::new("b", Crisp::Constant(1.0)),
                ],
            )
        };
        Sugeno::<f64, 1, 2, 2, NR, AndOr<Product, Max>>::try_new(
            [input()],
            [out("y"), out("z")],
            rules,
            AndOr {
                and: Product,
                or: Max,
            },
            SugenoOptions::matlab(),
        )
        .unwrap()
    }

    /// The dimmer chain: `y` from `x`, `z` from `y`'s terms; each linked rule fires as
    /// strongly as the rule it follows, and `z` is what it would be from `x` directly.
    #[test]
    fn a_link_is_the_activation_of_the_term_so_far() {
        let rules = [
            Rule::new([Literal::Is(0)], Y_A),
            Rule::new([Literal::Is(1)], Y_B),
            Rule::new(ANY, Z_B).with_links(Y_A),
            Rule::new(ANY, Z_A).with_links(Y_B),
        ];
        let direct = [
            Rule::new([Literal::Is(0)], Y_A),
            Rule::new([Literal::Is(1)], Y_B),
            Rule::new([Literal::Is(0)], Z_B),
            Rule::new([Literal::Is(1)], Z_A),
        ];
        let (e, d) = (mamdani(rules, Max), mamdani(direct, Max));
        for x in [0.0, 0.1, 0.25, 0.5, 0.9, 1.0] {
            let (i, j) = (e.infer(&[x]), d.infer(&[x]));
            assert_eq!(i.strengths, j.strengths, "at {x}");
            assert_eq!(i.outputs, j.outputs, "at {x}");
            assert_eq!(i.status, j.status, "at {x}");
        }
    }

    /// Only earlier rules count, combined by the aggregation (max, or a bounded sum); `not`
    /// is one minus the activation; a link joins the inputs' literals by the connective.
    #[test]
    fn order_aggregation_negation_and_connective() {
        let rules = |last: Rule<f64, 1, 2>| {
            [
                Rule::new(ANY, Z_A).with_links(Y_A), // before any rule concludes y is a: 0
                Rule::new([Literal::Is(0)], Y_A),    // 1 − x
                Rule::new([Literal::Is(1)], Y_A).with_weight(0.5), // x / 2
                last,
            ]
        };
        let x = 0.25;
        let max = mamdani(rules(Rule::new(ANY, Z_B).with_links(Y_A)), Max);
        let w = max.infer(&[x]).strengths;
        assert_eq!(w, [0.0, 0.75, 0.125, 0.75]);
        let sum = mamdani(rules(Rule::new(ANY, Z_B).with_links(Y_A)), BoundedSum);
        assert_eq!(sum.infer(&[x]).strengths[3], 0.875);
        let not = mamdani(
            rules(Rule::new(ANY, Z_B).with_links([Literal::Not(0), Literal::Any])),
            Max,
        );
        assert_eq!(not.infer(&[x]).strengths[3], 0.25);
        // AND with `x is hi` (0.25): min; OR: max.
        let and = mamdani(rules(Rule::new([Literal::Is(1)], Z_B).with_links(Y_A)), Max);
        assert_eq!(and.infer(&[x]).strengths[3], 0.25);
        let or = Rule::new([Literal::Is(1)], Z_B)
            .with_links(Y_A)
            .with_connective(Connective::Or);
        assert_eq!(mamdani(rules(or), Max).infer(&[x]).strengths[3], 0.75);
        // A term of `y` no rule concludes: 0; a rule complementing the term does not count.
        let none = mamdani(rules(Rule::new(ANY, Z_B).with_links(Y_B)), Max);
        assert_eq!(none.infer(&[x]).strengths[3], 0.0);
        let complement = [
            Rule::new([Literal::Is(0)], [Literal::Not(1), Literal::Any]),
            Rule::new(ANY, Z_B).with_links(Y_B),
        ];
        assert_eq!(mamdani(complement, Max).infer(&[x]).strengths[1], 0.0);
    }

    /// The firing floor: an earlier rule at or below it activates nothing, as fuzzylite's
    /// `Rule::trigger` does not fire it (a `not` link shows it: 1, not 1 − strength).
    #[test]
    fn an_earlier_rule_below_the_floor_adds_nothing() {
        let rules = [
            Rule::new([Literal::Is(1)], Y_A),
            Rule::new(ANY, Z_B).with_links([Literal::Not(0), Literal::Any]),
        ];
        let e = mamdani(rules, Max).with_firing_floor(1e-3);
        assert_eq!(e.infer(&[1e-3]).strengths, [0.0, 1.0]);
        assert_eq!(e.infer(&[0.5]).strengths, [0.5, 0.5]);
    }

    /// Hedges (feature `hedges`): an earlier rule's consequent hedges act on its strength for
    /// that output before it counts (only for the linked term), and a link's own hedges on
    /// the activation; a Sugeno sum above 1 counts as 1.
    #[cfg(feature = "hedges")]
    #[test]
    fn hedged_consequents_and_links() {
        use crate::{Hedge, Hedges};
        let very = Hedges::new(&[Hedge::Very]);
        let rules = [
            Rule::new([Literal::Is(0)], [Literal::Hedged(0, very), Literal::Any]), // (1 − x)² for a
            Rule::new([Literal::Is(1)], [Literal::Hedged(1, very), Literal::Any]), // for b
            Rule::new(ANY, Z_B).with_links(Y_A),
            Rule::new(ANY, Z_A).with_links([Literal::Hedged(0, very), Literal::Any]),
        ];
        // (A bounded sum, so that counting the other term's rule would show.)
        let w = mamdani(rules, BoundedSum).infer(&[0.25]).strengths;
        assert_eq!(w, [0.75, 0.25, 0.5625, 0.316_406_25]);
    }

    /// A Sugeno sum of earlier strengths above 1 counts as 1: strengths stay degrees however
    /// links chain (here each rule's activation would double).
    #[test]
    fn a_sum_above_one_counts_as_one() {
        let again = Rule::new(ANY, Y_A).with_links(Y_A);
        let rules = [Rule::new([Literal::Is(0)], Y_A), again, again, again];
        let e = sugeno(rules);
        assert_eq!(e.infer(&[0.25]).strengths, [0.75, 0.75, 1.0, 1.0]);
    }

    /// A Sugeno engine combines the earlier strengths by their sum (fuzzylite's aggregation
    /// `none`), which may exceed 1 before the link's t-norm.
    #[test]
    fn sugeno_links_sum() {
        let rules = [
            Rule::new([Literal::Is(0)], Y_A),
            Rule::new([Literal::Is(1)], Y_A),
            Rule::new(ANY, Z_B).with_links(Y_A),
        ];
        let e = sugeno(rules);
        let w = e.infer(&[0.25]).strengths;
        assert_eq!(w, [0.75, 0.25, 1.0]);
        assert_eq!(e.eval(&[0.25])[1], 1.0);
    }

    /// A link to a term the output does not have is a configuration error naming the output.
    #[test]
    fn a_link_to_a_missing_term_is_refused() {
        let rules = [
            Rule::new([Literal::Is(0)], Y_A),
            Rule::new(ANY, Z_B).with_links([Literal::Is(2), Literal::Any]),
        ];
        let e = Mamdani::<f64, 1, 2, 2, 2, Ops<Min, Max, Min, Sum>>::try_new(
            [input()],
            [output("y"), output("z")],
            rules,
            Ops {
                and: Min,
                or: Max,
                imp: Min,
                agg: Sum,
            },
            Options::exact(),
        );
        let err = e.unwrap_err();
        assert_eq!(err.kind, ErrorKind::NoSuchTerm);
        assert_eq!(err.variable.as_str(), "y");
    }
}
