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
    if let Mf::Discrete(points) = mf {
        let mut xy = [Q16::ZERO; 2 * crate::mf::POINT_ROOM];
        let mut i = 0;
        while i < xy.len() {
            xy[i] = q(points.xy[i]);
            i += 1;
        }
        return Mf::Discrete(crate::mf::Points { xy, n: points.n });
    }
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
    let mut rules = [Rule::new(
        [crate::rule::Literal::Any; NI],
        [crate::rule::Literal::Any; NO],
    ); NR];
    let mut r = 0;
    while r < NR {
        let src = &b.rules.slots()[r];
        #[cfg_attr(not(feature = "chained"), expect(unused_mut, reason = "links to copy"))]
        let mut rule = Rule::new(src.antecedent, src.consequent)
            .with_connective(src.connective)
            .with_weight(q(src.weight));
        #[cfg(feature = "chained")]
        {
            rule.links = src.links;
        }
        rules[r] = rule;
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
        #[cfg(feature = "activation")]
        activation: {
            use crate::activation::Activation as A;
            match b.activation {
                A::General => A::General,
                A::First { rules, threshold } => A::First {
                    rules,
                    threshold: q(threshold),
                },
                A::Last { rules, threshold } => A::Last {
                    rules,
                    threshold: q(threshold),
                },
                A::Highest { rules } => A::Highest { rules },
                A::Lowest { rules } => A::Lowest { rules },
                A::Proportional => A::Proportional,
                A::Threshold { comparison, value } => A::Threshold {
                    comparison,
                    value: q(value),
                },
            }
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
            trapezoids: false,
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
        // (A formula computes in `f64` whatever the engine's type.)
        #[cfg(feature = "function")]
        Crisp::Function(f) => Crisp::Function(f),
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

#[cfg(test)]
mod tests {
    use crate::engine::{InputPolicy, NoFire};
    use crate::mamdani::{Mamdani, Options};
    use crate::mf::Mf;
    use crate::num::NoMath;
    use crate::ops::{AndOr, Ops};
    use crate::rule::{Connective, Literal, Rule};
    use crate::sugeno::{Crisp, Sugeno, SugenoMethod, SugenoOptions, SugenoOutput, SugenoTerm};
    use crate::variable::{Term, Variable};
    use crate::{Defuzz, Q16};

    /// Two inputs of three terms each, named and placed unlike the fillers (every slot of
    /// every array differs from what `quantize` starts from), in `f64` or built directly
    /// from `Q16::from_f64` of the same numbers.
    macro_rules! inputs {
        ($q:expr) => {
            [
                Variable::new(
                    "angle",
                    $q(-3.25),
                    $q(3.25),
                    [
                        Term::new("N", Mf::left_shoulder($q(-1.3), $q(0.1))),
                        Term::new("Z", Mf::triangle($q(-1.3), $q(0.1), $q(1.7))),
                        Term::new("P", Mf::right_shoulder($q(0.1), $q(1.7))),
                    ],
                ),
                Variable::new(
                    "distance",
                    $q(-0.3),
                    $q(33.3),
                    [
                        Term::new("S", Mf::left_shoulder($q(0.7), $q(5.1))),
                        Term::new("M", Mf::trapezoid($q(0.7), $q(5.1), $q(9.9), $q(20.3))),
                        Term::new("F", Mf::right_shoulder($q(9.9), $q(20.3))),
                    ],
                ),
            ]
        };
    }

    /// Rules with every connective, a negation, weights other than 1 and different
    /// consequents per output.
    macro_rules! rules {
        ($q:expr, $no:literal, $c:expr) => {
            [
                Rule::new([Literal::Is(0), Literal::Is(2)], [$c(0); $no]).with_weight($q(0.3)),
                Rule::new([Literal::Not(1), Literal::Any], [$c(1); $no])
                    .with_connective(Connective::Or)
                    .with_weight($q(0.7)),
                Rule::new([Literal::Is(2), Literal::Is(0)], [$c(2); $no]).with_weight($q(0.9)),
            ]
        };
    }

    fn lit(i: u8) -> Literal {
        Literal::Is(i)
    }

    type M<T> = Mamdani<T, 2, 3, 3, 3, Ops, NoMath>;
    type S<T> = Sugeno<T, 2, 3, 3, 3, AndOr, NoMath>;

    macro_rules! mamdani {
        ($t:ty, $q:expr) => {{
            let output = |name, lo: f64, hi: f64| {
                let x = |u: f64| $q(lo + (hi - lo) * u);
                Variable::new(
                    name,
                    x(0.0),
                    x(1.0),
                    [
                        Term::new("lo", Mf::triangle(x(0.0), x(0.1), x(0.45))),
                        Term::new("mid", Mf::triangle(x(0.2), x(0.55), x(0.8))),
                        Term::new("hi", Mf::trapezoid(x(0.6), x(0.85), x(1.0), x(1.0))),
                    ],
                )
            };
            M::<$t>::try_new(
                inputs!($q),
                [
                    output("right", -12.5, 12.5),
                    output("left", -7.3, 11.1),
                    output("third", 0.15, 1.35),
                ],
                rules!($q, 3, lit),
                Ops::MIN_MAX,
                Options::new(Defuzz::Centroid { points: 57 })
                    .with_inputs(InputPolicy::Clamp)
                    .with_no_fire(0, NoFire::Value($q(-1.1)))
                    .with_no_fire(1, NoFire::Hold),
            )
            .unwrap()
        }};
    }

    macro_rules! sugeno {
        ($t:ty, $q:expr) => {{
            let output = |name, lo: f64, hi: f64| {
                SugenoOutput::new(
                    name,
                    $q(lo),
                    $q(hi),
                    [
                        SugenoTerm::new("a", Crisp::Constant($q(lo + 0.3))),
                        SugenoTerm::new(
                            "b",
                            Crisp::Linear {
                                coeffs: [$q(0.25), $q(-0.15)],
                                offset: $q(hi - 2.2),
                            },
                        ),
                        SugenoTerm::new(
                            "c",
                            Crisp::Linear {
                                coeffs: [$q(-1.35), $q(0.05)],
                                offset: $q(0.7),
                            },
                        ),
                    ],
                )
            };
            S::<$t>::try_new(
                inputs!($q),
                [
                    output("right", -12.5, 12.5),
                    output("left", -7.3, 11.1),
                    output("third", -3.1, 4.7),
                ],
                rules!($q, 3, lit),
                AndOr::PRODUCT_PROBOR,
                SugenoOptions::matlab()
                    .with_method(SugenoMethod::WeightedSum)
                    .with_inputs(InputPolicy::Clamp)
                    .with_no_fire(1, NoFire::Value($q(2.9)))
                    .with_no_fire(2, NoFire::Hold),
            )
            .unwrap()
        }};
    }

    /// `quantize` of an `f64` engine is the engine built from the rounded numbers, every
    /// input, output, term, rule, coefficient and no-fire value of it.
    #[test]
    fn quantize_rounds_every_parameter() {
        let id = |x: f64| x;
        let m = mamdani!(f64, id);
        let direct = mamdani!(Q16, Q16::from_f64);
        assert_eq!(M::<Q16>::try_quantize(&m), Ok(direct));
        assert_eq!(M::<Q16>::quantize(&m), direct);
        let s = sugeno!(f64, id);
        let direct = sugeno!(Q16, Q16::from_f64);
        assert_eq!(S::<Q16>::try_quantize(&s), Ok(direct));
        assert_eq!(S::<Q16>::quantize(&s), direct);
        // And it evaluates as the `f64` engine does (every output fired, none replaced by its
        // no-fire value), to well under 10⁻³.
        let (mq, sq) = (M::<Q16>::quantize(&m), S::<Q16>::quantize(&s));
        for x in [[-1.0, 25.0], [0.5, 3.0], [2.0, 12.0]] {
            let xq = x.map(Q16::from_f64);
            let pairs = mq.eval(&xq).into_iter().zip(m.eval(&x));
            for (o, (q, f)) in pairs
                .chain(sq.eval(&xq).into_iter().zip(s.eval(&x)))
                .enumerate()
            {
                assert!(
                    (q.to_f64() - f).abs() < 1e-3,
                    "{x:?} output {o}: {q} vs {f}"
                );
            }
        }
        // The parts a comparison of the whole could hide behind a shared default.
        let q = M::<Q16>::quantize(&m);
        assert_eq!(q.outputs()[2].hi, Q16::from_f64(1.35));
        assert_eq!(q.rules()[1].weight(), Q16::from_f64(0.7));
    }

    /// A range that rounding to `Q16` makes empty is an error, not an engine.
    #[test]
    fn quantize_reports_what_the_rounding_broke() {
        type E<T> = Mamdani<T, 1, 1, 1, 1, Ops, NoMath>;
        let (lo, hi) = (1.0, 1.0 + 1e-7);
        let f = E::<f64>::try_new(
            [Variable::new(
                "x",
                0.0,
                1.0,
                [Term::new("a", Mf::triangle(0.0, 0.5, 1.0))],
            )],
            [Variable::new(
                "y",
                lo,
                hi,
                [Term::new("b", Mf::triangle(lo, lo, hi))],
            )],
            [Rule::new([Literal::Is(0)], [Literal::Is(0)])],
            Ops::MIN_MAX,
            Options::exact(),
        )
        .unwrap();
        let e = E::<Q16>::try_quantize(&f).unwrap_err();
        assert_eq!(e.kind, crate::error::ErrorKind::EmptyRange, "{e:?}");
    }
}
