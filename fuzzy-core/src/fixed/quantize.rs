//! `f64` engines to `Q16` ones ([`Mamdani::quantize`], [`Sugeno::quantize`]): every parameter
//! rounded to the nearest `Q16`, and the result checked again.

use super::Q16;
use crate::bounded::Bounded;
use crate::engine::{NoFire, RuleBase};
use crate::error::ConfigError;
use crate::mamdani::Mamdani;
use crate::mf::Mf;
use crate::num::Math;
use crate::rule::Rule;
use crate::sugeno::{Crisp, Sugeno, SugenoOutput, SugenoTerm};
use crate::variable::{Term, Variable};

const fn q(x: f64) -> Q16 {
    Q16::from_f64(x)
}

const fn quantize_mf(mf: Mf<f64>) -> Mf<Q16> {
    let [a, b, c, d] = mf.params();
    Mf::from_params(mf.kind(), [q(a), q(b), q(c), q(d)])
}

const fn quantize_variable<const NT: usize>(v: &Variable<f64, NT>) -> Variable<Q16, NT> {
    let filler = Term {
        name: v.name,
        mf: Mf::Singleton { c: Q16::ZERO },
    };
    let mut terms = [filler; NT];
    let mut i = 0;
    while i < NT {
        terms[i] = Term {
            name: v.terms.slots()[i].name,
            mf: quantize_mf(v.terms.slots()[i].mf),
        };
        i += 1;
    }
    Variable {
        name: v.name,
        lo: q(v.lo),
        hi: q(v.hi),
        terms: Bounded::first(terms, v.terms.given()),
    }
}

/// A filler for arrays that are then overwritten element by element.
const fn empty_variable<const NT: usize>() -> Variable<Q16, NT> {
    Variable {
        name: crate::name::Name::EMPTY,
        lo: Q16::ZERO,
        hi: Q16::ZERO,
        terms: Bounded::first(
            [Term {
                name: crate::name::Name::EMPTY,
                mf: Mf::Singleton { c: Q16::ZERO },
            }; NT],
            0,
        ),
    }
}

/// A filler for arrays that are then overwritten element by element.
const fn empty_sugeno_output<const NI: usize, const NT: usize>() -> SugenoOutput<Q16, NI, NT> {
    SugenoOutput {
        name: crate::name::Name::EMPTY,
        lo: Q16::ZERO,
        hi: Q16::ZERO,
        terms: Bounded::first(
            [SugenoTerm {
                name: crate::name::Name::EMPTY,
                f: Crisp::Constant(Q16::ZERO),
            }; NT],
            0,
        ),
    }
}

const fn quantize_no_fire<const NO: usize>(nf: &[NoFire<f64>; NO]) -> [NoFire<Q16>; NO] {
    let mut out = [NoFire::Midpoint; NO];
    let mut o = 0;
    while o < NO {
        out[o] = match nf[o] {
            NoFire::Midpoint => NoFire::Midpoint,
            NoFire::Hold => NoFire::Hold,
            NoFire::Value(v) => NoFire::Value(q(v)),
        };
        o += 1;
    }
    out
}

const fn quantize_base<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    b: &RuleBase<f64, NI, NO, NT, NR>,
) -> RuleBase<Q16, NI, NO, NT, NR> {
    let mut inputs = [empty_variable(); NI];
    let mut i = 0;
    while i < NI {
        inputs[i] = quantize_variable(&b.inputs.slots()[i]);
        i += 1;
    }
    let mut rules = [Rule {
        antecedent: [crate::rule::Literal::Any; NI],
        consequent: [crate::rule::Literal::Any; NO],
        connective: crate::rule::Connective::And,
        weight: Q16::ONE,
    }; NR];
    let mut r = 0;
    while r < NR {
        let src = &b.rules.slots()[r];
        rules[r] = Rule {
            antecedent: src.antecedent,
            consequent: src.consequent,
            connective: src.connective,
            weight: q(src.weight),
        };
        r += 1;
    }
    RuleBase {
        inputs: Bounded::first(inputs, b.inputs.given()),
        rules: Bounded::first(rules, b.rules.given()),
        input_policy: b.input_policy,
        smooth: true,
        firing_floor: match b.firing_floor {
            Some(t) => Some(q(t)),
            None => None,
        },
    }
}

impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Mamdani<Q16, NI, NO, NT, NR, P, M>
where
    P: Copy,
    M: Math<Q16>,
{
    /// `engine` with every parameter rounded to the nearest [`Q16`] (any math backend `M`),
    /// checked again; an error names what the rounding broke (a range that became empty, ...).
    pub const fn try_quantize<M2>(
        engine: &Mamdani<f64, NI, NO, NT, NR, P, M2>,
    ) -> Result<Self, ConfigError> {
        let mut outputs = [empty_variable(); NO];
        let mut o = 0;
        while o < NO {
            outputs[o] = quantize_variable(&engine.outputs.slots()[o]);
            o += 1;
        }
        let e = Self {
            base: quantize_base(&engine.base),
            outputs: Bounded::first(outputs, engine.outputs.given()),
            ops: engine.ops,
            defuzz: engine.defuzz,
            no_fire: quantize_no_fire(&engine.no_fire),
            chained: false,
            math: core::marker::PhantomData,
        };
        e.checked()
    }

    /// As [`Mamdani::try_quantize`].
    ///
    /// # Panics
    /// If the rounded configuration is invalid; in a `const` item that is a compile error.
    pub const fn quantize<M2>(engine: &Mamdani<f64, NI, NO, NT, NR, P, M2>) -> Self {
        match Self::try_quantize(engine) {
            Ok(e) => e,
            Err(e) => {
                let message = e.message();
                panic!("{}", message.as_str())
            }
        }
    }
}

const fn quantize_crisp<const NI: usize>(c: Crisp<f64, NI>) -> Crisp<Q16, NI> {
    match c {
        Crisp::Constant(v) => Crisp::Constant(q(v)),
        Crisp::Tsukamoto(mf) => Crisp::Tsukamoto(quantize_mf(mf)),
        Crisp::Linear { coeffs, offset } => {
            let mut out = [Q16::ZERO; NI];
            let mut i = 0;
            while i < NI {
                out[i] = q(coeffs[i]);
                i += 1;
            }
            Crisp::Linear {
                coeffs: out,
                offset: q(offset),
            }
        }
    }
}

const fn quantize_sugeno_output<const NI: usize, const NT: usize>(
    v: &SugenoOutput<f64, NI, NT>,
) -> SugenoOutput<Q16, NI, NT> {
    let mut terms = [SugenoTerm {
        name: v.name,
        f: Crisp::Constant(Q16::ZERO),
    }; NT];
    let mut i = 0;
    while i < NT {
        terms[i] = SugenoTerm {
            name: v.terms.slots()[i].name,
            f: quantize_crisp(v.terms.slots()[i].f),
        };
        i += 1;
    }
    SugenoOutput {
        name: v.name,
        lo: q(v.lo),
        hi: q(v.hi),
        terms: Bounded::first(terms, v.terms.given()),
    }
}

impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>
    Sugeno<Q16, NI, NO, NT, NR, P, M>
where
    P: Copy,
    M: Math<Q16>,
{
    /// `engine` with every parameter rounded to the nearest [`Q16`] (any math backend `M`),
    /// checked again.
    pub const fn try_quantize<M2>(
        engine: &Sugeno<f64, NI, NO, NT, NR, P, M2>,
    ) -> Result<Self, ConfigError> {
        let mut outputs = [empty_sugeno_output(); NO];
        let mut o = 0;
        while o < NO {
            outputs[o] = quantize_sugeno_output(&engine.outputs.slots()[o]);
            o += 1;
        }
        let e = Self {
            base: quantize_base(&engine.base),
            outputs: Bounded::first(outputs, engine.outputs.given()),
            ops: engine.ops,
            method: engine.method,
            no_fire: quantize_no_fire(&engine.no_fire),
            math: core::marker::PhantomData,
        };
        e.checked()
    }

    /// As [`Sugeno::try_quantize`].
    ///
    /// # Panics
    /// If the rounded configuration is invalid; in a `const` item that is a compile error.
    pub const fn quantize<M2>(engine: &Sugeno<f64, NI, NO, NT, NR, P, M2>) -> Self {
        match Self::try_quantize(engine) {
            Ok(e) => e,
            Err(e) => {
                let message = e.message();
                panic!("{}", message.as_str())
            }
        }
    }
}
