//! From the parsed sections to the engine: every required key and section present, counts
//! as declared, rule indices within the term counts, unused term slots filled as the Rust
//! constructors fill them, and the engine's own checks, each error located on its line.

use super::{DefuzzName, FisType, Parser, Res, VarLines, fail};
use crate::bounded::Bounded;
use crate::defuzz::Defuzz;
use crate::engine::InputPolicy;
use crate::error::{ConfigError, ErrorKind, Place};
use crate::fis::{Fis, FisEngine, FisError, FisErrorKind, FisReal};
use crate::mamdani::{Mamdani, Options};
use crate::num::Math;
use crate::ops::{AggMethod, AndMethod, AndOr, ImpMethod, Ops, OrMethod};
use crate::rule::{Connective, Literal};
use crate::sugeno::{Sugeno, SugenoMethod, SugenoOptions};

impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    Parser<T, NI, NO, NT, NR>
{
    pub(super) fn finish<M: Math<T>>(self) -> Res<Fis<T, NI, NO, NT, NR, M>> {
        let s = self.sys;
        if s.header == 0 {
            return fail(1, FisErrorKind::NoSystem);
        }
        let h = s.header;
        let need = |present: bool, key: &'static str| -> Res<()> {
            if present {
                Ok(())
            } else {
                fail(h, FisErrorKind::MissingKey(key))
            }
        };
        need(s.name.is_some(), "Name")?;
        need(s.ty.is_some(), "Type")?;
        need(s.n_in.is_some(), "NumInputs")?;
        need(s.n_out.is_some(), "NumOutputs")?;
        need(s.n_rules.is_some(), "NumRules")?;
        let e = s.empty;
        // The methods' keys in errors: the file's own.
        let [and_key, or_key, imp_key, agg_key] = if s.fll {
            ["conjunction", "disjunction", "implication", "aggregation"]
        } else {
            ["AndMethod", "OrMethod", "ImpMethod", "AggMethod"]
        };
        need(s.and.is_some() || e.and != 0, "AndMethod")?;
        need(s.or.is_some() || e.or != 0, "OrMethod")?;
        need(s.imp.is_some() || e.imp != 0, "ImpMethod")?;
        need(s.agg.is_some() || e.agg != 0, "AggMethod")?;
        need(s.defuzz.is_some(), "DefuzzMethod")?;
        let (Some((name, _)), Some((ty, _)), Some((n_in, in_line)), Some((n_out, out_line))) =
            (s.name, s.ty, s.n_in, s.n_out)
        else {
            return fail(h, FisErrorKind::NoSystem);
        };
        let Some((n_rules, rules_line)) = s.n_rules else {
            return fail(h, FisErrorKind::NoSystem);
        };
        // An empty method stands as MATLAB's default until a rule is found to need it.
        let and = s.and.map_or(AndMethod::Min, |m| m.0);
        let or = s.or.map_or(OrMethod::Max, |m| m.0);
        let imp = s.imp.map_or(ImpMethod::Min, |m| m.0);
        let agg = s.agg.map_or(AggMethod::Max, |m| m.0);
        let Some((defuzz, defuzz_line)) = s.defuzz else {
            return fail(h, FisErrorKind::NoSystem);
        };

        // Sections and their keys.
        let check_var =
            |lines: &VarLines<NT>, what: &'static str, index: usize, at: usize| -> Res<()> {
                if lines.header == 0 {
                    return fail(
                        at,
                        FisErrorKind::MissingSection {
                            what,
                            index: index + 1,
                        },
                    );
                }
                let h = lines.header;
                if lines.name == 0 {
                    return fail(h, FisErrorKind::MissingKey("Name"));
                }
                if lines.range == 0 {
                    return fail(h, FisErrorKind::MissingKey("Range"));
                }
                if lines.num_mfs_line == 0 {
                    return fail(h, FisErrorKind::MissingKey("NumMFs"));
                }
                for (k, &l) in lines.mf.iter().enumerate() {
                    if k < lines.num_mfs && l == 0 {
                        return fail(h, FisErrorKind::MissingMf(k + 1));
                    }
                    if k >= lines.num_mfs && l != 0 {
                        return fail(
                            l,
                            FisErrorKind::MfIndex {
                                index: k + 1,
                                count: lines.num_mfs,
                            },
                        );
                    }
                }
                Ok(())
            };
        for (i, lines) in self.in_lines.iter().enumerate().take(n_in) {
            check_var(lines, "Input", i, in_line)?;
        }
        for (o, lines) in self.out_lines.iter().enumerate().take(n_out) {
            check_var(lines, "Output", o, out_line)?;
        }
        if self.rules_header == 0 {
            return fail(
                rules_line,
                FisErrorKind::MissingSection {
                    what: "Rules",
                    index: 0,
                },
            );
        }
        if self.n_rules != n_rules {
            return fail(
                rules_line,
                FisErrorKind::CountMismatch {
                    what: "NumRules",
                    declared: n_rules,
                    found: self.n_rules,
                },
            );
        }

        // Rule indices against the declared term counts.
        for (r, (rule, &line)) in self
            .rules
            .iter()
            .zip(&self.rule_lines)
            .enumerate()
            .take(self.n_rules)
        {
            let over = |input: bool, variable: usize, terms: usize| -> Res<()> {
                match self.over_capacity {
                    Some(o) if o.rule == r && o.input == input && o.variable == variable => fail(
                        line,
                        FisErrorKind::NoSuchTerm {
                            input,
                            variable: variable + 1,
                            term: o.term,
                            terms,
                        },
                    ),
                    _ => Ok(()),
                }
            };
            let bad = |input: bool, variable: usize, lit: Literal, terms: usize| -> Res<()> {
                match lit {
                    Literal::Is(t) | Literal::Not(t) if usize::from(t) >= terms => fail(
                        line,
                        FisErrorKind::NoSuchTerm {
                            input,
                            variable: variable + 1,
                            term: usize::from(t) + 1,
                            terms,
                        },
                    ),
                    _ => Ok(()),
                }
            };
            for (i, (&lit, lines)) in rule
                .antecedent
                .iter()
                .zip(&self.in_lines)
                .enumerate()
                .take(n_in)
            {
                over(true, i, lines.num_mfs)?;
                bad(true, i, lit, lines.num_mfs)?;
            }
            for (o, (&lit, lines)) in rule
                .consequent
                .iter()
                .zip(&self.out_lines)
                .enumerate()
                .take(n_out)
            {
                over(false, o, lines.num_mfs)?;
                bad(false, o, lit, lines.num_mfs)?;
            }
        }

        // A hybrid system's weighted outputs: those with crisp terms (`.fis`) or a weighted
        // defuzzifier (FLL; `fll_finish` records it the same way).
        let weighted: [bool; NO] = core::array::from_fn(|o| {
            self.out_lines.get(o).is_some_and(|l| l.crisp != 0) && o < n_out
        });
        #[cfg(feature = "hybrid")]
        let kind = |rule: &crate::rule::Rule<T, NI, NO>| {
            crate::fis::hybrid::rule_kind(rule, &weighted, n_out)
        };

        // Empty methods no rule needs: AND and OR join two or more antecedents, a Mamdani
        // system implies and aggregates with every rule (a hybrid one with its Mamdani rules).
        let rules = self.rules.iter().take(self.n_rules).enumerate();
        for (r, rule) in rules {
            let joined = rule
                .antecedent
                .iter()
                .take(n_in)
                .filter(|l| !matches!(l, Literal::Any))
                .count()
                >= 2;
            let mamdani = match ty {
                FisType::Mamdani => true,
                FisType::Sugeno => false,
                #[cfg(feature = "hybrid")]
                FisType::Hybrid => kind(rule) == Some(false),
            };
            for (line, key, needed) in [
                (e.and, and_key, joined && rule.connective == Connective::And),
                (e.or, or_key, joined && rule.connective == Connective::Or),
                (e.imp, imp_key, mamdani),
                (e.agg, agg_key, mamdani),
            ] {
                if line != 0 && needed {
                    return fail(line, FisErrorKind::EmptyMethod { key, rule: r + 1 });
                }
            }
        }

        let locate = |e: &ConfigError| -> usize {
            let var_line = |lines: Option<&VarLines<NT>>, term: Option<usize>| {
                let Some(l) = lines else { return h };
                let line = match term {
                    Some(t) => l.mf.get(t).copied().unwrap_or(0),
                    None if matches!(e.kind, ErrorKind::NoTerms | ErrorKind::TooManyTerms) => {
                        l.num_mfs_line
                    }
                    None => l.range,
                };
                if line == 0 { l.header } else { line }
            };
            #[cfg(feature = "activation")]
            if let (Place::Engine, Some((_, line))) = (e.place, self.activation) {
                if e.kind == ErrorKind::BadActivation {
                    return line;
                }
            }
            match e.place {
                Place::Engine if e.kind == ErrorKind::TooFewPoints => defuzz_line,
                Place::Engine => h,
                Place::Input { index, term } => var_line(self.in_lines.get(index), term),
                Place::Output { index, term } => var_line(self.out_lines.get(index), term),
                Place::Rule { index } => self.rule_lines.get(index).copied().unwrap_or(h),
            }
        };
        let config = |e: ConfigError| FisError {
            line: locate(&e),
            kind: FisErrorKind::Config(e),
        };

        let inputs = if s.clamp_inputs {
            InputPolicy::Clamp
        } else {
            InputPolicy::AsIs
        };
        // FLL follows fuzzylite, which fires a rule only from its tolerance, 10⁻⁶, up.
        let floor = s
            .fll
            .then(|| T::from_f64(crate::fis::FUZZYLITE_FIRING_FLOOR));
        let points = if s.fll { s.points } else { 101 };
        // A hybrid `.fis` file has one `DefuzzMethod`, which fuzzylite's exporter takes from
        // its first output: a weighted one leaves its Mamdani outputs MATLAB's centroid, an
        // integral one its weighted outputs the weighted average.
        let hybrid_file = ty != FisType::Mamdani && ty != FisType::Sugeno;
        let mamdani_defuzz = || match defuzz {
            DefuzzName::Centroid => Ok(Defuzz::Centroid { points }),
            DefuzzName::Bisector => Ok(Defuzz::Bisector { points }),
            DefuzzName::Mom => Ok(Defuzz::MeanOfMaximum { points }),
            DefuzzName::Som => Ok(Defuzz::SmallestOfMaximum { points }),
            DefuzzName::Lom => Ok(Defuzz::LargestOfMaximum { points }),
            DefuzzName::WtAver | DefuzzName::WtSum if hybrid_file => {
                Ok(Defuzz::Centroid { points })
            }
            DefuzzName::WtAver | DefuzzName::WtSum => fail(
                defuzz_line,
                FisErrorKind::MethodForOtherType("DefuzzMethod"),
            ),
        };
        let weighted_sum = s.weighted_sum || (hybrid_file && defuzz == DefuzzName::WtSum);
        // A hybrid `.fis` file of one kind of output is a system of that kind.
        #[cfg(feature = "hybrid")]
        let ty = match ty {
            FisType::Hybrid if weighted.iter().take(n_out).all(|w| *w) => FisType::Sugeno,
            FisType::Hybrid if !weighted.iter().any(|w| *w) => FisType::Mamdani,
            t => t,
        };
        let _ = (&weighted, weighted_sum);
        let engine = match ty {
            // Out of line: its working arrays (two engines' outputs and rules) stay out of
            // every other system's frame.
            // (fuzzylite activates each rule block apart; a hybrid system's two engines would
            // activate each kind apart even in one block.)
            #[cfg(all(feature = "hybrid", feature = "activation"))]
            FisType::Hybrid if self.activation.is_some() => {
                return fail(
                    self.activation.map_or(h, |(_, line)| line),
                    FisErrorKind::Unsupported(
                        "an activation method other than General in a hybrid system",
                    ),
                );
            }
            #[cfg(feature = "hybrid")]
            FisType::Hybrid => self.hybrid_engine(
                (n_in, n_out, n_rules),
                &weighted,
                (mamdani_defuzz()?, weighted_sum),
                (Ops { and, or, imp, agg }, inputs, floor),
                h,
                &config,
            )?,
            FisType::Mamdani => {
                let d = mamdani_defuzz()?;
                let mut e = Mamdani::assemble(
                    Bounded::first(self.inputs, n_in),
                    Bounded::first(self.m_outs, n_out),
                    Bounded::first(self.rules, n_rules),
                    Ops { and, or, imp, agg },
                    Options {
                        no_fire: self.no_fire,
                        inputs,
                        ..Options::new(d)
                    },
                );
                e.base.firing_floor = floor;
                #[cfg(feature = "activation")]
                if let Some((a, _)) = self.activation {
                    e.base.activation = a;
                }
                FisEngine::Mamdani(T::check_mamdani(e).map_err(config)?)
            }
            FisType::Sugeno => {
                let method = match defuzz {
                    DefuzzName::WtAver => SugenoMethod::WeightedAverage,
                    DefuzzName::WtSum => SugenoMethod::WeightedSum,
                    _ if hybrid_file => SugenoMethod::WeightedAverage,
                    _ => {
                        return fail(
                            defuzz_line,
                            FisErrorKind::MethodForOtherType("DefuzzMethod"),
                        );
                    }
                };
                let mut e = Sugeno::assemble(
                    Bounded::first(self.inputs, n_in),
                    Bounded::first(self.s_outs, n_out),
                    Bounded::first(self.rules, n_rules),
                    AndOr { and, or },
                    SugenoOptions {
                        no_fire: self.no_fire,
                        inputs,
                        ..SugenoOptions::matlab().with_method(method)
                    },
                );
                e.base.firing_floor = floor;
                #[cfg(feature = "activation")]
                if let Some((a, _)) = self.activation {
                    e.base.activation = a;
                }
                T::check_sugeno(&mut e).map_err(config)?;
                FisEngine::Sugeno(e)
            }
        };
        Ok(Fis { name, engine })
    }
}

#[cfg(feature = "hybrid")]
impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    Parser<T, NI, NO, NT, NR>
{
    /// A hybrid system's engine: the Mamdani outputs' engine and the weighted ones', each
    /// with its rules (`weighted`: which outputs are weighted), as `finish` checks them.
    #[inline(never)]
    fn hybrid_engine<M: Math<T>>(
        &self,
        (n_in, n_out, n_rules): (usize, usize, usize),
        weighted: &[bool; NO],
        (d, weighted_sum): (Defuzz, bool),
        (ops, inputs, floor): (
            Ops<AndMethod, OrMethod, ImpMethod, AggMethod>,
            InputPolicy,
            Option<T>,
        ),
        header: usize,
        config: &dyn Fn(ConfigError) -> FisError,
    ) -> Res<FisEngine<T, NI, NO, NT, NR, M>> {
        use crate::fis::hybrid::{FisHybrid, mamdani_placeholder, sugeno_placeholder};
        use crate::rule::Rule;
        for (lines, _) in self
            .out_lines
            .iter()
            .zip(weighted.iter().copied())
            .filter(|(_, w)| *w)
        {
            if lines.locked != 0 {
                return fail(
                    lines.locked,
                    FisErrorKind::Unsupported(
                        "lock-range on a Takagi-Sugeno output (clamping the output to its range)",
                    ),
                );
            }
        }
        let (mut m_outs, mut s_outs) = (self.m_outs, self.s_outs);
        for o in 0..n_out {
            if weighted[o] {
                m_outs[o] = mamdani_placeholder(&self.s_outs[o]);
            } else {
                s_outs[o] = sugeno_placeholder(&self.m_outs[o]);
            }
        }
        // Each kind's rules, in order, and where each came from.
        let none = Rule::new([Literal::Any; NI], [Literal::Any; NO]);
        let (mut m_rules, mut s_rules) = ([none; NR], [none; NR]);
        let (mut m_at, mut s_at) = ([0usize; NR], [0usize; NR]);
        let (mut nm, mut ns) = (0, 0);
        for (r, rule) in self.rules.iter().enumerate().take(n_rules) {
            let (rules, at, n) = match crate::fis::hybrid::rule_kind(rule, weighted, n_out) {
                Some(true) => (&mut s_rules, &mut s_at, &mut ns),
                Some(false) => (&mut m_rules, &mut m_at, &mut nm),
                None => {
                    return fail(
                        self.rule_lines.get(r).copied().unwrap_or(header),
                        FisErrorKind::Unsupported(
                            "a rule of a hybrid system concluding Mamdani and Takagi-Sugeno outputs, or naming the other kind in a link",
                        ),
                    );
                }
            };
            if let (Some(slot), Some(a)) = (rules.get_mut(*n), at.get_mut(*n)) {
                (*slot, *a) = (*rule, r);
            }
            *n += 1;
        }
        // Each engine needs a rule: a kind whose outputs no rule concludes is refused on its
        // first output's line.
        for (count, kind) in [(nm, false), (ns, true)] {
            let first = self
                .out_lines
                .iter()
                .zip(weighted)
                .take(n_out)
                .find(|(_, w)| **w == kind);
            if let (0, Some((lines, _))) = (count, first) {
                return fail(
                    lines.header,
                    FisErrorKind::Unsupported(
                        "a hybrid system whose Mamdani or Takagi-Sugeno outputs no rule concludes (each kind needs a rule here)",
                    ),
                );
            }
        }
        // A rule's errors on its own line: the engines number their rules apart.
        fn renumber(mut e: ConfigError, at: &[usize]) -> ConfigError {
            if let Place::Rule { index } = e.place {
                e.place = Place::Rule {
                    index: at.get(index).copied().unwrap_or(index),
                };
            }
            e
        }
        let method = if weighted_sum {
            SugenoMethod::WeightedSum
        } else {
            SugenoMethod::WeightedAverage
        };
        let mut m = Mamdani::assemble(
            Bounded::first(self.inputs, n_in),
            Bounded::first(m_outs, n_out),
            Bounded::first(m_rules, nm),
            ops,
            Options {
                no_fire: self.no_fire,
                inputs,
                ..Options::new(d)
            },
        );
        m.base.firing_floor = floor;
        let m = T::check_mamdani(m).map_err(|e| config(renumber(e, &m_at)))?;
        let mut e = Sugeno::assemble(
            Bounded::first(self.inputs, n_in),
            Bounded::first(s_outs, n_out),
            Bounded::first(s_rules, ns),
            AndOr {
                and: ops.and,
                or: ops.or,
            },
            SugenoOptions {
                no_fire: self.no_fire,
                inputs,
                ..SugenoOptions::matlab().with_method(method)
            },
        );
        e.base.firing_floor = floor;
        T::check_sugeno(&mut e).map_err(|e| config(renumber(e, &s_at)))?;
        let all = self.rules.get(..n_rules).unwrap_or(&[]);
        let h = FisHybrid::try_new(m, e, *weighted, all).map_err(|e| FisError {
            line: header,
            kind: FisErrorKind::Unsupported(match e {
                super::super::HybridError::Formula { .. } => {
                    "a formula reading a Mamdani output in a hybrid system (its Takagi-Sugeno outputs are computed apart)"
                }
                _ => "this hybrid system",
            }),
        })?;
        Ok(FisEngine::Hybrid(h))
    }
}

/// Without a math backend the smooth shapes are refused; everything else is the same.
#[cfg(all(test, not(any(feature = "libm", feature = "micromath"))))]
mod no_math_tests {
    use crate::error::{ErrorKind, Place};
    use crate::fis::{Fis, FisErrorKind};

    #[test]
    fn smooth_shapes_need_a_math_backend_on_their_line() {
        let text = "[System]\nName='t'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=1\n\
                    AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\n\
                    DefuzzMethod='centroid'\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\n\
                    MF1='a':'trimf',[0 0.5 1]\n[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\n\
                    MF1='b':'trimf',[0 0.5 1]\n[Rules]\n1, 1 (1) : 1\n";
        Fis::<f64, 1, 1, 1, 1>::parse(text).unwrap();
        let smooth = text.replacen(
            "MF1='a':'trimf',[0 0.5 1]",
            "MF1='a':'gaussmf',[0.2 0.5]",
            1,
        );
        let e = Fis::<f64, 1, 1, 1, 1>::parse(&smooth).unwrap_err();
        assert_eq!(e.line, 16, "{e}");
        match e.kind {
            FisErrorKind::Config(c) => assert_eq!(
                (c.kind, c.place),
                (
                    ErrorKind::NeedsMathBackend,
                    Place::Input {
                        index: 0,
                        term: Some(0)
                    }
                )
            ),
            other => panic!("{other:?}"),
        }
    }
}
