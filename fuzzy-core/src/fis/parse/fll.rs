//! The FLL reader: fuzzylite's own language, read line by line into the `.fis` parser's
//! state, then checked and built by the same [`Parser::finish`].
//!
//! fuzzylite's importer (`FllImporter.cpp`) is the reference: `key: value` lines, `#`
//! comments, the blocks `Engine`, `InputVariable`, `OutputVariable` and `RuleBlock`, each
//! taking the lines after it; rules in words (`if x is a and y is not b then z is c with
//! 0.5`), parsed against the variables declared before them.

mod fcl;

use super::lex::{integer, number};
use super::{DefuzzName, EmptyMethods, FisType, Parser, Res, fail, name_of};
use crate::engine::NoFire;
use crate::fis::{Fis, FisErrorKind, FisReal, FisWarning, FisWarningKind};
use crate::mf::{Mf, MfKind};
use crate::name::Name;
use crate::num::Math;
use crate::ops::{AggMethod, AndMethod, ImpMethod, OrMethod};
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::{Crisp, SugenoTerm};
use crate::variable::Term;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Block {
    Engine,
    Input(usize),
    Output(usize),
    Rules,
}

/// A setting with the line it was given on; `Some((None, line))` is `none`.
type Setting<V> = Option<(Option<V>, usize)>;

/// An output's defuzzifier: the method, its resolution (integral ones), its line.
#[derive(Clone, Copy, Debug)]
struct Defuzzifier {
    name: DefuzzName,
    points: u16,
    line: usize,
    /// A weighted defuzzifier's type: `Some(true)` Tsukamoto, `Some(false)` TakagiSugeno,
    /// `None` Automatic (the terms tell).
    tsukamoto: Option<bool>,
}

/// What an output block gave, beyond the parser's own state.
#[derive(Clone, Copy, Debug, Default)]
struct OutputBlock {
    aggregation: Setting<AggMethod>,
    defuzzifier: Option<Defuzzifier>,
    /// The first line of a shape term and of a `Constant`/`Linear` one (0: none).
    shape_line: usize,
    crisp_line: usize,
    /// The lines of `default:` and `lock-previous:` (each at most once).
    default: usize,
    lock_previous: usize,
    /// The line of `lock-range: true` (0: not locked).
    locked: usize,
}

/// The state of an FLL read beyond the `.fis` parser's.
struct Fll<const NO: usize> {
    block: Option<Block>,
    n_in: usize,
    n_out: usize,
    outputs: [OutputBlock; NO],
    conjunction: Setting<AndMethod>,
    disjunction: Setting<OrMethod>,
    implication: Setting<ImpMethod>,
    /// The current block's implication: it must agree with `implication` if the block has
    /// a rule that concludes a Mamdani output (Takagi-Sugeno ones ignore it, as fuzzylite
    /// does, so a hybrid system's Takagi-Sugeno block may say `none`); checked when the block
    /// ends, wherever in it the key stands.
    block_implication: Setting<ImpMethod>,
    /// Whether the current block has a rule that concludes a Mamdani output.
    block_mamdani: bool,
    /// The first input's `lock-range` and its line; every input must agree.
    lock_range: Option<(bool, usize)>,
    /// The first `Linear` term: its line and the number of inputs it was read against.
    linear: Option<(usize, usize)>,
    /// How many rule blocks (an activation method other than `General` needs one: fuzzylite
    /// activates each block apart).
    blocks: usize,
    /// The line of the first rule that names a variable twice (read as one rule per repeated
    /// proposition, exact only with disjunction Maximum; 0: none).
    split: usize,
}

/// fuzzylite's words for `true` and `false`.
fn boolean(value: &str, line: usize) -> Res<bool> {
    match value {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => fail(line, FisErrorKind::Syntax("true or false")),
    }
}

/// A name: one word, at most [`crate::NAME_CAPACITY`] bytes.
fn word(value: &str, line: usize) -> Res<Name> {
    if value.split_whitespace().count() > 1 {
        return fail(line, FisErrorKind::Syntax("a name without spaces"));
    }
    name(value, line)
}

/// A name of at most [`crate::NAME_CAPACITY`] bytes without control characters (which
/// neither format can hold).
fn name(value: &str, line: usize) -> Res<Name> {
    if value.chars().any(char::is_control) {
        return fail(
            line,
            FisErrorKind::Syntax("a name without control characters"),
        );
    }
    Name::try_new(value).ok_or(crate::fis::FisError {
        line,
        kind: FisErrorKind::NameTooLong,
    })
}

/// A method's name against `table`, `none` for none.
fn method<V: Copy>(
    value: &str,
    key: &'static str,
    table: &[(&str, V)],
    line: usize,
) -> Res<Option<V>> {
    if value == "none" {
        return Ok(None);
    }
    table
        .iter()
        .find(|(n, _)| *n == value)
        .map(|&(_, v)| Some(v))
        .ok_or(crate::fis::FisError {
            line,
            kind: FisErrorKind::UnknownMethod {
                key,
                name: name_of(value.get(..crate::NAME_CAPACITY).unwrap_or(value)),
            },
        })
}

const T_NORMS: [(&str, AndMethod); 7] = [
    ("Minimum", AndMethod::Min),
    ("AlgebraicProduct", AndMethod::Product),
    ("EinsteinProduct", AndMethod::EinsteinProduct),
    ("HamacherProduct", AndMethod::HamacherProduct),
    ("BoundedDifference", AndMethod::BoundedDifference),
    ("DrasticProduct", AndMethod::DrasticProduct),
    ("NilpotentMinimum", AndMethod::NilpotentMinimum),
];
const IMPLICATIONS: [(&str, ImpMethod); 7] = [
    ("Minimum", ImpMethod::Min),
    ("AlgebraicProduct", ImpMethod::Product),
    ("EinsteinProduct", ImpMethod::EinsteinProduct),
    ("HamacherProduct", ImpMethod::HamacherProduct),
    ("BoundedDifference", ImpMethod::BoundedDifference),
    ("DrasticProduct", ImpMethod::DrasticProduct),
    ("NilpotentMinimum", ImpMethod::NilpotentMinimum),
];
const S_NORMS: [(&str, OrMethod); 8] = [
    ("Maximum", OrMethod::Max),
    ("AlgebraicSum", OrMethod::ProbOr),
    ("BoundedSum", OrMethod::BoundedSum),
    ("EinsteinSum", OrMethod::EinsteinSum),
    ("HamacherSum", OrMethod::HamacherSum),
    ("DrasticSum", OrMethod::DrasticSum),
    ("NilpotentMaximum", OrMethod::NilpotentMaximum),
    ("NormalizedSum", OrMethod::NormalizedSum),
];
const AGGREGATIONS: [(&str, AggMethod); 9] = [
    ("Maximum", AggMethod::Max),
    ("AlgebraicSum", AggMethod::ProbOr),
    ("UnboundedSum", AggMethod::Sum),
    ("BoundedSum", AggMethod::BoundedSum),
    ("EinsteinSum", AggMethod::EinsteinSum),
    ("HamacherSum", AggMethod::HamacherSum),
    ("DrasticSum", AggMethod::DrasticSum),
    ("NilpotentMaximum", AggMethod::NilpotentMaximum),
    ("NormalizedSum", AggMethod::NormalizedSum),
];

/// A shape from fuzzylite's term name and parameters; `Ok(None)` for `Constant` and
/// `Linear`, which the caller reads.
fn shape<T: FisReal>(ty: &str, params: &str, line: usize) -> Res<Option<Mf<T>>> {
    let unsupported = |what| fail(line, FisErrorKind::Unsupported(what));
    let kind = match ty {
        "Constant" | "Linear" => return Ok(None),
        "Ramp" => MfKind::RightShoulder,
        #[cfg(feature = "function")]
        "Function" => return Ok(None),
        #[cfg(not(feature = "function"))]
        "Function" => {
            return unsupported("fuzzylite's Function term (fuzzy-core's feature `function`)");
        }
        _ => match MfKind::ALL.into_iter().find(|k| k.fll_name() == ty) {
            Some(k) => k,
            None => return fail(line, FisErrorKind::UnknownMf(name_of(ty))),
        },
    };
    let arity = kind.arity();
    let mut fll = [T::ZERO; MfKind::PARAM_ROOM + 1];
    let mut n = 0usize;
    for tok in params.split_whitespace() {
        let x = number::<T>(tok, line)?;
        if let Some(slot) = fll.get_mut(n) {
            *slot = x;
        }
        n = n.saturating_add(1);
    }
    if n != arity && n != arity + 1 && kind != MfKind::Discrete {
        return fail(
            line,
            FisErrorKind::ParamCount {
                expected: arity,
                found: n,
            },
        );
    }
    if kind == MfKind::Discrete {
        return super::discrete(&fll, n, line).map(Some);
    }
    if n == arity + 1 && fll.get(arity) != Some(&T::ONE) {
        return unsupported("a term height other than 1 (fuzzylite's last parameter)");
    }
    let (a, b) = (fll[0], fll[1]);
    if kind == MfKind::Binary
        && (b == T::from_f64(f64::INFINITY) || b == T::from_f64(f64::NEG_INFINITY))
    {
        // fuzzylite's `Binary start inf` (or `-inf`): any point on that side says the same.
        let step = a.abs().max(T::ONE);
        let side = if b > a { a + step } else { a - step };
        return Ok(Some(Mf::binary(a, side)));
    }
    if ty == "Ramp" {
        // Rising from 0 at `start` to 1 at `end`, or falling if end < start.
        return Ok(Some(if a < b {
            Mf::right_shoulder(a, b)
        } else if b < a {
            Mf::left_shoulder(b, a)
        } else {
            return unsupported("a Ramp with start = end (0 everywhere in fuzzylite)");
        }));
    }
    if kind == MfKind::Trapezoid {
        let inf = T::from_f64(f64::INFINITY);
        // fuzzylite's open shoulders, `Trapezoid -inf -inf c d` and `Trapezoid a b inf inf`.
        if a == -inf && b == -inf {
            return Ok(Some(Mf::left_shoulder(fll[2], fll[3])));
        }
        if fll[2] == inf && fll[3] == inf {
            return Ok(Some(Mf::right_shoulder(a, b)));
        }
    }
    let mut p = [T::ZERO; MfKind::MAX_ARITY];
    for (i, &j) in kind.fll_order().iter().enumerate().take(arity) {
        if let (Some(slot), Some(&x)) = (p.get_mut(j), fll.get(i)) {
            *slot = x;
        }
    }
    Ok(Some(Mf::from_params(kind, p)))
}

pub(in crate::fis) fn parse<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M,
>(
    text: &str,
    warn: &mut dyn FnMut(FisWarning),
) -> Res<Fis<T, NI, NO, NT, NR, M>>
where
    T: FisReal,
    M: Math<T>,
{
    let (mut p, mut f) = start::<T, NI, NO, NT, NR>();
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut last = 1;
    for (i, raw) in text.lines().enumerate() {
        let no = i.saturating_add(1);
        last = no;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let Some((key, value)) = line.split_once(':') else {
            return fail(no, FisErrorKind::Syntax("key: value"));
        };
        p.fll_line(&mut f, no, key.trim(), value.trim())?;
    }
    p.fll_finish(&mut f, last, warn)?;
    p.finish()
}

/// fuzzylite's activation method `value` (`First 2 0.5`, `Threshold >= 0.3`, `Highest`):
/// its name and parameters, with fuzzylite's defaults where none are given.
#[cfg(feature = "activation")]
fn activation<T: FisReal>(value: &str, no: usize) -> Res<crate::activation::Activation<T>> {
    use crate::activation::{Activation, Comparison};
    let mut words = value.split_whitespace();
    let method = words.next().unwrap_or("");
    let params: heapless::Vec<&str, 3> = words.by_ref().take(3).collect();
    let count = |expected: usize| {
        fail(
            no,
            FisErrorKind::ParamCount {
                expected,
                found: params.len(),
            },
        )
    };
    // A count of rules: a whole number (fuzzylite truncates a fraction; refused here).
    let rules = |tok: &str| {
        u16::try_from(integer(tok, no)?).or_else(|_| fail(no, FisErrorKind::BadInteger))
    };
    Ok(match (method, params.as_slice()) {
        ("General", []) => Activation::General,
        ("Proportional", []) => Activation::Proportional,
        ("First" | "Last", []) => first_or_last(method, 1, T::ZERO),
        ("First" | "Last", [n, t]) => first_or_last(method, rules(n)?, number::<T>(t, no)?),
        ("Highest", []) => Activation::Highest { rules: 1 },
        ("Lowest", []) => Activation::Lowest { rules: 1 },
        ("Highest", [n]) => Activation::Highest { rules: rules(n)? },
        ("Lowest", [n]) => Activation::Lowest { rules: rules(n)? },
        ("Threshold", []) => Activation::Threshold {
            comparison: Comparison::GreaterOrEqual,
            value: T::ZERO,
        },
        ("Threshold", [c, v]) => {
            let Some(&comparison) = Comparison::ALL.iter().find(|k| k.symbol() == *c) else {
                return fail(
                    no,
                    FisErrorKind::Syntax("a comparison: <, <=, ==, !=, >= or >"),
                );
            };
            Activation::Threshold {
                comparison,
                value: number::<T>(v, no)?,
            }
        }
        ("General" | "Proportional", _) => return count(0),
        ("First" | "Last" | "Threshold", _) => return count(2),
        _ => return count(1),
    })
}

#[cfg(feature = "activation")]
fn first_or_last<T>(method: &str, rules: u16, threshold: T) -> crate::activation::Activation<T> {
    use crate::activation::Activation;
    if method == "First" {
        Activation::First { rules, threshold }
    } else {
        Activation::Last { rules, threshold }
    }
}

/// Reads FCL (IEC 61131-7, as fuzzylite writes it; see `fcl.rs`): translated into FLL's
/// statements, so with FLL's semantics (fuzzylite's firing threshold included).
pub(in crate::fis) fn parse_fcl<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M,
>(
    text: &str,
) -> Res<Fis<T, NI, NO, NT, NR, M>>
where
    T: FisReal,
    M: Math<T>,
{
    let (mut p, mut f) = start::<T, NI, NO, NT, NR>();
    let last = p.fcl(&mut f, text)?;
    // (FCL has no resolutions, the one thing FLL's reader warns of.)
    p.fll_finish(&mut f, last, &mut |_| {})?;
    p.finish()
}

/// A fresh parser and FLL state.
fn start<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>()
-> (Parser<T, NI, NO, NT, NR>, Fll<NO>) {
    (
        Parser::<T, NI, NO, NT, NR>::new(),
        Fll {
            block: None,
            n_in: 0,
            n_out: 0,
            outputs: [OutputBlock::default(); NO],
            conjunction: None,
            disjunction: None,
            implication: None,
            block_implication: None,
            block_mamdani: false,
            lock_range: None,
            linear: None,
            split: 0,
            blocks: 0,
        },
    )
}

impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    Parser<T, NI, NO, NT, NR>
{
    fn fll_line(&mut self, f: &mut Fll<NO>, no: usize, key: &str, value: &str) -> Res<()> {
        if matches!(
            key,
            "Engine" | "InputVariable" | "OutputVariable" | "RuleBlock"
        ) {
            close_rules(f)?;
        }
        match key {
            "Engine" => {
                if self.sys.header != 0 {
                    return fail(no, FisErrorKind::DuplicateSection);
                }
                if f.block.is_some() {
                    return fail(no, FisErrorKind::Syntax("Engine: before the other blocks"));
                }
                self.sys.header = no;
                self.sys.name = Some((name(value, no)?, no));
                f.block = Some(Block::Engine);
                return Ok(());
            }
            "InputVariable" => {
                let i = f.n_in;
                let (Some(var), Some(lines)) = (self.inputs.get_mut(i), self.in_lines.get_mut(i))
                else {
                    return fail(
                        no,
                        FisErrorKind::TooMany {
                            what: "inputs",
                            found: i + 1,
                            capacity: NI,
                        },
                    );
                };
                if f.linear.is_some() {
                    // A Linear term has one coefficient per input declared before it.
                    return fail(
                        no,
                        FisErrorKind::Unsupported(
                            "an input declared after a Linear term (its coefficients are per input before it)",
                        ),
                    );
                }
                var.name = word(value, no)?;
                (lines.header, lines.name, lines.num_mfs_line) = (no, no, no);
                f.n_in += 1;
                f.block = Some(Block::Input(i));
                return Ok(());
            }
            "OutputVariable" => {
                let o = f.n_out;
                let (Some(m), Some(s), Some(lines)) = (
                    self.m_outs.get_mut(o),
                    self.s_outs.get_mut(o),
                    self.out_lines.get_mut(o),
                ) else {
                    return fail(
                        no,
                        FisErrorKind::TooMany {
                            what: "outputs",
                            found: o + 1,
                            capacity: NO,
                        },
                    );
                };
                let name = word(value, no)?;
                (m.name, s.name) = (name, name);
                (lines.header, lines.name, lines.num_mfs_line) = (no, no, no);
                f.n_out += 1;
                f.block = Some(Block::Output(o));
                return Ok(());
            }
            "RuleBlock" => {
                if self.rules_header == 0 {
                    self.rules_header = no;
                }
                f.block = Some(Block::Rules);
                f.blocks += 1;
                (f.block_implication, f.block_mamdani) = (None, false);
                return Ok(());
            }
            _ => {}
        }
        match f.block {
            None if key == "description" => Ok(()),
            None => fail(
                no,
                FisErrorKind::Syntax("a block: Engine, InputVariable, OutputVariable or RuleBlock"),
            ),
            Some(Block::Engine) if key == "description" => Ok(()),
            Some(Block::Engine) => fail(no, FisErrorKind::UnknownKey),
            Some(Block::Input(i)) => self.fll_variable(f, no, key, value, (true, i)),
            Some(Block::Output(o)) => self.fll_variable(f, no, key, value, (false, o)),
            Some(Block::Rules) => self.fll_rule_block(f, no, key, value),
        }
    }

    fn fll_variable(
        &mut self,
        f: &mut Fll<NO>,
        no: usize,
        key: &str,
        value: &str,
        (input, index): (bool, usize),
    ) -> Res<()> {
        let lines = if input {
            self.in_lines.get_mut(index)
        } else {
            self.out_lines.get_mut(index)
        };
        let Some(lines) = lines else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        match key {
            "description" => Ok(()),
            "enabled" => {
                if lines.enabled != 0 {
                    return fail(no, FisErrorKind::DuplicateKey);
                }
                lines.enabled = no;
                if boolean(value, no)? {
                    Ok(())
                } else {
                    fail(
                        no,
                        FisErrorKind::Unsupported("a disabled variable (enabled: false)"),
                    )
                }
            }
            "range" => {
                if lines.range != 0 {
                    return fail(no, FisErrorKind::DuplicateKey);
                }
                lines.range = no;
                let mut it = value.split_whitespace();
                let (Some(a), Some(b), None) = (it.next(), it.next(), it.next()) else {
                    let found = value.split_whitespace().count();
                    return fail(no, FisErrorKind::ParamCount { expected: 2, found });
                };
                let (lo, hi) = (number::<T>(a, no)?, number::<T>(b, no)?);
                if input {
                    if let Some(v) = self.inputs.get_mut(index) {
                        (v.lo, v.hi) = (lo, hi);
                    }
                } else if let (Some(m), Some(s)) =
                    (self.m_outs.get_mut(index), self.s_outs.get_mut(index))
                {
                    (m.lo, m.hi, s.lo, s.hi) = (lo, hi, lo, hi);
                }
                Ok(())
            }
            "lock-range" => {
                if lines.lock_range != 0 {
                    return fail(no, FisErrorKind::DuplicateKey);
                }
                lines.lock_range = no;
                let lock = boolean(value, no)?;
                if input {
                    match f.lock_range {
                        None => f.lock_range = Some((lock, no)),
                        Some((first, _)) if first == lock => {}
                        Some(_) => {
                            return fail(
                                no,
                                FisErrorKind::Unsupported(
                                    "lock-range on some inputs and not others (this engine clamps all inputs or none)",
                                ),
                            );
                        }
                    }
                } else if let (true, Some(out)) = (lock, f.outputs.get_mut(index)) {
                    // A Mamdani output is always within its range; a Sugeno one is checked
                    // once the type is known.
                    out.locked = no;
                }
                Ok(())
            }
            "term" => self.fll_term(f, no, value, (input, index)),
            _ if input => fail(no, FisErrorKind::UnknownKey),
            _ => self.fll_output_key(f, no, key, value, index),
        }
    }

    fn fll_output_key(
        &mut self,
        f: &mut Fll<NO>,
        no: usize,
        key: &str,
        value: &str,
        o: usize,
    ) -> Res<()> {
        let (Some(out), Some(no_fire)) = (f.outputs.get_mut(o), self.no_fire.get_mut(o)) else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        match key {
            "aggregation" | "accumulation" => {
                if out.aggregation.is_some() {
                    return fail(no, FisErrorKind::DuplicateKey);
                }
                let m = method(value, "aggregation", &AGGREGATIONS, no)?;
                out.aggregation = Some((m, no));
            }
            "defuzzifier" => {
                if out.defuzzifier.is_some() {
                    return fail(no, FisErrorKind::DuplicateKey);
                }
                let mut it = value.split_whitespace();
                let name = it.next().unwrap_or("");
                let arg = it.next();
                let mut tsukamoto = None;
                if it.next().is_some() {
                    return fail(
                        no,
                        FisErrorKind::Syntax("a defuzzifier and at most one parameter"),
                    );
                }
                let integral = match name {
                    "Centroid" => Some(DefuzzName::Centroid),
                    "Bisector" => Some(DefuzzName::Bisector),
                    "MeanOfMaximum" => Some(DefuzzName::Mom),
                    "SmallestOfMaximum" => Some(DefuzzName::Som),
                    "LargestOfMaximum" => Some(DefuzzName::Lom),
                    _ => None,
                };
                let (name, points) = if let Some(d) = integral {
                    // fuzzylite's default resolution is 100.
                    let points = match arg {
                        None => 100,
                        Some(a) => {
                            let n = integer(a, no)?;
                            u16::try_from(n).map_err(|_| crate::fis::FisError {
                                line: no,
                                kind: FisErrorKind::TooMany {
                                    what: "points of resolution",
                                    found: n,
                                    capacity: usize::from(u16::MAX),
                                },
                            })?
                        }
                    };
                    (d, points)
                } else {
                    let d = match name {
                        "WeightedAverage" => DefuzzName::WtAver,
                        "WeightedSum" => DefuzzName::WtSum,
                        _ => {
                            return fail(
                                no,
                                FisErrorKind::UnknownMethod {
                                    key: "defuzzifier",
                                    name: name_of(name.get(..crate::NAME_CAPACITY).unwrap_or(name)),
                                },
                            );
                        }
                    };
                    tsukamoto = match arg {
                        None | Some("Automatic") => None,
                        Some("TakagiSugeno") => Some(false),
                        Some("Tsukamoto") => Some(true),
                        Some(_) => {
                            return fail(
                                no,
                                FisErrorKind::Syntax("Automatic, TakagiSugeno or Tsukamoto"),
                            );
                        }
                    };
                    (d, 0)
                };
                out.defuzzifier = Some(Defuzzifier {
                    name,
                    points,
                    line: no,
                    tsukamoto,
                });
            }
            "default" => {
                if out.default != 0 {
                    return fail(no, FisErrorKind::DuplicateKey);
                }
                out.default = no;
                let x = number::<T>(value, no)?;
                if !x.is_nan() {
                    if !x.is_finite() {
                        return fail(no, FisErrorKind::Syntax("a finite number, or nan for none"));
                    }
                    if !matches!(no_fire, NoFire::Hold) {
                        *no_fire = NoFire::Value(x);
                    }
                }
            }
            "lock-previous" | "lock-valid" => {
                if out.lock_previous != 0 {
                    return fail(no, FisErrorKind::DuplicateKey);
                }
                out.lock_previous = no;
                if boolean(value, no)? {
                    *no_fire = NoFire::Hold;
                }
            }
            _ => return fail(no, FisErrorKind::UnknownKey),
        }
        Ok(())
    }

    fn fll_term(
        &mut self,
        f: &mut Fll<NO>,
        no: usize,
        value: &str,
        (input, index): (bool, usize),
    ) -> Res<()> {
        let mut words = value.split_whitespace();
        let (Some(name), Some(ty)) = (words.next(), words.next()) else {
            return fail(no, FisErrorKind::Syntax("term: name Type parameters"));
        };
        let name = word(name, no)?;
        // The parameters: what follows the name and the type.
        let mut params = value.trim_start();
        for w in [name.as_str(), ty] {
            params = params.get(w.len()..).unwrap_or("").trim_start();
        }
        let lines = if input {
            self.in_lines.get_mut(index)
        } else {
            self.out_lines.get_mut(index)
        };
        let Some(lines) = lines else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        let k = lines.num_mfs;
        let Some(line_slot) = lines.mf.get_mut(k) else {
            return fail(
                no,
                FisErrorKind::TooMany {
                    what: "membership functions",
                    found: k + 1,
                    capacity: NT,
                },
            );
        };
        *line_slot = no;
        lines.num_mfs = k + 1;
        lines.mfs_seen = k + 1;
        let mf = shape::<T>(ty, params, no)?;
        let filler_mf = Mf::Singleton { c: T::ZERO };
        if input {
            let Some(mf) = mf else {
                return fail(no, FisErrorKind::MfForOtherType);
            };
            if let Some(v) = self.inputs.get_mut(index) {
                v.terms.set_len(k + 1);
                if let Some(slot) = v.terms.slots_mut().get_mut(k) {
                    *slot = Term { name, mf };
                }
            }
            return Ok(());
        }
        // (Read before the output is borrowed: it names the variables before it.)
        #[cfg(feature = "function")]
        let formula = match ty {
            "Function" => Some(Crisp::Function(super::formula(
                params,
                &self.inputs,
                &self.s_outs,
                index,
                no,
            )?)),
            _ => None,
        };
        // (Without the feature `shape` refuses `Function`.)
        #[cfg(not(feature = "function"))]
        let formula: Option<Crisp<T, NI>> = None;
        let (Some(m), Some(s), Some(out)) = (
            self.m_outs.get_mut(index),
            self.s_outs.get_mut(index),
            f.outputs.get_mut(index),
        ) else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        // Both term lists get the name; the kind not used is checked in `fll_finish`.
        let crisp = match mf {
            Some(_) => {
                if out.shape_line == 0 {
                    out.shape_line = no;
                }
                Crisp::Constant(T::ZERO)
            }
            None => {
                if out.crisp_line == 0 {
                    out.crisp_line = no;
                }
                if ty == "Constant" {
                    let mut it = params.split_whitespace();
                    let (Some(c), None) = (it.next(), it.next()) else {
                        let found = params.split_whitespace().count();
                        return fail(no, FisErrorKind::ParamCount { expected: 1, found });
                    };
                    Crisp::Constant(number::<T>(c, no)?)
                } else if let Some(f) = formula {
                    f
                } else {
                    let n_in = f.n_in;
                    if f.linear.is_none() {
                        f.linear = Some((no, n_in));
                    }
                    let found = params.split_whitespace().count();
                    let expected = n_in + 1;
                    if found != expected {
                        return fail(no, FisErrorKind::ParamCount { expected, found });
                    }
                    let mut coeffs = [T::ZERO; NI];
                    let mut offset = T::ZERO;
                    for (j, tok) in params.split_whitespace().enumerate() {
                        let x = number::<T>(tok, no)?;
                        match coeffs.get_mut(j) {
                            Some(c) if j < n_in => *c = x,
                            _ => offset = x,
                        }
                    }
                    Crisp::Linear { coeffs, offset }
                }
            }
        };
        m.terms.set_len(k + 1);
        s.terms.set_len(k + 1);
        if let Some(slot) = m.terms.slots_mut().get_mut(k) {
            *slot = Term {
                name,
                mf: mf.unwrap_or(filler_mf),
            };
        }
        if let Some(slot) = s.terms.slots_mut().get_mut(k) {
            *slot = SugenoTerm { name, f: crisp };
        }
        Ok(())
    }

    fn fll_rule_block(&mut self, f: &mut Fll<NO>, no: usize, key: &str, value: &str) -> Res<()> {
        match key {
            "description" => Ok(()),
            "enabled" => {
                if boolean(value, no)? {
                    Ok(())
                } else {
                    fail(
                        no,
                        FisErrorKind::Unsupported("a disabled rule block (enabled: false)"),
                    )
                }
            }
            "conjunction" => {
                let m = method(value, "conjunction", &T_NORMS, no)?;
                agree(&mut f.conjunction, m, no)
            }
            "disjunction" => {
                let m = method(value, "disjunction", &S_NORMS, no)?;
                agree(&mut f.disjunction, m, no)
            }
            "implication" => {
                let m = method(value, "implication", &IMPLICATIONS, no)?;
                agree(&mut f.block_implication, m, no)
            }
            // (`Highest 2`, `Threshold > 0.5`: a method and its parameters.)
            "activation" => {
                let method = value.split_whitespace().next().unwrap_or("");
                if !matches!(
                    method,
                    "General"
                        | "First"
                        | "Last"
                        | "Highest"
                        | "Lowest"
                        | "Proportional"
                        | "Threshold"
                ) {
                    return fail(
                        no,
                        FisErrorKind::UnknownMethod {
                            key: "activation",
                            name: name_of(value.get(..crate::NAME_CAPACITY).unwrap_or(value)),
                        },
                    );
                }
                #[cfg(feature = "activation")]
                {
                    use crate::activation::Activation;
                    let a = activation::<T>(value, no)?;
                    match self.activation {
                        Some((old, _)) if old != a => {
                            return fail(
                                no,
                                FisErrorKind::Unsupported(
                                    "rule blocks with different activation methods",
                                ),
                            );
                        }
                        None if a != Activation::General => self.activation = Some((a, no)),
                        _ => {}
                    }
                    Ok(())
                }
                #[cfg(not(feature = "activation"))]
                if method == "General" {
                    Ok(())
                } else {
                    fail(
                        no,
                        FisErrorKind::Unsupported(
                            "an activation method other than General (every rule fires, as in MATLAB; the others need fuzzy-core's feature `activation`)",
                        ),
                    )
                }
            }
            "rule" => self.fll_rule(f, no, value),
            _ => fail(no, FisErrorKind::UnknownKey),
        }
    }

    /// A rule in words: `if` propositions joined by one of `and`/`or`, `then` conclusions
    /// joined by `and`, an optional `with` weight.
    fn fll_rule(&mut self, f: &mut Fll<NO>, no: usize, text: &str) -> Res<()> {
        if text.contains(['(', ')']) {
            return fail(
                no,
                FisErrorKind::Unsupported(
                    "parentheses in a rule (a rule here is one AND or one OR of propositions)",
                ),
            );
        }
        let (n_in, n_out) = (f.n_in, f.n_out);
        let mut rule = Rule::new([Literal::Any; NI], [Literal::Any; NO]);
        let mut words = text.split_whitespace().peekable();
        if words.next() != Some("if") {
            return fail(no, FisErrorKind::Syntax("'if' at the start of the rule"));
        }
        let syntax = |what| fail(no, FisErrorKind::Syntax(what));
        let mut connective = None;
        let mut propositions = 0usize;
        let mut any = false;
        let mut never = false;
        let mut seen = [false; NI];
        #[cfg(feature = "chained")]
        let mut seen_links = [false; NO];
        // Propositions on a variable named before in the rule (fuzzylite's `Laundry`:
        // `if Detergent is usual or Detergent is less_than_usual`).
        let mut repeats = heapless::Vec::<(Side, usize, Literal), 8>::new();
        // One connective per rule: the first `and` or `or` sets it.
        let next_connective = |slot: &mut Option<Connective>, c: Connective| match *slot {
            Some(old) if old != c => fail(
                no,
                FisErrorKind::Unsupported(
                    "'and' and 'or' in one rule (a rule here is one AND or one OR)",
                ),
            ),
            _ => {
                *slot = Some(c);
                Ok(())
            }
        };
        loop {
            let Some(var) = words.next() else {
                return syntax("a variable after 'if', 'and' or 'or'");
            };
            // An input, or (feature `chained`) an output: a link.
            let input = self
                .inputs
                .iter()
                .take(n_in)
                .position(|v| v.name.as_str() == var);
            let output = || {
                self.m_outs
                    .iter()
                    .take(n_out)
                    .position(|v| v.name.as_str() == var)
            };
            let (side, v) = match (input, output()) {
                (Some(i), _) => (Side::Input, i),
                (None, Some(o)) => (Side::Link, o),
                (None, None) => {
                    return fail(
                        no,
                        FisErrorKind::UnknownVariable(name_of(
                            var.get(..crate::NAME_CAPACITY).unwrap_or(var),
                        )),
                    );
                }
            };
            if side == Side::Link {
                #[cfg(not(feature = "chained"))]
                return fail(
                    no,
                    FisErrorKind::Unsupported(
                        "an output variable in a rule's antecedent (a chained system: \
                         fuzzy-core's feature `chained`)",
                    ),
                );
                // fuzzylite combines a Takagi-Sugeno output's activations by its aggregation
                // if it has one; a Sugeno engine here has none (the sum).
                #[cfg(feature = "chained")]
                if f.outputs.get(v).is_some_and(|out| {
                    let weighted = out
                        .defuzzifier
                        .is_some_and(|d| matches!(d.name, DefuzzName::WtAver | DefuzzName::WtSum));
                    weighted && matches!(out.aggregation, Some((Some(_), _)))
                }) {
                    return fail(
                        no,
                        FisErrorKind::Unsupported(
                            "a link to a Takagi-Sugeno output with an aggregation (fuzzylite combines its activations by it; a Sugeno engine here sums them: give it aggregation: none)",
                        ),
                    );
                }
            }
            if words.next() != Some("is") {
                return syntax("'is' after the variable");
            }
            let (chain, term) = self.fll_hedged_term(&mut words, no, side, v)?;
            let lit = antecedent_literal(chain, term, no, &mut any, &mut never)?;
            #[cfg(feature = "chained")]
            let (seen, slots) = if side == Side::Link {
                (&mut seen_links[..], &mut rule.links[..])
            } else {
                (&mut seen[..], &mut rule.antecedent[..])
            };
            #[cfg(not(feature = "chained"))]
            let (seen, slots) = (&mut seen[..], &mut rule.antecedent[..]);
            // A variable again (`if D is a or D is b`): a rule of its own, below.
            let again = seen.get(v).copied().unwrap_or(false);
            if let Some(s) = seen.get_mut(v) {
                *s = true;
            }
            if again {
                if repeats.push((side, v, lit)).is_err() {
                    return fail(
                        no,
                        FisErrorKind::Unsupported(
                            "more than 8 repeated variables in a rule's antecedent",
                        ),
                    );
                }
            } else if let Some(slot) = slots.get_mut(v) {
                *slot = lit;
            }
            propositions += 1;
            match words.next() {
                Some("then") => break,
                Some("and") => next_connective(&mut connective, Connective::And)?,
                Some("or") => next_connective(&mut connective, Connective::Or)?,
                _ => return syntax("'and', 'or' or 'then' after a proposition"),
            }
        }
        if let Some(c) = connective {
            rule.connective = c;
        }
        let Some(c) = super::any_connective(rule.connective, any, never, propositions) else {
            return fail(
                no,
                FisErrorKind::Unsupported(
                    "'any' in an OR rule, or 'not any' with other propositions",
                ),
            );
        };
        rule.connective = c;
        let mut seen = [false; NO];
        let mut carried = Chain::default();
        loop {
            let Some(var) = words.next() else {
                return syntax("a variable after 'then' or 'and'");
            };
            let Some(o) = self
                .m_outs
                .iter()
                .take(n_out)
                .position(|v| v.name.as_str() == var)
            else {
                return fail(
                    no,
                    FisErrorKind::UnknownVariable(name_of(
                        var.get(..crate::NAME_CAPACITY).unwrap_or(var),
                    )),
                );
            };
            if words.next() != Some("is") {
                return syntax("'is' after the variable");
            }
            let (chain, term) = self.fll_hedged_term(&mut words, no, Side::Consequent, o)?;
            let Some(t) = term else {
                return fail(no, FisErrorKind::Unsupported("'any' in a consequent"));
            };
            let lit = match chain.conclusion(t, &mut carried) {
                Ok(lit) => lit,
                Err(why) => return fail(no, FisErrorKind::Unsupported(why)),
            };
            match seen.get_mut(o) {
                Some(s) if *s => {
                    return fail(
                        no,
                        FisErrorKind::Unsupported("a variable twice in a rule's consequent"),
                    );
                }
                Some(s) => *s = true,
                None => {}
            }
            if let Some(slot) = rule.consequent.get_mut(o) {
                *slot = lit;
            }
            match words.next() {
                None => break,
                Some("and") => {}
                Some("with") => {
                    let (Some(w), None) = (words.next(), words.next()) else {
                        return syntax("one number after 'with'");
                    };
                    rule.weight = number::<T>(w, no)?;
                    break;
                }
                _ => return syntax("'and' or 'with' after a conclusion"),
            }
        }
        // The block's implication counts where the rule concludes a Mamdani output.
        let weighted = |out: &OutputBlock| {
            out.defuzzifier
                .is_some_and(|d| matches!(d.name, DefuzzName::WtAver | DefuzzName::WtSum))
        };
        let concluded = || {
            rule.consequent
                .iter()
                .zip(&f.outputs)
                .take(n_out)
                .filter(|(l, _)| !matches!(l, Literal::Any))
        };
        let integral = concluded().any(|(_, out)| !weighted(out));
        if integral && concluded().any(|(_, out)| weighted(out)) {
            return fail(
                no,
                FisErrorKind::Unsupported(
                    "a rule concluding Mamdani and Takagi-Sugeno outputs (of a hybrid system: a rule of each)",
                ),
            );
        }
        f.block_mamdani |= integral;
        if !repeats.is_empty() {
            // An OR is the maximum of its propositions, and an output aggregated by the
            // maximum takes the maximum of what its rules conclude, whatever the implication:
            // `if D is a or D is b then C is c` concludes what `if D is a then C is c` and
            // `if D is b then C is c` do. Exact only so (checked here and, for the
            // disjunction, when the file ends); and a repeated link must not see what the
            // first of the rules concludes.
            let maximum = concluded().all(|(_, out)| {
                !weighted(out) && matches!(out.aggregation, Some((Some(AggMethod::Max), _)))
            });
            let self_link = repeats.iter().any(|&(side, v, _)| {
                side == Side::Link && !matches!(rule.consequent.get(v), Some(Literal::Any) | None)
            });
            if rule.connective != Connective::Or || !maximum || self_link {
                return fail(
                    no,
                    FisErrorKind::Unsupported(
                        "a variable twice in a rule's antecedent (read only in an OR rule whose outputs are Mamdani ones aggregated by Maximum, with disjunction Maximum: as one rule per repeated proposition)",
                    ),
                );
            }
            if f.split == 0 {
                f.split = no;
            }
        }
        if !repeats.is_empty() && propositions - repeats.len() == 1 {
            // (One proposition left: the connective of a rule of one, as read alone.)
            rule.connective = Connective::And;
        }
        self.fll_store_rule(rule, no)?;
        for &(side, v, lit) in &repeats {
            let mut r = rule;
            r.connective = Connective::And;
            r.antecedent = [Literal::Any; NI];
            #[cfg(feature = "chained")]
            {
                r.links = [Literal::Any; NO];
            }
            #[cfg(feature = "chained")]
            let slots = if side == Side::Link {
                &mut r.links[..]
            } else {
                &mut r.antecedent[..]
            };
            #[cfg(not(feature = "chained"))]
            let slots = {
                let _ = side;
                &mut r.antecedent[..]
            };
            if let Some(slot) = slots.get_mut(v) {
                *slot = lit;
            }
            self.fll_store_rule(r, no)?;
        }
        Ok(())
    }

    fn fll_store_rule(&mut self, rule: Rule<T, NI, NO>, no: usize) -> Res<()> {
        let (Some(slot), Some(line_slot)) = (
            self.rules.get_mut(self.n_rules),
            self.rule_lines.get_mut(self.n_rules),
        ) else {
            return fail(
                no,
                FisErrorKind::TooMany {
                    what: "rules",
                    found: self.n_rules + 1,
                    capacity: NR,
                },
            );
        };
        *slot = rule;
        *line_slot = no;
        self.n_rules += 1;
        Ok(())
    }

    /// The hedges and the term after `is` (`side`: an input's, a conclusion's or a link's,
    /// whose terms are an output's): the hedges as written, and the term's index
    /// (`None` for `any`, which has no term).
    fn fll_hedged_term<'a>(
        &self,
        words: &mut impl Iterator<Item = &'a str>,
        no: usize,
        side: Side,
        v: usize,
    ) -> Res<(Chain, Option<u8>)> {
        let input = side == Side::Input;
        let mut chain = Chain::default();
        loop {
            let Some(w) = words.next() else {
                return fail(no, FisErrorKind::Syntax("a term after 'is'"));
            };
            match w {
                "any" if side != Side::Consequent => return Ok((chain, None)),
                "any" => return fail(no, FisErrorKind::Unsupported("'any' in a consequent")),
                "not" | "very" | "somewhat" | "extremely" | "seldom" => {
                    if let Err(why) = chain.push(w) {
                        return fail(no, FisErrorKind::Unsupported(why));
                    }
                }
                term => {
                    let terms = if input {
                        self.inputs.get(v).map(|x| (x.name, x.terms()))
                    } else {
                        self.m_outs.get(v).map(|x| (x.name, x.terms()))
                    };
                    let Some((variable, terms)) = terms else {
                        return fail(no, FisErrorKind::UnknownSection);
                    };
                    let k = terms.iter().position(|t| t.name.as_str() == term);
                    let Some(k) = k.and_then(|k| u8::try_from(k).ok()) else {
                        return fail(
                            no,
                            FisErrorKind::UnknownTerm {
                                variable,
                                term: name_of(term.get(..crate::NAME_CAPACITY).unwrap_or(term)),
                            },
                        );
                    };
                    return Ok((chain, Some(k)));
                }
            }
        }
    }

    /// The engine type from the defuzzifiers, the operators from the blocks, and what the
    /// `.fis` part of the parser needs to build the engine.
    fn fll_finish(
        &mut self,
        f: &mut Fll<NO>,
        last: usize,
        warn: &mut dyn FnMut(FisWarning),
    ) -> Res<()> {
        close_rules(f)?;
        let h = if self.sys.header == 0 {
            1
        } else {
            self.sys.header
        };
        self.sys.header = h;
        if self.sys.name.is_none() {
            self.sys.name = Some((Name::EMPTY, h));
        }
        if f.n_in == 0 {
            return fail(h, FisErrorKind::ZeroCount("inputs"));
        }
        if f.n_out == 0 {
            return fail(h, FisErrorKind::ZeroCount("outputs"));
        }
        if self.n_rules == 0 {
            return fail(
                if self.rules_header == 0 {
                    last
                } else {
                    self.rules_header
                },
                FisErrorKind::ZeroCount("rules"),
            );
        }
        for (lines, _) in self.in_lines.iter().zip(0..f.n_in) {
            if lines.range == 0 {
                return fail(lines.header, FisErrorKind::MissingKey("range"));
            }
        }
        // The type: every output's defuzzifier integral (Mamdani) or weighted (Sugeno); both
        // kinds, fuzzylite's hybrid (feature `hybrid`), each kind's outputs agreeing.
        let mut ty = None;
        let mut kinds = [false; NO];
        let mut first: Option<(Defuzzifier, Setting<AggMethod>)> = None;
        #[cfg(feature = "hybrid")]
        let mut first_other: Option<(Defuzzifier, Setting<AggMethod>)> = None;
        #[cfg_attr(
            not(feature = "hybrid"),
            expect(unused_mut, reason = "set with `hybrid`")
        )]
        let mut both = false;
        for (o, (out, lines)) in f
            .outputs
            .iter()
            .zip(&self.out_lines)
            .take(f.n_out)
            .enumerate()
        {
            if lines.range == 0 {
                return fail(lines.header, FisErrorKind::MissingKey("range"));
            }
            let Some(d) = out.defuzzifier else {
                return fail(lines.header, FisErrorKind::MissingKey("defuzzifier"));
            };
            let t = if matches!(d.name, DefuzzName::WtAver | DefuzzName::WtSum) {
                FisType::Sugeno
            } else {
                FisType::Mamdani
            };
            if let Some(k) = kinds.get_mut(o) {
                *k = t == FisType::Sugeno;
            }
            match ty {
                Some(old) if old != t => {
                    #[cfg(not(feature = "hybrid"))]
                    return fail(
                        d.line,
                        FisErrorKind::Unsupported(
                            "Mamdani and Takagi-Sugeno outputs in one engine (fuzzylite's hybrid: fuzzy-core's feature `hybrid`)",
                        ),
                    );
                    #[cfg(feature = "hybrid")]
                    {
                        both = true;
                    }
                }
                _ => ty = Some(t),
            }
            match t {
                FisType::Mamdani if out.crisp_line != 0 => {
                    return fail(out.crisp_line, FisErrorKind::MfForOtherType);
                }
                // Shapes in a weighted output: Tsukamoto (fuzzylite: `Automatic` infers it
                // from the terms). One kind per output.
                FisType::Sugeno if out.shape_line != 0 && out.crisp_line != 0 => {
                    return fail(
                        out.shape_line.max(out.crisp_line),
                        FisErrorKind::Unsupported(
                            "shape and crisp terms in one weighted-average output (Tsukamoto and Takagi-Sugeno)",
                        ),
                    );
                }
                FisType::Sugeno if out.shape_line != 0 && d.tsukamoto == Some(false) => {
                    return fail(
                        d.line,
                        FisErrorKind::Unsupported(
                            "TakagiSugeno with shape terms (fuzzylite would take their degree at the rule's strength; Tsukamoto inverts them)",
                        ),
                    );
                }
                FisType::Sugeno if out.shape_line == 0 && d.tsukamoto == Some(true) => {
                    return fail(
                        d.line,
                        FisErrorKind::Unsupported("Tsukamoto with constant or linear terms"),
                    );
                }
                FisType::Sugeno if out.locked != 0 => {
                    return fail(
                        out.locked,
                        FisErrorKind::Unsupported(
                            "lock-range: true on a Takagi-Sugeno output (clamping the output to its range)",
                        ),
                    );
                }
                _ => {}
            }
            // One defuzzifier and one aggregation for all outputs (of each kind, in a hybrid
            // system); of resolutions that differ, the largest (with a warning: the others'
            // outputs are sampled finer).
            // (`first` for the first output's kind, `first_other` for the other.)
            #[cfg(feature = "hybrid")]
            let first = if ty == Some(t) {
                &mut first
            } else {
                &mut first_other
            };
            #[cfg(not(feature = "hybrid"))]
            let first = &mut first;
            match *first {
                None => *first = Some((d, out.aggregation)),
                Some((d0, a0)) => {
                    let same_agg =
                        a0.map(|a| a.0) == out.aggregation.map(|a| a.0) || t == FisType::Sugeno;
                    if d0.name == d.name && d0.points != d.points && same_agg {
                        // (Warned of below, once the largest is known.)
                        let points = d0.points.max(d.points);
                        *first = Some((Defuzzifier { points, ..d0 }, a0));
                    } else if d0.name != d.name || !same_agg {
                        return fail(
                            d.line,
                            FisErrorKind::Unsupported(
                                "outputs with different defuzzifiers or aggregations (this engine has one of each)",
                            ),
                        );
                    }
                }
            }
        }
        let (Some(mut ty), Some((mut d, mut agg))) = (ty, first) else {
            return fail(h, FisErrorKind::ZeroCount("outputs"));
        };
        // Each integral output of a smaller resolution than the one read, on its line.
        let integral = |d: &Defuzzifier| !matches!(d.name, DefuzzName::WtAver | DefuzzName::WtSum);
        let read = f
            .outputs
            .iter()
            .take(f.n_out)
            .filter_map(|out| out.defuzzifier.filter(integral))
            .map(|d| d.points)
            .max();
        for out in f.outputs.iter().take(f.n_out) {
            if let (Some(o), Some(read)) = (out.defuzzifier.filter(integral), read) {
                if o.points < read {
                    warn(FisWarning {
                        line: o.line,
                        kind: FisWarningKind::Resolution {
                            given: o.points,
                            read,
                        },
                    });
                }
            }
        }
        #[cfg_attr(
            not(feature = "hybrid"),
            expect(unused_mut, reason = "set with `hybrid`")
        )]
        let mut weighted_sum = false;
        #[cfg(feature = "hybrid")]
        if let (true, Some((other, other_agg))) = (both, first_other) {
            // The Mamdani outputs' defuzzifier and aggregation for the system; the weighted
            // ones' method apart.
            let weighted = if ty == FisType::Sugeno {
                let w = d;
                (d, agg) = (other, other_agg);
                w
            } else {
                other
            };
            weighted_sum = weighted.name == DefuzzName::WtSum;
            ty = FisType::Hybrid;
            for ((lines, &w), out) in self.out_lines.iter_mut().zip(&kinds).zip(&f.outputs) {
                let line = out.defuzzifier.map_or(lines.header, |d| d.line);
                (lines.crisp, lines.shape) = if w { (line, 0) } else { (0, line) };
            }
        }
        let _ = (both, &mut ty, &mut d, &mut agg);
        if ty != FisType::Mamdani {
            // A weighted output of shapes: Tsukamoto terms.
            for (o, out) in f.outputs.iter().enumerate().take(f.n_out) {
                if out.shape_line == 0 || !kinds.get(o).copied().unwrap_or(false) {
                    continue;
                }
                if let (Some(m), Some(s)) = (self.m_outs.get(o), self.s_outs.get_mut(o)) {
                    let n = m.terms.given();
                    for (st, mt) in s
                        .terms
                        .slots_mut()
                        .iter_mut()
                        .zip(m.terms.as_slice())
                        .take(n)
                    {
                        st.f = Crisp::Tsukamoto(mt.mf);
                    }
                }
            }
        }
        let s = &mut self.sys;
        s.fll = true;
        s.points = d.points;
        s.clamp_inputs = f.lock_range.is_some_and(|(lock, _)| lock);
        s.ty = Some((ty, h));
        s.n_in = Some((f.n_in, h));
        s.n_out = Some((f.n_out, h));
        s.n_rules = Some((self.n_rules, self.rules_header));
        s.defuzz = Some((d.name, d.line));
        s.weighted_sum = weighted_sum;
        let rules = self.rules_header;
        let mut empty = EmptyMethods::default();
        // A method not given, or `none`, stands as MATLAB's default until a rule needs it.
        fn put<V: Copy>(
            s: Setting<V>,
            slot: &mut Option<(V, usize)>,
            empty: &mut usize,
            at: usize,
        ) {
            match s {
                Some((Some(v), line)) => *slot = Some((v, line)),
                Some((None, line)) => *empty = line,
                None => *empty = at,
            }
        }
        #[cfg(feature = "activation")]
        if let Some((_, line)) = self.activation {
            if f.split != 0 {
                // The rules read apart would be activated apart.
                return fail(
                    f.split,
                    FisErrorKind::Unsupported(
                        "a variable twice in a rule's antecedent with an activation method other than General",
                    ),
                );
            }
            if f.blocks > 1 {
                return fail(
                    line,
                    FisErrorKind::Unsupported(
                        "an activation method other than General in a system of several rule blocks (fuzzylite activates each block apart; this engine has one)",
                    ),
                );
            }
        }
        if f.split != 0 && matches!(f.disjunction, Some((Some(m), _)) if m != OrMethod::Max) {
            return fail(
                f.split,
                FisErrorKind::Unsupported(
                    "a variable twice in a rule's antecedent with a disjunction other than Maximum",
                ),
            );
        }
        put(f.conjunction, &mut s.and, &mut empty.and, rules);
        put(f.disjunction, &mut s.or, &mut empty.or, rules);
        if ty == FisType::Sugeno {
            // Takagi-Sugeno outputs use neither (fuzzylite ignores them too).
            s.imp = Some((ImpMethod::Product, rules));
            s.agg = Some((AggMethod::Sum, rules));
        } else {
            put(f.implication, &mut s.imp, &mut empty.imp, rules);
            let at = self.out_lines.first().map_or(h, |l| l.header);
            put(agg, &mut s.agg, &mut empty.agg, at);
        }
        s.empty = empty;
        Ok(())
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "round trips and these outputs are exact")]
mod tests;

/// The hedges of one proposition, as written (feature `hedges`: any chain of fuzzylite's
/// hedges; without it, `not` alone).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Chain {
    #[cfg(feature = "hedges")]
    hedges: crate::hedge::Hedges,
    #[cfg(not(feature = "hedges"))]
    not: bool,
}

/// Ends a rule block (if one is open): its implication counts if it has a Mamdani rule.
fn close_rules<const NO: usize>(f: &mut Fll<NO>) -> Res<()> {
    if let (Some(Block::Rules), true, Some((m, line))) =
        (f.block, f.block_mamdani, f.block_implication)
    {
        agree(&mut f.implication, m, line)?;
    }
    f.block_mamdani = false;
    Ok(())
}

/// Every block must agree with the first on each operator (this engine has one).
fn agree<V: PartialEq + Copy>(slot: &mut Setting<V>, v: Option<V>, no: usize) -> Res<()> {
    match *slot {
        Some((old, _)) if old != v => fail(
            no,
            FisErrorKind::Unsupported(
                "rule blocks with different operators (this engine has one set)",
            ),
        ),
        Some(_) => Ok(()),
        None => {
            *slot = Some((v, no));
            Ok(())
        }
    }
}

/// Where a proposition stands: its variable's kind and whether `any` may follow `is`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    /// An input in an antecedent.
    Input,
    /// An output in a consequent.
    Consequent,
    /// An output in an antecedent (feature `chained`; refused without it).
    Link,
}

/// The literal of an antecedent's proposition with hedges `chain` on `term` (`None`: `any`);
/// records in `any` and `never` whether it was `any` or `not any`.
fn antecedent_literal(
    chain: Chain,
    term: Option<u8>,
    no: usize,
    any: &mut bool,
    never: &mut bool,
) -> Res<Literal> {
    let negated = chain.is_not();
    if term.is_none() && !(chain.is_empty() || negated) {
        return fail(
            no,
            FisErrorKind::Unsupported("hedges other than 'not' on 'any'"),
        );
    }
    Ok(match term {
        None => {
            *any = true;
            *never |= negated;
            Literal::Any
        }
        Some(t) => chain.literal(t),
    })
}

impl Chain {
    /// Appends hedge `word` (one of fuzzylite's names).
    fn push(&mut self, word: &str) -> Result<(), &'static str> {
        #[cfg(feature = "hedges")]
        {
            use crate::hedge::{Hedge, Hedges};
            let h = Hedge::from_name(word).ok_or("an unknown hedge")?;
            // Written outermost first: the new one is inside the ones before.
            self.hedges = Hedges::new(&[h])
                .then(self.hedges)
                .ok_or("more than 5 hedges on one term")?;
            Ok(())
        }
        #[cfg(not(feature = "hedges"))]
        match word {
            "not" if !self.not => {
                self.not = true;
                Ok(())
            }
            "not" => Err("'not not' in a rule (hedges need the feature `hedges`)"),
            _ => Err(
                "hedges other than 'not' and 'any' (very, somewhat, extremely, seldom; with the feature `hedges` they are read)",
            ),
        }
    }

    fn is_empty(self) -> bool {
        self == Self::default()
    }

    /// Whether it is `not` alone.
    fn is_not(self) -> bool {
        #[cfg(feature = "hedges")]
        return self.hedges == crate::hedge::Hedges::new(&[crate::hedge::Hedge::Not]);
        #[cfg(not(feature = "hedges"))]
        self.not
    }

    /// Term `t` under these hedges, in an antecedent.
    fn literal(self, t: u8) -> Literal {
        if self.is_not() {
            return Literal::Not(t);
        }
        #[cfg(feature = "hedges")]
        return Literal::hedged(t, self.hedges);
        #[cfg(not(feature = "hedges"))]
        Literal::Is(t)
    }

    /// Term `t` under these hedges in a conclusion, after the hedges `carried` from the
    /// earlier conclusions of the rule: fuzzylite's `Consequent::modify` hedges the rule's
    /// degree in place, so a conclusion's hedges apply to every later one too. `not` alone
    /// is MATLAB's complement ([`Literal::Not`]) and carries nothing.
    fn conclusion(self, t: u8, carried: &mut Self) -> Result<Literal, &'static str> {
        if self.is_not() {
            return if carried.is_empty() {
                Ok(Literal::Not(t))
            } else {
                Err(
                    "'not' in a conclusion after a hedged one (fuzzylite would carry the hedges into it)",
                )
            };
        }
        #[cfg(feature = "hedges")]
        {
            if self.hedges.has_not() {
                return Err("'not' with other hedges in a conclusion");
            }
            carried.hedges = carried
                .hedges
                .then(self.hedges)
                .ok_or("more than 5 hedges on one conclusion, with those fuzzylite carries from the earlier conclusions")?;
            Ok(Literal::hedged(t, carried.hedges))
        }
        #[cfg(not(feature = "hedges"))]
        {
            let _ = carried;
            Ok(Literal::Is(t))
        }
    }
}
