//! Configuration checks, run once when an engine is built.
//!
//! The checks are `const fn`s, so an invalid engine in a `const` item fails to compile, and the
//! same code gives run-time callers a [`ConfigError`] that names the place. Stable Rust cannot
//! call trait methods in a `const fn`, so each number type gets its constructors from one macro
//! that converts parameters to `f64` and hands them to the shared checks below.

use crate::bounded::Bounded;
use crate::defuzz::Defuzz;
use crate::engine::{NoFire, RuleBase};
use crate::error::{ConfigError, ErrorKind, Place};
use crate::mamdani::{Mamdani, Options};
use crate::mf::Mf;
use crate::name::Name;
use crate::num::Math;
use crate::rule::{Literal, Rule};
use crate::sugeno::{Crisp, Sugeno, SugenoOptions, SugenoOutput};
use crate::variable::{Variable, any_smooth};

const fn finite(x: f64) -> bool {
    x.is_finite()
}

/// The checks of one shape, on its parameters as `f64`.
const fn check_mf(mf: &Mf<f64>, math: bool) -> Result<(), ErrorKind> {
    if matches!(mf, Mf::Binary { .. } | Mf::Discrete(_)) && !cfg!(feature = "discrete") {
        return Err(ErrorKind::NeedsFeatureDiscrete);
    }
    if let Mf::Discrete(points) = mf {
        let n = points.claimed();
        if !crate::mf::points_fit(n) {
            return Err(ErrorKind::BadPoints);
        }
    }
    let n = mf.arity();
    let mut i = 0;
    while i < n {
        if let Some(x) = mf.param(i) {
            if !finite(x) {
                return Err(ErrorKind::NonFinite);
            }
        }
        i += 1;
    }
    if let Mf::Discrete(points) = mf {
        // x ascending (repeated for a jump), y a degree.
        let mut i = 0;
        while i < points.len() {
            let (x, y) = (points.xy[2 * i], points.xy[2 * i + 1]);
            if !(y >= 0.0 && y <= 1.0) {
                return Err(ErrorKind::DegreeOutOfRange);
            }
            if i >= 1 && x < points.xy[2 * i - 2] {
                return Err(ErrorKind::Unordered);
            }
            i += 1;
        }
    }
    let ordered = match *mf {
        Mf::Triangle { a, b, c } => a <= b && b <= c,
        Mf::Trapezoid { a, b, c, d } => a <= b && b <= c && c <= d,
        Mf::LeftShoulder { b, c } => b <= c,
        Mf::RightShoulder { a, b } | Mf::Rectangle { a, b } => a <= b,
        _ => true,
    };
    if !ordered {
        return Err(ErrorKind::Unordered);
    }
    let zero_width = match *mf {
        Mf::Gauss { sigma, .. } => sigma == 0.0,
        Mf::Gauss2 { sigma1, sigma2, .. } => sigma1 == 0.0 || sigma2 == 0.0,
        Mf::Bell { a, .. } => a == 0.0,
        Mf::Spike { width, .. } => width == 0.0,
        // (A negative width has an empty support: 0 everywhere.)
        Mf::Cosine { width, .. } => width <= 0.0,
        _ => false,
    };
    if zero_width {
        return Err(ErrorKind::ZeroWidth);
    }
    if !math && !mf.is_piecewise_linear() {
        return Err(ErrorKind::NeedsMathBackend);
    }
    Ok(())
}

/// Where a piecewise-linear shape is non-zero within `[lo, hi]` (as the exact centroid's
/// implied sets see it: from the first to the last vertex, or to the range end if the shape is
/// non-zero there); `None` for a smooth shape.
const fn support(mf: &Mf<f64>, lo: f64, hi: f64) -> Option<(f64, f64)> {
    let (s0, s1) = match *mf {
        Mf::Triangle { a, c, .. } => (a, c),
        Mf::Trapezoid { a, d, .. } => (a, d),
        Mf::LeftShoulder { c, .. } => (lo, c),
        Mf::RightShoulder { a, .. } => (a, hi),
        Mf::Rectangle { a, b } => (a, b),
        Mf::Singleton { c } => (c, c),
        Mf::Binary { start, direction } => {
            if direction > start {
                (start, hi)
            } else if direction < start {
                (lo, start)
            } else {
                (start, start)
            }
        }
        Mf::Discrete(points) => {
            let n = points.len();
            let (Some((x0, y0)), Some((x1, y1))) = (points.get(0), points.get(n.saturating_sub(1)))
            else {
                return None;
            };
            (
                if y0 > 0.0 { lo } else { x0 },
                if y1 > 0.0 { hi } else { x1 },
            )
        }
        _ => return None,
    };
    Some((if s0 > lo { s0 } else { lo }, if s1 < hi { s1 } else { hi }))
}

/// Whether the shapes `mfs` form a chain over `[lo, hi]`: piecewise linear, in order of where
/// their supports start, and each overlapping no term but its neighbours (terms without
/// support in the range aside). The terms of a strong partition do.
///
/// Under max aggregation the exact centroid then subtracts the overlap of neighbouring sets
/// from the sum of the sets (`defuzz::centroid::sparse_centroid`), and never needs its
/// general sweep. Its run-time checks compare the same supports after a monotone map (into its frame and
/// the number type), so they cannot fail where this holds: non-strict orderings stay.
pub(crate) const fn chained(mfs: &[Mf<f64>], lo: f64, hi: f64) -> bool {
    let (mut start, mut end, mut reach) = (lo, lo, lo);
    let mut i = 0;
    while i < mfs.len() {
        let Some((s0, s1)) = support(&mfs[i], lo, hi) else {
            return false;
        };
        if s0 < s1 {
            if s0 < start || s0 < reach {
                return false;
            }
            if end > reach {
                reach = end;
            }
            (start, end) = (s0, s1);
        }
        i += 1;
    }
    true
}

/// A piecewise-linear shape as the trapezoid `[a, b, c, d]` it is within `[lo, hi]` (0 up to
/// `a`, rising to 1 at `b`, 1 up to `c`, falling to 0 at `d`; triangles, shoulders and
/// rectangles are trapezoids), or `None` where it is not one inside the range (a shape with
/// no width there, one that a range end cuts on an edge, or not a trapezoid at all).
///
/// A shape that reaches 1 at or beyond a range end is cut there on its top: MATLAB's end
/// triangles, such as `trimf(x, [-5 0 5])` on [0, 10], are the trapezoid [0, 0, 0, 5] in
/// the range. [`Mf::trapezoid_in`] gives the same corners in the number type (these
/// corners, clamped to the range).
pub(crate) const fn trapezoid(mf: &Mf<f64>, lo: f64, hi: f64) -> Option<[f64; 4]> {
    let Some([a, b, c, d]) = mf.corners(lo, hi) else {
        return None;
    };
    let ordered = a <= b && b <= c && c <= d;
    // Beyond an end only where the shape is at 1 there (its top reaches over the end).
    let cut = (a < lo && (b > lo || c < lo)) || (d > hi && (c < hi || b > hi));
    let corners = [
        within(a, lo, hi),
        within(b, lo, hi),
        within(c, lo, hi),
        within(d, lo, hi),
    ];
    if ordered && !cut && corners[0] < corners[3] {
        Some(corners)
    } else {
        None
    }
}

/// `x` limited to `[lo, hi]`.
const fn within(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

/// Whether the shapes `mfs` are [`chained`] trapezoids within `[lo, hi]` ([`trapezoid`]) of
/// which each overlaps the next only edge to edge: where the next one rises, this one has
/// finished its top, and it has reached 0 before the next one reaches 1. The terms of a
/// strong partition of triangles and trapezoids are.
///
/// Under max aggregation with min or product implication the exact centroid is then a sum
/// of closed forms (`defuzz::centroid::trapezoid_centroid`): each set's, less, for each pair
/// of neighbours, that of the lower of their two edges, a triangle or a trapezoid.
pub(crate) const fn trapezoids(mfs: &[Mf<f64>], lo: f64, hi: f64) -> bool {
    if !chained(mfs, lo, hi) {
        return false;
    }
    let mut prev: Option<[f64; 4]> = None;
    let mut i = 0;
    while i < mfs.len() {
        let Some(t) = trapezoid(&mfs[i], lo, hi) else {
            return false;
        };
        if let Some([_, _, c, d]) = prev {
            // Overlapping (d > t[0]): only this one's rise under the other's fall.
            if d > t[0] && (c > t[0] || d > t[1]) {
                return false;
            }
        }
        prev = Some(t);
        i += 1;
    }
    true
}

/// `max` is the number type's largest value (as `f64`): the width `hi − lo` must not exceed
/// it, or sample positions and moments would overflow.
const fn check_range(lo: f64, hi: f64, max: f64) -> Result<(), ErrorKind> {
    if !finite(lo) || !finite(hi) {
        Err(ErrorKind::NonFinite)
    } else if lo >= hi {
        Err(ErrorKind::EmptyRange)
    } else if hi - lo > max {
        Err(ErrorKind::RangeTooWide)
    } else {
        Ok(())
    }
}

const fn check_count(n: usize, capacity: usize) -> Result<(), ErrorKind> {
    if n == 0 || n > capacity {
        Err(ErrorKind::BadCount)
    } else {
        Ok(())
    }
}

/// A Sugeno output's range only gives the no-fire value (its midpoint; outputs are not clipped),
/// so `lo == hi` is allowed there: MATLAB evaluates such files (its `juggler` demo has `[0 0]`).
const fn check_sugeno_range(lo: f64, hi: f64, max: f64) -> Result<(), ErrorKind> {
    if !finite(lo) || !finite(hi) {
        Err(ErrorKind::NonFinite)
    } else if lo > hi {
        Err(ErrorKind::EmptyRange)
    } else if hi - lo > max {
        Err(ErrorKind::RangeTooWide)
    } else {
        Ok(())
    }
}

const fn check_terms(n: usize, capacity: usize) -> Result<(), ErrorKind> {
    if n == 0 {
        Err(ErrorKind::NoTerms)
    } else if n > capacity {
        Err(ErrorKind::TooManyTerms)
    } else {
        Ok(())
    }
}

/// A literal refers to an existing term (or is `Any`); past `n_vars` only `Any` is allowed.
const fn check_literal(lit: Literal, var: usize, n_vars: usize, n_terms: usize) -> bool {
    match lit {
        Literal::Any => true,
        Literal::Is(t) | Literal::Not(t) => var < n_vars && (t as usize) < n_terms,
        #[cfg(feature = "hedges")]
        Literal::Hedged(t, _) => var < n_vars && (t as usize) < n_terms,
    }
}

/// Whether a hedged literal is in its one form: valid bits, not empty, not `not` alone
/// (those are `Is` and `Not`).
#[cfg(feature = "hedges")]
const fn bad_hedges(lit: Literal) -> bool {
    matches!(lit, Literal::Hedged(_, h) if !h.is_valid() || h.is_empty() || h.is_not())
}

/// Whether a literal's hedges need a square root that the backend lacks (`math`: whether
/// there is one).
#[cfg(feature = "hedges")]
const fn lacks_math(lit: Literal, math: bool) -> bool {
    matches!(lit, Literal::Hedged(_, h) if h.needs_math()) && !math
}

/// The index checks of one rule (no arithmetic on `T`, so one generic `const fn`); an error
/// names the variable at fault, if one is (`out_names`: the outputs' names).
const fn check_rule_literals<T, const NI: usize, const NO: usize, const NT: usize>(
    rule: &Rule<T, NI, NO>,
    inputs: &[Variable<T, NT>],
    out_terms: &[usize; NO],
    out_names: &[Name; NO],
    n_outputs: usize,
    sugeno: bool,
    math: bool,
) -> Result<(), (ErrorKind, Name)> {
    let _ = math;
    let mut i = 0;
    while i < NI {
        let n_terms = if i < inputs.len() {
            inputs[i].terms.as_slice().len()
        } else {
            0
        };
        if !check_literal(rule.antecedent[i], i, inputs.len(), n_terms) {
            let name = if i < inputs.len() {
                inputs[i].name
            } else {
                Name::EMPTY
            };
            return Err((ErrorKind::NoSuchTerm, name));
        }
        #[cfg(feature = "hedges")]
        if bad_hedges(rule.antecedent[i]) {
            return Err((ErrorKind::BadHedges, inputs[i].name));
        }
        #[cfg(feature = "hedges")]
        if lacks_math(rule.antecedent[i], math) {
            return Err((ErrorKind::NeedsMathBackend, inputs[i].name));
        }
        i += 1;
    }
    let mut any = false;
    let mut o = 0;
    while o < NO {
        let lit = rule.consequent[o];
        if !check_literal(lit, o, n_outputs, out_terms[o]) {
            return Err((ErrorKind::NoSuchTerm, out_names[o]));
        }
        if sugeno && matches!(lit, Literal::Not(_)) {
            return Err((ErrorKind::NegatedSugenoConsequent, out_names[o]));
        }
        #[cfg(feature = "hedges")]
        if bad_hedges(lit) {
            return Err((ErrorKind::BadHedges, out_names[o]));
        }
        #[cfg(feature = "hedges")]
        if matches!(lit, Literal::Hedged(_, h) if h.has_not()) {
            return Err((ErrorKind::NegatedHedgedConsequent, out_names[o]));
        }
        #[cfg(feature = "hedges")]
        if lacks_math(lit, math) {
            return Err((ErrorKind::NeedsMathBackend, out_names[o]));
        }
        any = any || !matches!(lit, Literal::Any);
        #[cfg(feature = "chained")]
        {
            let link = rule.links[o];
            if !check_literal(link, o, n_outputs, out_terms[o]) {
                return Err((ErrorKind::NoSuchTerm, out_names[o]));
            }
            #[cfg(feature = "hedges")]
            if bad_hedges(link) {
                return Err((ErrorKind::BadHedges, out_names[o]));
            }
            #[cfg(feature = "hedges")]
            if lacks_math(link, math) {
                return Err((ErrorKind::NeedsMathBackend, out_names[o]));
            }
        }
        o += 1;
    }
    if any {
        Ok(())
    } else {
        Err((ErrorKind::NoConsequent, Name::EMPTY))
    }
}

const fn at_input(
    index: usize,
    term: Option<usize>,
    variable: Name,
    term_name: Name,
    kind: ErrorKind,
) -> ConfigError {
    ConfigError {
        place: Place::Input { index, term },
        variable,
        term: term_name,
        kind,
    }
}

const fn at_output(
    index: usize,
    term: Option<usize>,
    variable: Name,
    term_name: Name,
    kind: ErrorKind,
) -> ConfigError {
    ConfigError {
        place: Place::Output { index, term },
        variable,
        term: term_name,
        kind,
    }
}

/// The constructors and checks of every engine for one number type; `$key` converts a value
/// of it to `f64` in a `const fn`; `$max` is its largest finite value as `f64`.
macro_rules! impl_config {
    ($t:ty, $key:path, $max:expr) => {
        impl Mf<$t> {
            const fn key(&self) -> Mf<f64> {
                if let Mf::Discrete(points) = self {
                    // Every point, and the count it claims (the checks refuse a bad one).
                    let mut xy = [0.0; 2 * crate::mf::POINT_ROOM];
                    let mut i = 0;
                    while i < xy.len() {
                        xy[i] = $key(points.xy[i]);
                        i += 1;
                    }
                    return Mf::Discrete(crate::mf::Points { xy, n: points.n });
                }
                let [a, b, c, d] = self.params();
                Mf::from_params(self.kind(), [$key(a), $key(b), $key(c), $key(d)])
            }
        }

        impl<const NT: usize> Variable<$t, NT> {
            /// Whether the terms form a chain ([`chained`]), and whether they are, besides,
            /// edge-to-edge trapezoids ([`trapezoids`]). One copy of the shapes, in this
            /// frame: a large tier's variable has room for 256 terms.
            const fn chain(&self) -> (bool, bool) {
                let mut mfs = [Mf::Singleton { c: 0.0 }; NT];
                let terms = self.terms();
                let mut i = 0;
                while i < terms.len() {
                    mfs[i] = terms[i].mf.key();
                    i += 1;
                }
                let (mfs, lo, hi) = (mfs.split_at(i).0, $key(self.lo), $key(self.hi));
                (chained(mfs, lo, hi), trapezoids(mfs, lo, hi))
            }

            /// Range, term count and shapes; with `exact`, shapes the exact centroid can use.
            /// With `may_be_empty`, no terms at all is allowed (a Sugeno input that only linear
            /// consequents use, as MATLAB allows: `NumMFs=0`).
            const fn check(
                &self,
                math: bool,
                exact: bool,
                may_be_empty: bool,
            ) -> Result<(), (Option<usize>, ErrorKind)> {
                if let Err(k) = check_range($key(self.lo), $key(self.hi), $max) {
                    return Err((None, k));
                }
                if !(may_be_empty && self.terms.given() == 0) {
                    if let Err(k) = check_terms(self.terms.given(), NT) {
                        return Err((None, k));
                    }
                }
                let terms = self.terms();
                let mut i = 0;
                while i < terms.len() {
                    let mf = &terms[i].mf;
                    if let Err(k) = check_mf(&mf.key(), math) {
                        return Err((Some(i), k));
                    }
                    if exact && !mf.is_piecewise_linear() {
                        return Err((Some(i), ErrorKind::NotPiecewiseLinear));
                    }
                    if exact && matches!(mf, Mf::Singleton { .. }) {
                        return Err((Some(i), ErrorKind::ZeroArea));
                    }
                    i += 1;
                }
                Ok(())
            }
        }

        impl<const NI: usize, const NT: usize> SugenoOutput<$t, NI, NT> {
            /// `index`: the output's; `n_inputs`: the engine's (what a formula may read).
            #[cfg_attr(not(feature = "function"), expect(unused_variables))]
            const fn check(
                &self,
                math: bool,
                index: usize,
                n_inputs: usize,
            ) -> Result<(), (Option<usize>, ErrorKind)> {
                if let Err(k) = check_sugeno_range($key(self.lo), $key(self.hi), $max) {
                    return Err((None, k));
                }
                if let Err(k) = check_terms(self.terms.given(), NT) {
                    return Err((None, k));
                }
                let terms = self.terms();
                let mut i = 0;
                while i < terms.len() {
                    let ok = match terms[i].f {
                        Crisp::Constant(c) => finite($key(c)),
                        Crisp::Tsukamoto(mf) => {
                            let key = mf.key();
                            if let Err(k) = check_mf(&key, true) {
                                return Err((Some(i), k));
                            }
                            if !mf.is_monotonic() {
                                return Err((Some(i), ErrorKind::NotMonotonic));
                            }
                            if let Mf::Sigmoid { a, .. } = key {
                                if a == 0.0 {
                                    return Err((Some(i), ErrorKind::ZeroWidth));
                                }
                            }
                            if mf.tsukamoto_needs_math() && !math {
                                return Err((Some(i), ErrorKind::NeedsMathBackend));
                            }
                            true
                        }
                        Crisp::Linear { coeffs, offset } => {
                            let mut ok = finite($key(offset));
                            let mut j = 0;
                            while j < NI {
                                ok = ok && finite($key(coeffs[j]));
                                j += 1;
                            }
                            ok
                        }
                        #[cfg(feature = "function")]
                        Crisp::Function(f) => {
                            if f.check().is_err() {
                                return Err((Some(i), ErrorKind::MalformedFormula));
                            }
                            if !f.reads_within(n_inputs, index) {
                                return Err((Some(i), ErrorKind::FormulaOperand));
                            }
                            true
                        }
                    };
                    if !ok {
                        return Err((Some(i), ErrorKind::NonFinite));
                    }
                    i += 1;
                }
                Ok(())
            }
        }

        impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize>
            RuleBase<$t, NI, NO, NT, NR>
        {
            const fn check(
                &self,
                math: bool,
                out_terms: &[usize; NO],
                out_names: &[Name; NO],
                n_outputs: usize,
                sugeno: bool,
            ) -> Result<(), ConfigError> {
                if let Err(k) = check_count(self.inputs.given(), NI) {
                    return Err(ConfigError::engine(k));
                }
                if let Err(k) = check_count(self.rules.given(), NR) {
                    return Err(ConfigError::engine(k));
                }
                if let Some(t) = self.firing_floor {
                    let t = $key(t);
                    if !(t >= 0.0 && t <= 1.0) {
                        return Err(ConfigError::engine(ErrorKind::FloorOutOfRange));
                    }
                }
                #[cfg(feature = "activation")]
                {
                    use crate::activation::Activation as A;
                    let value = match self.activation {
                        A::First { threshold, .. } | A::Last { threshold, .. } => $key(threshold),
                        A::Threshold { value, .. } => $key(value),
                        _ => 0.0,
                    };
                    if !finite(value) {
                        return Err(ConfigError::engine(ErrorKind::BadActivation));
                    }
                    // A link is the activation by the rules before, as they fire in order.
                    #[cfg(feature = "chained")]
                    if !matches!(self.activation, A::General) {
                        let rules = self.rules.as_slice();
                        let mut r = 0;
                        while r < rules.len() {
                            let mut o = 0;
                            while o < NO {
                                if !matches!(rules[r].links[o], Literal::Any) {
                                    return Err(ConfigError::rule(r, ErrorKind::BadActivation));
                                }
                                o += 1;
                            }
                            r += 1;
                        }
                    }
                }
                let inputs = self.inputs.as_slice();
                let mut i = 0;
                while i < inputs.len() {
                    let var = &inputs[i];
                    if let Err((term, k)) = var.check(math, false, sugeno) {
                        let tn = match term {
                            Some(t) => var.terms()[t].name,
                            None => Name::EMPTY,
                        };
                        return Err(at_input(i, term, var.name, tn, k));
                    }
                    i += 1;
                }
                let rules = self.rules.as_slice();
                let mut r = 0;
                while r < rules.len() {
                    let rule = &rules[r];
                    let w = $key(rule.weight);
                    if !(w >= 0.0 && w <= 1.0) {
                        return Err(ConfigError::rule(r, ErrorKind::WeightOutOfRange));
                    }
                    if let Err((k, name)) = check_rule_literals(
                        rule, inputs, out_terms, out_names, n_outputs, sugeno, math,
                    ) {
                        let mut e = ConfigError::rule(r, k);
                        e.variable = name;
                        return Err(e);
                    }
                    r += 1;
                }
                Ok(())
            }
        }

        const fn check_no_fire<const NO: usize>(
            no_fire: &[NoFire<$t>; NO],
            names: &[Name; NO],
            n_outputs: usize,
        ) -> Result<(), ConfigError> {
            let mut o = 0;
            while o < n_outputs && o < NO {
                if let NoFire::Value(v) = no_fire[o] {
                    if !finite($key(v)) {
                        return Err(at_output(
                            o,
                            None,
                            names[o],
                            Name::EMPTY,
                            ErrorKind::NonFinite,
                        ));
                    }
                }
                o += 1;
            }
            Ok(())
        }

        impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
            Mamdani<$t, NI, NO, NT, NR, P, M>
        where
            P: Copy,
            M: Math<$t>,
        {
            /// A checked engine, or an error that names the variable, term or rule at fault.
            pub const fn try_new(
                inputs: [Variable<$t, NT>; NI],
                outputs: [Variable<$t, NT>; NO],
                rules: [Rule<$t, NI, NO>; NR],
                ops: P,
                options: Options<$t, NO>,
            ) -> Result<Self, ConfigError> {
                Self::assemble(
                    Bounded::full(inputs),
                    Bounded::full(outputs),
                    Bounded::full(rules),
                    ops,
                    options,
                )
                .checked()
            }

            /// A checked engine.
            ///
            /// # Panics
            /// If the configuration is invalid (see [`Mamdani::try_new`]); in a `const` item
            /// that is a compile error whose message says what is wrong.
            pub const fn new(
                inputs: [Variable<$t, NT>; NI],
                outputs: [Variable<$t, NT>; NO],
                rules: [Rule<$t, NI, NO>; NR],
                ops: P,
                options: Options<$t, NO>,
            ) -> Self {
                match Self::try_new(inputs, outputs, rules, ops, options) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// The same engine with its rules firing only above strength `floor` (weight
            /// included), checked again: fuzzylite fires a rule only from its tolerance, 10⁻⁶,
            /// up (`fis::FUZZYLITE_FIRING_FLOOR`). `Err` if `floor` is not in [0, 1].
            pub const fn try_with_firing_floor(mut self, floor: $t) -> Result<Self, ConfigError> {
                self.base.firing_floor = Some(floor);
                self.checked()
            }

            /// The same engine with fuzzylite's activation method `activation` (feature
            /// `activation`: which rules fire once every strength is known), checked again.
            ///
            /// # Errors
            /// `ErrorKind::BadActivation` if its threshold or value is not finite, or if a rule
            /// has links (feature `chained`: a link is what the rules before it activate, as
            /// they fire in order).
            #[cfg(feature = "activation")]
            pub const fn try_with_activation(
                mut self,
                activation: crate::activation::Activation<$t>,
            ) -> Result<Self, ConfigError> {
                self.base.activation = activation;
                self.checked()
            }

            /// As `try_with_activation`.
            ///
            /// # Panics
            /// If `try_with_activation` fails; in a `const` item that is a compile error.
            #[cfg(feature = "activation")]
            pub const fn with_activation(
                self,
                activation: crate::activation::Activation<$t>,
            ) -> Self {
                match self.try_with_activation(activation) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// As `try_with_firing_floor`.
            ///
            /// # Panics
            /// If `floor` is not in [0, 1]; in a `const` item that is a compile error.
            pub const fn with_firing_floor(self, floor: $t) -> Self {
                match self.try_with_firing_floor(floor) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// The same engine with other options (defuzzifier, input and no-fire policies),
            /// checked again, or an error that names what the options break.
            pub const fn try_with_options(
                mut self,
                options: Options<$t, NO>,
            ) -> Result<Self, ConfigError> {
                self.defuzz = options.defuzz;
                self.base.input_policy = options.inputs;
                self.no_fire = options.no_fire;
                self.checked()
            }

            /// The same engine with other options, checked again: a `const` variant of a
            /// `const` engine, for example with clamped inputs,
            /// `const C: E = PAPER.with_options(PAPER.options().with_inputs(InputPolicy::Clamp));`.
            ///
            /// # Panics
            /// If the options are invalid for the engine (see [`Mamdani::try_with_options`]);
            /// in a `const` item that is a compile error whose message says what is wrong.
            pub const fn with_options(self, options: Options<$t, NO>) -> Self {
                match self.try_with_options(options) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// The engine after every check, with what the checks prove recorded in it
            /// (whether every output's terms are [`chained`], whether any shape is smooth).
            pub(crate) const fn checked(mut self) -> Result<Self, ConfigError> {
                if let Err(e) = self.check() {
                    return Err(e);
                }
                self.base.smooth =
                    any_smooth(self.base.inputs.as_slice()) || any_smooth(self.outputs.as_slice());
                let (mut chained, mut trapezoids) = (true, true);
                let (outputs, rules) = (self.outputs.as_slice(), self.base.rules.as_slice());
                let mut o = 0;
                while o < outputs.len() {
                    let (chain, edges) = outputs[o].chain();
                    chained = chained && chain;
                    trapezoids = trapezoids && edges;
                    let mut r = 0;
                    while r < rules.len() {
                        // A complement is non-zero almost everywhere.
                        if matches!(rules[r].consequent[o], Literal::Not(_)) {
                            chained = false;
                        }
                        r += 1;
                    }
                    o += 1;
                }
                self.chained = chained;
                self.trapezoids = chained && trapezoids;
                Ok(self)
            }

            /// Every check, on an assembled engine.
            const fn check(&self) -> Result<(), ConfigError> {
                if let Err(k) = check_count(self.outputs.given(), NO) {
                    return Err(ConfigError::engine(k));
                }
                if let Some(points) = self.defuzz.points() {
                    if points < 2 {
                        return Err(ConfigError::engine(ErrorKind::TooFewPoints));
                    }
                    // The sampled centroid sums μ·u over the points with |u| ≤ 8 (see
                    // `defuzz::Frame`), so the sum stays below 8·points.
                    if 8.0 * points as f64 > $max {
                        return Err(ConfigError::engine(ErrorKind::TooManyPoints));
                    }
                }
                let math = <M as Math<$t>>::AVAILABLE;
                let exact = matches!(self.defuzz, Defuzz::ExactCentroid);
                let mut out_terms = [0usize; NO];
                let mut names = [Name::EMPTY; NO];
                let outputs = self.outputs.as_slice();
                let mut o = 0;
                while o < outputs.len() {
                    let var = &outputs[o];
                    if let Err((term, k)) = var.check(math, exact, false) {
                        let tn = match term {
                            Some(t) => var.terms()[t].name,
                            None => Name::EMPTY,
                        };
                        return Err(at_output(o, term, var.name, tn, k));
                    }
                    out_terms[o] = var.terms().len();
                    names[o] = var.name;
                    o += 1;
                }
                if let Err(e) = self
                    .base
                    .check(math, &out_terms, &names, outputs.len(), false)
                {
                    return Err(e);
                }
                check_no_fire(&self.no_fire, &names, outputs.len())
            }
        }

        impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
            Sugeno<$t, NI, NO, NT, NR, P, M>
        where
            P: Copy,
            M: Math<$t>,
        {
            /// A checked engine, or an error that names the variable, term or rule at fault.
            pub const fn try_new(
                inputs: [Variable<$t, NT>; NI],
                outputs: [SugenoOutput<$t, NI, NT>; NO],
                rules: [Rule<$t, NI, NO>; NR],
                ops: P,
                options: SugenoOptions<$t, NO>,
            ) -> Result<Self, ConfigError> {
                let engine = Self::assemble(
                    Bounded::full(inputs),
                    Bounded::full(outputs),
                    Bounded::full(rules),
                    ops,
                    options,
                );
                engine.checked()
            }

            /// The engine after every check, with what the checks prove recorded in it
            /// (whether any input shape is smooth).
            pub(crate) const fn checked(mut self) -> Result<Self, ConfigError> {
                match self.check_in_place() {
                    Ok(()) => Ok(self),
                    Err(e) => Err(e),
                }
            }

            /// As [`Sugeno::checked`], in place (a run-time engine is large: no copy of it).
            pub(crate) const fn check_in_place(&mut self) -> Result<(), ConfigError> {
                if let Err(e) = self.check() {
                    return Err(e);
                }
                self.base.smooth = any_smooth(self.base.inputs.as_slice());
                Ok(())
            }

            /// A checked engine.
            ///
            /// # Panics
            /// If the configuration is invalid (see [`Sugeno::try_new`]); in a `const` item
            /// that is a compile error whose message says what is wrong.
            pub const fn new(
                inputs: [Variable<$t, NT>; NI],
                outputs: [SugenoOutput<$t, NI, NT>; NO],
                rules: [Rule<$t, NI, NO>; NR],
                ops: P,
                options: SugenoOptions<$t, NO>,
            ) -> Self {
                match Self::try_new(inputs, outputs, rules, ops, options) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// The same engine with its rules firing only above strength `floor` (weight
            /// included), checked again: fuzzylite fires a rule only from its tolerance, 10⁻⁶,
            /// up (`fis::FUZZYLITE_FIRING_FLOOR`). `Err` if `floor` is not in [0, 1].
            pub const fn try_with_firing_floor(mut self, floor: $t) -> Result<Self, ConfigError> {
                self.base.firing_floor = Some(floor);
                self.checked()
            }

            /// The same engine with fuzzylite's activation method `activation` (feature
            /// `activation`: which rules fire once every strength is known), checked again.
            ///
            /// # Errors
            /// `ErrorKind::BadActivation` if its threshold or value is not finite, or if a rule
            /// has links (feature `chained`: a link is what the rules before it activate, as
            /// they fire in order).
            #[cfg(feature = "activation")]
            pub const fn try_with_activation(
                mut self,
                activation: crate::activation::Activation<$t>,
            ) -> Result<Self, ConfigError> {
                self.base.activation = activation;
                self.checked()
            }

            /// As `try_with_activation`.
            ///
            /// # Panics
            /// If `try_with_activation` fails; in a `const` item that is a compile error.
            #[cfg(feature = "activation")]
            pub const fn with_activation(
                self,
                activation: crate::activation::Activation<$t>,
            ) -> Self {
                match self.try_with_activation(activation) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// As `try_with_firing_floor`.
            ///
            /// # Panics
            /// If `floor` is not in [0, 1]; in a `const` item that is a compile error.
            pub const fn with_firing_floor(self, floor: $t) -> Self {
                match self.try_with_firing_floor(floor) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// The same engine with other options (method, input and no-fire policies),
            /// checked again, or an error that names what the options break.
            pub const fn try_with_options(
                mut self,
                options: SugenoOptions<$t, NO>,
            ) -> Result<Self, ConfigError> {
                self.method = options.method;
                self.base.input_policy = options.inputs;
                self.no_fire = options.no_fire;
                self.checked()
            }

            /// The same engine with other options, checked again (see
            /// [`Mamdani::with_options`]).
            ///
            /// # Panics
            /// If the options are invalid for the engine; in a `const` item that is a compile
            /// error whose message says what is wrong.
            pub const fn with_options(self, options: SugenoOptions<$t, NO>) -> Self {
                match self.try_with_options(options) {
                    Ok(e) => e,
                    Err(e) => {
                        let message = e.message();
                        panic!("{}", message.as_str())
                    }
                }
            }

            /// Every check, on an assembled engine.
            pub(crate) const fn check(&self) -> Result<(), ConfigError> {
                if let Err(k) = check_count(self.outputs.given(), NO) {
                    return Err(ConfigError::engine(k));
                }
                let mut out_terms = [0usize; NO];
                let mut names = [Name::EMPTY; NO];
                let outputs = self.outputs.as_slice();
                let mut o = 0;
                while o < outputs.len() {
                    let var = &outputs[o];
                    let n_inputs = self.base.inputs.given();
                    if let Err((term, k)) = var.check(<M as Math<$t>>::AVAILABLE, o, n_inputs) {
                        let tn = match term {
                            Some(t) => var.terms()[t].name,
                            None => Name::EMPTY,
                        };
                        return Err(at_output(o, term, var.name, tn, k));
                    }
                    out_terms[o] = var.terms().len();
                    names[o] = var.name;
                    o += 1;
                }
                let math = <M as Math<$t>>::AVAILABLE;
                if let Err(e) = self
                    .base
                    .check(math, &out_terms, &names, outputs.len(), true)
                {
                    return Err(e);
                }
                check_no_fire(&self.no_fire, &names, outputs.len())
            }
        }
    };
}

const fn f32_key(x: f32) -> f64 {
    x as f64
}
const fn f64_key(x: f64) -> f64 {
    x
}

mod for_f32 {
    use super::*;
    impl_config!(f32, f32_key, f32::MAX as f64);
}
mod for_f64 {
    use super::*;
    impl_config!(f64, f64_key, f64::MAX);
}
#[cfg(feature = "fixed")]
mod for_q16 {
    use super::*;
    use crate::fixed::{Q16, q16_key};
    impl_config!(Q16, q16_key, Q16::MAX.to_f64());
}

#[cfg(test)]
mod tests {
    use super::{chained, check_mf, support};
    use crate::error::ErrorKind;
    use crate::mf::Mf;

    /// Where each piecewise-linear shape is non-zero within [0, 10], which the exact
    /// centroid's sparse path relies on (`chained`).
    #[test]
    fn supports() {
        let s = |mf: Mf<f64>| support(&mf, 0.0, 10.0);
        assert_eq!(s(Mf::rectangle(2.0, 3.0)), Some((2.0, 3.0)));
        assert_eq!(s(Mf::singleton(4.0)), Some((4.0, 4.0)));
        assert_eq!(s(Mf::triangle(-5.0, 1.0, 20.0)), Some((0.0, 10.0)));
        assert_eq!(s(Mf::gauss(1.0, 5.0)), None);
        #[cfg(feature = "discrete")]
        {
            assert_eq!(s(Mf::binary(2.0, 3.0)), Some((2.0, 10.0)));
            assert_eq!(s(Mf::binary(2.0, 1.0)), Some((0.0, 2.0)));
            assert_eq!(s(Mf::binary(2.0, 2.0)), Some((2.0, 2.0)));
            // From the first point to the last, or to the range end where it is not 0.
            let d = |xy: &[f64]| s(Mf::try_discrete(xy).unwrap());
            assert_eq!(d(&[1.0, 0.0, 2.0, 1.0, 3.0, 0.0]), Some((1.0, 3.0)));
            assert_eq!(d(&[1.0, 0.5, 2.0, 1.0, 3.0, 0.0]), Some((0.0, 3.0)));
            assert_eq!(d(&[1.0, 0.0, 2.0, 1.0, 3.0, 0.2]), Some((1.0, 10.0)));
            // Chains of them: the sparse path.
            assert!(chained(
                &[Mf::binary(5.0, 0.0), Mf::binary(5.0, 9.0)],
                0.0,
                10.0
            ));
        }
        assert!(chained(
            &[Mf::rectangle(0.0, 5.0), Mf::rectangle(5.0, 10.0)],
            0.0,
            10.0
        ));
        assert!(chained(
            &[Mf::singleton(2.0), Mf::singleton(7.0)],
            0.0,
            10.0
        ));
    }

    /// A `Discrete` term's checks: points in order (a repeated x is a jump), degrees in
    /// [0, 1], finite, 1 to 8 of them; without the feature, refused by name.
    #[test]
    fn discrete_checks() {
        if !cfg!(feature = "discrete") {
            assert_eq!(
                check_mf(&Mf::binary(1.0, 2.0), true),
                Err(ErrorKind::NeedsFeatureDiscrete)
            );
            return;
        }
        let check = |xy: &[f64]| check_mf(&Mf::try_discrete(xy).unwrap(), false);
        assert_eq!(check(&[0.0, 1.0, 1.0, 0.5, 1.0, 0.2, 2.0, 0.0]), Ok(()));
        assert_eq!(
            check(&[0.0, 1.0, 2.0, 0.5, 1.0, 0.0]),
            Err(ErrorKind::Unordered)
        );
        assert_eq!(check(&[2.0, 1.0, 1.0, 0.5]), Err(ErrorKind::Unordered));
        assert_eq!(check(&[0.0, 1.5]), Err(ErrorKind::DegreeOutOfRange));
        assert_eq!(
            check(&[0.0, 0.5, 1.0, -0.1]),
            Err(ErrorKind::DegreeOutOfRange)
        );
        assert_eq!(check(&[0.0, 0.5, f64::NAN, 0.1]), Err(ErrorKind::NonFinite));
        assert_eq!(check(&[0.0, 0.5, 1.0, f64::NAN]), Err(ErrorKind::NonFinite));
        assert_eq!(check_mf(&Mf::binary(1.0, 2.0), false), Ok(()));
        assert_eq!(
            check_mf(&Mf::binary(1.0, f64::INFINITY), false),
            Err(ErrorKind::NonFinite)
        );
        let Mf::Discrete(p) = Mf::try_discrete(&[0.0; 16]).unwrap() else {
            panic!("Discrete")
        };
        assert_eq!(
            check_mf(&Mf::Discrete(crate::mf::Points { n: 9, ..p }), false),
            Err(ErrorKind::BadPoints)
        );
    }
}
