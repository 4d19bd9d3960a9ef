//! The `.fis` reader: one pass over the lines, fixed-size state, no allocation.
//!
//! Text is read line by line: [`lex`] splits a line into names, brackets and numbers, this
//! module files each `[Section]` and `key=value` into the parser's state, and [`assemble`]
//! checks that state and builds the engine, each error on the line at fault.

mod assemble;
mod fll;
mod lex;
#[cfg(all(test, any(feature = "libm", feature = "micromath")))]
mod tests;

use lex::{
    WHOLE_LIMIT, bracket, end, integer, is, mf_parts, number, params, quoted_only, strip_comment,
    tokens, whole,
};

use super::{Fis, FisError, FisErrorKind, FisReal, FisWarning, FisWarningKind};
use crate::bounded::Bounded;
use crate::engine::NoFire;
use crate::mf::{Mf, MfKind};
use crate::name::Name;
use crate::num::Math;
use crate::ops::{AggMethod, AndMethod, ImpMethod, OrMethod};
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::{Crisp, SugenoOutput, SugenoTerm};
use crate::variable::{Term, Variable};

type Res<V> = Result<V, FisError>;

/// The connective that gives a rule with fuzzylite's `any` among its `propositions` (`never`:
/// a `not any` among them) fuzzylite's degree, from the connective `c` it was read with; `None`
/// where none does. `x is any` is 1: in an OR of others the OR would be 1, not the others' OR
/// (and `not any`, 0, would make an AND 0). Alone, `any` is an AND of nothing (1; an OR of
/// nothing would be 0) and `not any` an OR of nothing (0). Both readers, `.fis` and FLL.
pub(super) const fn any_connective(
    c: Connective,
    any: bool,
    never: bool,
    propositions: usize,
) -> Option<Connective> {
    if any && propositions > 1 && (matches!(c, Connective::Or) || never) {
        None
    } else if never {
        Some(Connective::Or)
    } else if any && propositions == 1 {
        Some(Connective::And)
    } else {
        Some(c)
    }
}

const fn fail<V>(line: usize, kind: FisErrorKind) -> Res<V> {
    Err(FisError { line, kind })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FisType {
    Mamdani,
    Sugeno,
    /// fuzzylite's hybrid (feature `hybrid`): each output Mamdani or weighted by its terms
    /// (`.fis`) or its defuzzifier (FLL).
    #[cfg(feature = "hybrid")]
    Hybrid,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum DefuzzName {
    Centroid,
    Bisector,
    Mom,
    Som,
    Lom,
    WtAver,
    WtSum,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Section {
    System,
    Input(usize),
    Output(usize),
    Rules,
}

/// A value with the line it was given on.
type At<V> = Option<(V, usize)>;

/// Where the parts of one variable were given (0: not yet).
#[derive(Clone, Copy, Debug)]
struct VarLines<const NT: usize> {
    header: usize,
    name: usize,
    range: usize,
    num_mfs_line: usize,
    num_mfs: usize,
    /// Whether an `MFk` line beyond `NumMFs` was warned of.
    mfs_beyond: bool,
    /// The lines of the `MFk` keys, by position in the section (as MATLAB reads them).
    mf: [usize; NT],
    /// How many `MFk` keys the section has had so far.
    mfs_seen: usize,
    /// fuzzylite's keys: `Enabled`, and on an output `Default`, `LockPrevious` (or
    /// `LockValid`), `LockRange`.
    enabled: usize,
    default: usize,
    lock_previous: usize,
    lock_range: usize,
    /// `LockRange=1` (0: not locked).
    locked: usize,
    /// A hybrid system's output: the lines of its first shape and first crisp term (0: none).
    shape: usize,
    crisp: usize,
}

impl<const NT: usize> VarLines<NT> {
    const NONE: Self = Self {
        header: 0,
        name: 0,
        range: 0,
        num_mfs_line: 0,
        num_mfs: 0,
        mfs_beyond: false,
        mf: [0; NT],
        mfs_seen: 0,
        enabled: 0,
        default: 0,
        lock_previous: 0,
        lock_range: 0,
        locked: 0,
        shape: 0,
        crisp: 0,
    };
}

#[derive(Clone, Copy, Debug, Default)]
struct System {
    header: usize,
    name: At<Name>,
    ty: At<FisType>,
    n_in: At<usize>,
    n_out: At<usize>,
    n_rules: At<usize>,
    and: At<AndMethod>,
    or: At<OrMethod>,
    imp: At<ImpMethod>,
    agg: At<AggMethod>,
    defuzz: At<DefuzzName>,
    version: usize,
    /// The lines of `AndMethod=''`, `OrMethod=''`, `ImpMethod=''`, `AggMethod=''` (0: not
    /// empty): fuzzylite writes an empty method that no rule uses; the rules are checked
    /// not to need it once read.
    empty: EmptyMethods,
    /// Read from FLL ([`fll`]): the methods' keys are FLL's in errors, and the two below
    /// apply.
    fll: bool,
    /// FLL: the defuzzifier's resolution (a `.fis` file is sampled at MATLAB's 101).
    points: u16,
    /// FLL: every input has `lock-range: true` (fuzzylite clamps it to its range).
    clamp_inputs: bool,
    /// A hybrid system's weighted outputs' method (FLL's `WeightedSum`; else, and in `.fis`,
    /// the weighted average).
    weighted_sum: bool,
}

/// The lines of the methods given as `''` (0: not empty).
#[derive(Clone, Copy, Debug, Default)]
struct EmptyMethods {
    and: usize,
    or: usize,
    imp: usize,
    agg: usize,
}

struct Parser<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize> {
    sys: System,
    section: Option<Section>,
    inputs: [Variable<T, NT>; NI],
    in_lines: [VarLines<NT>; NI],
    m_outs: [Variable<T, NT>; NO],
    s_outs: [SugenoOutput<T, NI, NT>; NO],
    out_lines: [VarLines<NT>; NO],
    /// Each output's value when no rule fires: fuzzylite's `Default` and `LockPrevious`.
    no_fire: [NoFire<T>; NO],
    rules: [Rule<T, NI, NO>; NR],
    rule_lines: [usize; NR],
    n_rules: usize,
    /// Whether a rule beyond `NumRules` was warned of.
    rules_beyond: bool,
    rules_header: usize,
    /// The first rule index too large to store (beyond the term capacity), reported as
    /// [`FisErrorKind::NoSuchTerm`] once the variables' term counts are known.
    over_capacity: Option<OverCapacity>,
    /// FLL's activation method other than `General` (feature `activation`) and its line.
    #[cfg(feature = "activation")]
    activation: Option<(crate::activation::Activation<T>, usize)>,
}

/// A rule index beyond the term capacity: no variable can have that term.
#[derive(Clone, Copy, Debug)]
struct OverCapacity {
    rule: usize,
    input: bool,
    variable: usize,
    term: usize,
}

pub(super) fn parse<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>(
    text: &str,
    warn: &mut dyn FnMut(FisWarning),
) -> Res<Fis<T, NI, NO, NT, NR, M>>
where
    T: FisReal,
    M: Math<T>,
{
    let mut p = Parser::<T, NI, NO, NT, NR>::new();
    // Editors on Windows may start a UTF-8 file with a byte order mark.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (i, raw) in text.lines().enumerate() {
        p.line(i.saturating_add(1), raw, warn)?;
    }
    p.finish()
}

pub(super) use fll::{parse as parse_fll, parse_fcl};

/// A shape from its MATLAB (or fuzzydrive) type name and parameters; `Ok(None)` if the type
/// is `constant` or `linear`.
fn shape<T: FisReal>(ty: &str, inside: &str, line: usize) -> Res<Option<Mf<T>>> {
    let Some(kind) = MfKind::from_matlab_name(ty) else {
        return match ty {
            "constant" | "linear" => Ok(None),
            #[cfg(feature = "function")]
            "function" => Ok(None),
            "rampmf" | "rectmf" => fuzzylite_shape(ty, inside, line).map(Some),
            _ => fail(line, FisErrorKind::UnknownMf(name_of(ty))),
        };
    };
    let (p, n) = params::<T>(inside, line)?;
    if kind == MfKind::Discrete {
        return discrete(&p, n, line).map(Some);
    }
    let needed = kind.arity();
    // MATLAB's shapes take extra parameters (and ignore them); ours take exactly theirs.
    if n < needed || (n > needed && !kind.in_matlab()) {
        return fail(
            line,
            FisErrorKind::ParamCount {
                expected: needed,
                found: n,
            },
        );
    }
    let [a, b, c, d, ..] = p;
    Ok(Some(Mf::from_params(kind, [a, b, c, d])))
}

/// fuzzylite's `Discrete` term from its `n` numbers, the first of them in `xy` (as many as
/// it holds): `x y` pairs, and fuzzylite's height after them if there is one (which must be
/// 1, as for every term). The points' order and degrees are the configuration checks'.
fn discrete<T: FisReal>(xy: &[T], n: usize, line: usize) -> Res<Mf<T>> {
    let pairs = if n % 2 == 1 && xy.get(n - 1) == Some(&T::ONE) {
        n - 1
    } else {
        n
    };
    xy.get(..pairs).and_then(Mf::try_discrete).ok_or(FisError {
        line,
        kind: FisErrorKind::DiscretePoints { found: n },
    })
}

/// fuzzylite's shapes that are fuzzy-core's under another name (fuzzylite's `Ramp` and
/// `Rectangle`, `ramp.cpp` and `rectangle.cpp`): `rampmf [start end]` is 0 at `start` rising
/// (or, for `end < start`, falling) linearly to 1 at `end` and 1 beyond, a right (left)
/// shoulder; `rectmf [start end]` is 1 on [start, end]. fuzzylite writes a term's height as
/// a third parameter when it is not 1; a height other than 1 is refused, and so is a ramp
/// with `start = end`, which fuzzylite makes 0 everywhere.
fn fuzzylite_shape<T: FisReal>(ty: &str, inside: &str, line: usize) -> Res<Mf<T>> {
    let (p, n) = params::<T>(inside, line)?;
    if !(2..=3).contains(&n) {
        return fail(
            line,
            FisErrorKind::ParamCount {
                expected: 2,
                found: n,
            },
        );
    }
    if n == 3 && p[2] != T::ONE {
        return fail(
            line,
            FisErrorKind::Unsupported("a term height other than 1 (fuzzylite's third parameter)"),
        );
    }
    let (a, b) = (p[0], p[1]);
    Ok(match ty {
        "rectmf" => Mf::rectangle(a, b),
        _ if a < b => Mf::right_shoulder(a, b),
        _ if b < a => Mf::left_shoulder(b, a),
        _ => {
            return fail(
                line,
                FisErrorKind::Unsupported("rampmf with start = end (0 everywhere in fuzzylite)"),
            );
        }
    })
}

/// `s` as a [`Name`] (it came from one, so it fits).
fn name_of(s: &str) -> Name {
    Name::try_new(s).unwrap_or(Name::EMPTY)
}

const fn unknown_method(key: &'static str, name: Name) -> FisErrorKind {
    FisErrorKind::UnknownMethod { key, name }
}

/// fuzzylite's `Function` term of output `index` (feature `function`): the formula `text`,
/// whose names are the inputs and the outputs before `index` named so far.
#[cfg(feature = "function")]
pub(super) fn formula<T, const NI: usize, const NT: usize>(
    text: &str,
    inputs: &[Variable<T, NT>],
    outputs: &[SugenoOutput<T, NI, NT>],
    index: usize,
    line: usize,
) -> Res<crate::formula::Formula> {
    use crate::formula::{Formula, FormulaError, Operand};
    let named = |n: &str, v: &Name| !v.is_empty() && v.as_str() == n;
    Formula::parse(text, |n| {
        let name = || name_of(n.get(..crate::NAME_CAPACITY).unwrap_or(n));
        // (Indices beyond a `u8`, 256 variables, cannot be said: the name is unknown.)
        let index_of = |i: usize| u8::try_from(i).map_err(|_| FormulaError::UnknownName(name()));
        if let Some(i) = inputs.iter().position(|v| named(n, &v.name)) {
            return index_of(i).map(Operand::Input);
        }
        match outputs.iter().position(|v| named(n, &v.name)) {
            Some(j) if j < index => index_of(j).map(Operand::Output),
            Some(_) => Err(FormulaError::LaterOutput(name())),
            None => Err(FormulaError::UnknownName(name())),
        }
    })
    .map_err(|e| FisError {
        line,
        kind: FisErrorKind::Formula(e),
    })
}

/// A Sugeno output function: `constant [c …]` or `linear [p1 … pn c]` for `n_in` inputs.
fn crisp<T: FisReal, const NI: usize>(
    ty: &str,
    inside: &str,
    n_in: usize,
    line: usize,
) -> Res<Crisp<T, NI>> {
    if ty == "constant" {
        let (p, n) = params::<T>(inside, line)?;
        if n < 1 {
            return fail(
                line,
                FisErrorKind::ParamCount {
                    expected: 1,
                    found: 0,
                },
            );
        }
        return Ok(Crisp::Constant(p[0]));
    }
    let found = tokens(inside).count();
    let expected = n_in.saturating_add(1);
    if found != expected {
        return fail(line, FisErrorKind::ParamCount { expected, found });
    }
    let mut coeffs = [T::ZERO; NI];
    let mut offset = T::ZERO;
    for (j, tok) in tokens(inside).enumerate() {
        let x = number::<T>(tok, line)?;
        match coeffs.get_mut(j) {
            Some(c) if j < n_in => *c = x,
            _ => offset = x,
        }
    }
    Ok(Crisp::Linear { coeffs, offset })
}

/// A rule index: 0 don't care, `k` term `k − 1`, `−k` its negation; `Err(k)` with the
/// absolute index if it is beyond the term capacity `cap` (no variable has that term).
///
/// An index is a number, as MATLAB's reader takes it: fuzzylite writes `1.000`. A fraction
/// other than 0 is fuzzylite's code for a hedge (`.2` very, `.05` somewhat, …), which this
/// reader refuses by name.
fn literal(tok: &str, cap: usize, line: usize) -> Res<Result<Literal, usize>> {
    let Some(k) = whole(tok) else {
        #[cfg(feature = "hedges")]
        if let Some(lit) = hedged_index(tok, cap) {
            return Ok(lit);
        }
        // Not whole, but a number within ±2⁵³: it has a fraction.
        let kind = if tok.parse::<f64>().is_ok_and(|x| x.abs() < WHOLE_LIMIT) {
            FisErrorKind::Unsupported(if cfg!(feature = "hedges") {
                "a rule index with a fraction that is not one of fuzzylite's hedge codes (.01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very, .99 any)"
            } else {
                "a rule index with a fraction (fuzzylite's code for a hedge: .01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very; read with the feature `hedges`)"
            })
        } else {
            FisErrorKind::BadInteger
        };
        return fail(line, kind);
    };
    let abs = k.unsigned_abs();
    if abs == 0 {
        return Ok(Ok(Literal::Any));
    }
    let Some(term) = u8::try_from(abs - 1).ok().filter(|&t| usize::from(t) < cap) else {
        return Ok(Err(usize::try_from(abs).unwrap_or(usize::MAX)));
    };
    Ok(Ok(if k > 0 {
        Literal::Is(term)
    } else {
        Literal::Not(term)
    }))
}

/// fuzzylite's code for `any` in a rule (`.99` or `-.99`, to within 10⁻⁶ as fuzzylite
/// compares; fuzzylite refuses a term index before it, `2.99`): `Some(negated)`.
fn any_code(tok: &str) -> Option<bool> {
    let x = tok.parse::<f64>().ok()?;
    ((x.abs() - 0.99).abs() < 1e-6).then_some(x < 0.0)
}

/// A rule index with fuzzylite's hedge code as its fraction (`2.3`: term 2, extremely;
/// `-2.3`: not extremely), as [`literal`] returns it; `None` if `tok` is no such index.
#[cfg(feature = "hedges")]
fn hedged_index(tok: &str, cap: usize) -> Option<Result<Literal, usize>> {
    use crate::hedge::{Hedge, Hedges, from_fis_fraction};
    let x = tok.parse::<f64>().ok()?;
    let a = x.abs();
    if !(1.0..WHOLE_LIMIT).contains(&a) {
        return None;
    }
    // The whole part: 1 <= a < 2^53, so the conversions are exact.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "1 <= a < 2^53: the whole part, exactly"
    )]
    let k = a as u64;
    #[expect(clippy::cast_precision_loss, reason = "k < 2^53 is exact in f64")]
    let mut h = from_fis_fraction(a - k as f64)?;
    if x < 0.0 {
        h = h.then(Hedges::new(&[Hedge::Not]))?;
    }
    let k = usize::try_from(k).unwrap_or(usize::MAX);
    match u8::try_from(k - 1).ok().filter(|&t| usize::from(t) < cap) {
        Some(t) => Some(Ok(Literal::Hedged(t, h))),
        None => Some(Err(k)),
    }
}

/// fuzzylite reads a conclusion's hedges as applying to the later conclusions of the rule too
/// (its `Consequent::modify` hedges the rule's degree in place, output after output): each
/// output's literal gets the chain it has in effect. `Err` for a negated conclusion after a
/// hedged one, or more hedges than a chain holds.
#[cfg(feature = "hedges")]
fn carry_hedges(consequent: &mut [Literal]) -> Result<(), &'static str> {
    use crate::hedge::Hedges;
    let mut carried = Hedges::NONE;
    for lit in consequent {
        *lit = match *lit {
            Literal::Any => continue,
            Literal::Not(_) if carried.is_empty() => continue,
            Literal::Not(_) => {
                return Err(
                    "a negated conclusion after a hedged one (fuzzylite would carry the hedges into it)",
                );
            }
            Literal::Is(t) => Literal::hedged(t, carried),
            Literal::Hedged(_, h) if h.has_not() => {
                return Err(
                    "'not' with a hedge in a conclusion (a negative index with a fraction)",
                );
            }
            Literal::Hedged(t, h) => {
                carried = carried.then(h).ok_or(
                    "more than 5 hedges on one conclusion, with those fuzzylite carries from the earlier conclusions",
                )?;
                Literal::Hedged(t, carried)
            }
        };
    }
    Ok(())
}

impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    Parser<T, NI, NO, NT, NR>
{
    fn new() -> Self {
        let filler = Term {
            name: Name::EMPTY,
            mf: Mf::Singleton { c: T::ZERO },
        };
        let var = Variable {
            name: Name::EMPTY,
            lo: T::ZERO,
            hi: T::ZERO,
            terms: Bounded::first([filler; NT], 0),
        };
        let s_filler = SugenoTerm {
            name: Name::EMPTY,
            f: Crisp::Constant(T::ZERO),
        };
        let s_out = SugenoOutput {
            name: Name::EMPTY,
            lo: T::ZERO,
            hi: T::ZERO,
            terms: Bounded::first([s_filler; NT], 0),
        };
        let rule = Rule::new([Literal::Any; NI], [Literal::Any; NO]);
        Self {
            sys: System::default(),
            section: None,
            inputs: [var; NI],
            in_lines: [VarLines::NONE; NI],
            m_outs: [var; NO],
            s_outs: [s_out; NO],
            out_lines: [VarLines::NONE; NO],
            no_fire: [NoFire::Midpoint; NO],
            rules: [rule; NR],
            rule_lines: [0; NR],
            n_rules: 0,
            rules_beyond: false,
            rules_header: 0,
            over_capacity: None,
            #[cfg(feature = "activation")]
            activation: None,
        }
    }

    fn ty(&self) -> FisType {
        self.sys.ty.map_or(FisType::Mamdani, |t| t.0)
    }

    /// Whether the system is hybrid (feature `hybrid`).
    fn hybrid(&self) -> bool {
        #[cfg(feature = "hybrid")]
        return self.ty() == FisType::Hybrid;
        #[cfg(not(feature = "hybrid"))]
        false
    }

    fn n_in(&self) -> usize {
        self.sys.n_in.map_or(0, |n| n.0)
    }

    fn n_out(&self) -> usize {
        self.sys.n_out.map_or(0, |n| n.0)
    }

    fn line(&mut self, no: usize, raw: &str, warn: &mut dyn FnMut(FisWarning)) -> Res<()> {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('%') || line.starts_with('#') {
            return Ok(());
        }
        if line.starts_with('[') {
            return self.header(no, line);
        }
        match self.section {
            None => fail(no, FisErrorKind::BeforeSystem),
            Some(Section::Rules) => self.rule(no, line, warn),
            Some(section) => {
                let Some((key, value)) = line.split_once('=') else {
                    return fail(no, FisErrorKind::Syntax("key=value"));
                };
                let (key, value) = (key.trim(), value.trim());
                match section {
                    Section::System => self.system_key(no, key, value),
                    Section::Input(i) => self.var_key(no, key, value, (true, i), warn),
                    Section::Output(o) => self.var_key(no, key, value, (false, o), warn),
                    Section::Rules => Ok(()),
                }
            }
        }
    }

    fn header(&mut self, no: usize, line: &str) -> Res<()> {
        let Some(name) = strip_comment(line)
            .trim()
            .strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'))
        else {
            return fail(
                no,
                FisErrorKind::Syntax("a section header such as [Input1]"),
            );
        };
        let name = name.trim();
        let numbered = |prefix: &str| -> Option<Option<usize>> {
            let head = name.get(..prefix.len())?;
            if !is(head, prefix) {
                return None;
            }
            Some(
                name.get(prefix.len()..)
                    .and_then(|n| n.parse::<usize>().ok()),
            )
        };
        let section = if is(name, "System") {
            Section::System
        } else if is(name, "Rules") {
            Section::Rules
        } else if let Some(index) = numbered("Input") {
            Section::Input(index.ok_or(FisError {
                line: no,
                kind: FisErrorKind::UnknownSection,
            })?)
        } else if let Some(index) = numbered("Output") {
            Section::Output(index.ok_or(FisError {
                line: no,
                kind: FisErrorKind::UnknownSection,
            })?)
        } else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        if section != Section::System {
            if self.sys.header == 0 {
                return fail(no, FisErrorKind::BeforeSystem);
            }
            if self.sys.ty.is_none() || self.sys.n_in.is_none() || self.sys.n_out.is_none() {
                return fail(no, FisErrorKind::SystemIncomplete);
            }
        }
        let (n_in, n_out) = (self.n_in(), self.n_out());
        let slot = match section {
            Section::System => &mut self.sys.header,
            Section::Rules => &mut self.rules_header,
            Section::Input(k) | Section::Output(k) => {
                let (count, lines) = match section {
                    Section::Input(_) => (n_in, &mut self.in_lines[..]),
                    _ => (n_out, &mut self.out_lines[..]),
                };
                match k
                    .checked_sub(1)
                    .filter(|&i| i < count)
                    .and_then(|i| lines.get_mut(i))
                {
                    Some(l) => &mut l.header,
                    None => return fail(no, FisErrorKind::SectionIndex { index: k, count }),
                }
            }
        };
        if *slot != 0 {
            return fail(no, FisErrorKind::DuplicateSection);
        }
        *slot = no;
        self.section = Some(match section {
            Section::Input(k) => Section::Input(k - 1),
            Section::Output(k) => Section::Output(k - 1),
            s => s,
        });
        Ok(())
    }

    fn system_key(&mut self, no: usize, key: &str, value: &str) -> Res<()> {
        fn set<V>(slot: &mut At<V>, v: V, no: usize) -> Res<()> {
            if slot.is_some() {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            *slot = Some((v, no));
            Ok(())
        }
        fn count(value: &str, no: usize, what: &'static str, cap: usize) -> Res<usize> {
            let n = integer(value, no)?;
            if n == 0 {
                fail(no, FisErrorKind::ZeroCount(what))
            } else if n > cap {
                fail(
                    no,
                    FisErrorKind::TooMany {
                        what,
                        found: n,
                        capacity: cap,
                    },
                )
            } else {
                Ok(n)
            }
        }
        let method = |_key: &'static str| quoted_only(value, no);
        let s = &mut self.sys;
        // An empty method (fuzzylite writes one that no rule uses) is recorded; the rules are
        // checked not to need it once read (given twice, with a name too: `finish`).
        // (The line of an empty one, and whether it was given by name.)
        let method_key = if is(key, "AndMethod") {
            Some((&mut s.empty.and, s.and.is_some()))
        } else if is(key, "OrMethod") {
            Some((&mut s.empty.or, s.or.is_some()))
        } else if is(key, "ImpMethod") {
            Some((&mut s.empty.imp, s.imp.is_some()))
        } else if is(key, "AggMethod") {
            Some((&mut s.empty.agg, s.agg.is_some()))
        } else {
            None
        };
        if let Some((line, named)) = method_key {
            // Given before, empty or by name.
            if *line != 0 || named {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            if quoted_only(value, no).is_ok_and(|m| m.as_str().is_empty()) {
                *line = no;
                return Ok(());
            }
        }
        if is(key, "Name") {
            set(&mut s.name, quoted_only(value, no)?, no)
        } else if is(key, "Type") {
            let ty = quoted_only(value, no)?;
            let ty = if is(ty.as_str(), "mamdani") {
                FisType::Mamdani
            } else if is(ty.as_str(), "sugeno") {
                FisType::Sugeno
            } else if is(ty.as_str(), "tsukamoto") {
                // fuzzylite's: a weighted average of output shapes inverted at each rule's
                // strength (`Crisp::Tsukamoto`).
                FisType::Sugeno
            } else if is(ty.as_str(), "hybrid") {
                #[cfg(feature = "hybrid")]
                {
                    FisType::Hybrid
                }
                #[cfg(not(feature = "hybrid"))]
                return fail(
                    no,
                    FisErrorKind::Unsupported(
                        "Type='hybrid' (fuzzylite's Mamdani and Takagi-Sugeno outputs in one system: fuzzy-core's feature `hybrid`)",
                    ),
                );
            } else {
                return fail(no, FisErrorKind::UnknownType(ty));
            };
            set(&mut s.ty, ty, no)
        } else if is(key, "Version") {
            if s.version != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            s.version = no;
            Ok(())
        } else if is(key, "NumInputs") {
            set(&mut s.n_in, count(value, no, "inputs", NI)?, no)
        } else if is(key, "NumOutputs") {
            set(&mut s.n_out, count(value, no, "outputs", NO)?, no)
        } else if is(key, "NumRules") {
            set(&mut s.n_rules, count(value, no, "rules", NR)?, no)
        } else if is(key, "AndMethod") {
            let m = method("AndMethod")?;
            let m = match m.as_str() {
                n if is(n, "min") => AndMethod::Min,
                n if is(n, "prod") => AndMethod::Product,
                n if is(n, "einstein_product") => AndMethod::EinsteinProduct,
                n if is(n, "hamacher_product") => AndMethod::HamacherProduct,
                n if is(n, "bounded_difference") => AndMethod::BoundedDifference,
                n if is(n, "drastic_product") => AndMethod::DrasticProduct,
                n if is(n, "nilpotent_minimum") => AndMethod::NilpotentMinimum,
                _ => return fail(no, unknown_method("AndMethod", m)),
            };
            set(&mut s.and, m, no)
        } else if is(key, "OrMethod") {
            let m = method("OrMethod")?;
            let m = match m.as_str() {
                n if is(n, "max") => OrMethod::Max,
                n if is(n, "probor") => OrMethod::ProbOr,
                n if is(n, "sum") => OrMethod::BoundedSum,
                n if is(n, "einstein_sum") => OrMethod::EinsteinSum,
                // fuzzylite writes its BoundedSum so; `sum` is MATLAB's, read the same.
                n if is(n, "bounded_sum") => OrMethod::BoundedSum,
                n if is(n, "hamacher_sum") => OrMethod::HamacherSum,
                n if is(n, "drastic_sum") => OrMethod::DrasticSum,
                n if is(n, "nilpotent_maximum") => OrMethod::NilpotentMaximum,
                n if is(n, "normalized_sum") => OrMethod::NormalizedSum,
                _ => return fail(no, unknown_method("OrMethod", m)),
            };
            set(&mut s.or, m, no)
        } else if is(key, "ImpMethod") {
            let m = method("ImpMethod")?;
            let m = match m.as_str() {
                n if is(n, "min") => ImpMethod::Min,
                n if is(n, "prod") => ImpMethod::Product,
                // Octave's and fuzzylite's t-norms as implication.
                n if is(n, "einstein_product") => ImpMethod::EinsteinProduct,
                n if is(n, "hamacher_product") => ImpMethod::HamacherProduct,
                n if is(n, "bounded_difference") => ImpMethod::BoundedDifference,
                n if is(n, "drastic_product") => ImpMethod::DrasticProduct,
                n if is(n, "nilpotent_minimum") => ImpMethod::NilpotentMinimum,
                _ => return fail(no, unknown_method("ImpMethod", m)),
            };
            set(&mut s.imp, m, no)
        } else if is(key, "AggMethod") {
            let m = method("AggMethod")?;
            let m = match m.as_str() {
                n if is(n, "max") => AggMethod::Max,
                n if is(n, "sum") => AggMethod::Sum,
                n if is(n, "probor") => AggMethod::ProbOr,
                // Octave's and fuzzylite's s-norms as aggregation (`sum` is MATLAB's plain sum).
                n if is(n, "bounded_sum") => AggMethod::BoundedSum,
                n if is(n, "einstein_sum") => AggMethod::EinsteinSum,
                n if is(n, "hamacher_sum") => AggMethod::HamacherSum,
                n if is(n, "drastic_sum") => AggMethod::DrasticSum,
                n if is(n, "nilpotent_maximum") => AggMethod::NilpotentMaximum,
                n if is(n, "normalized_sum") => AggMethod::NormalizedSum,
                _ => return fail(no, unknown_method("AggMethod", m)),
            };
            set(&mut s.agg, m, no)
        } else if is(key, "DefuzzMethod") {
            let m = method("DefuzzMethod")?;
            let m = match m.as_str() {
                n if is(n, "centroid") => DefuzzName::Centroid,
                n if is(n, "bisector") => DefuzzName::Bisector,
                n if is(n, "mom") => DefuzzName::Mom,
                n if is(n, "som") => DefuzzName::Som,
                n if is(n, "lom") => DefuzzName::Lom,
                n if is(n, "wtaver") => DefuzzName::WtAver,
                n if is(n, "wtsum") => DefuzzName::WtSum,
                _ => return fail(no, unknown_method("DefuzzMethod", m)),
            };
            set(&mut s.defuzz, m, no)
        } else {
            fail(no, FisErrorKind::UnknownKey)
        }
    }

    fn var_key(
        &mut self,
        no: usize,
        key: &str,
        value: &str,
        (input, index): (bool, usize),
        warn: &mut dyn FnMut(FisWarning),
    ) -> Res<()> {
        let hybrid = !input && self.hybrid();
        let mut sugeno_out = !input && self.ty() == FisType::Sugeno;
        let n_in = self.n_in();
        let lines = if input {
            self.in_lines.get_mut(index)
        } else {
            self.out_lines.get_mut(index)
        };
        let Some(lines) = lines else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        let mut name_slot = Name::EMPTY;
        let mut range_slot = None;
        let mut term = None;
        if is(key, "Name") {
            if lines.name != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            lines.name = no;
            name_slot = quoted_only(value, no)?;
        } else if is(key, "Range") {
            if lines.range != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            lines.range = no;
            let (inside, rest) = bracket(value, no)?;
            end(rest, no)?;
            let (p, n) = params::<T>(inside, no)?;
            if n != 2 {
                return fail(
                    no,
                    FisErrorKind::ParamCount {
                        expected: 2,
                        found: n,
                    },
                );
            }
            range_slot = Some((p[0], p[1]));
        } else if is(key, "NumMFs") {
            if lines.num_mfs_line != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            let n = integer(value, no)?;
            if n > NT {
                return fail(
                    no,
                    FisErrorKind::TooMany {
                        what: "membership functions",
                        found: n,
                        capacity: NT,
                    },
                );
            }
            lines.num_mfs_line = no;
            lines.num_mfs = n;
        } else if let Some(k) = key
            .get(..2)
            .filter(|h| is(h, "MF"))
            .and_then(|_| key.get(2..))
            .and_then(|k| k.parse::<usize>().ok())
        {
            // MATLAB reads the membership functions by position, whatever their labels say.
            let position = lines.mfs_seen.saturating_add(1);
            if lines.num_mfs_line != 0 && position > lines.num_mfs {
                // fuzzylite reads every `MFk` line whatever `NumMFs` says (its own examples
                // have a file with 20 under `NumMFs=16`): so does this reader, with a warning
                // on the first.
                if !lines.mfs_beyond {
                    warn(FisWarning {
                        line: no,
                        kind: FisWarningKind::BeyondCount {
                            what: "NumMFs",
                            position,
                            count: lines.num_mfs,
                        },
                    });
                    lines.mfs_beyond = true;
                }
                lines.num_mfs = position;
            }
            let Some(slot) = lines.mf.get_mut(position - 1) else {
                return fail(
                    no,
                    FisErrorKind::TooMany {
                        what: "membership functions",
                        found: position,
                        capacity: NT,
                    },
                );
            };
            *slot = no;
            lines.mfs_seen = position;
            if k != position {
                warn(FisWarning {
                    line: no,
                    kind: FisWarningKind::MfOutOfOrder { label: k, position },
                });
            }
            let k = position;
            let (name, ty, inside) = mf_parts(value, no)?;
            let ty = ty.as_str();
            let mf = shape::<T>(ty, inside, no)?;
            // A hybrid system's output is weighted if its terms are crisp (`constant`,
            // `linear`), Mamdani if they are shapes; not both.
            if hybrid {
                let (mine, other) = if mf.is_some() {
                    (&mut lines.shape, lines.crisp)
                } else {
                    (&mut lines.crisp, lines.shape)
                };
                if other != 0 {
                    return fail(
                        no,
                        FisErrorKind::Unsupported(
                            "shape and crisp terms on one output of a hybrid system",
                        ),
                    );
                }
                if *mine == 0 {
                    *mine = no;
                }
                sugeno_out = mf.is_none();
            }
            let payload = match (mf, sugeno_out) {
                (Some(mf), false) => Ok(mf),
                // A shape on a weighted-average output (MATLAB refuses it; fuzzylite reads it,
                // and writes `Type='tsukamoto'`, as Tsukamoto inference).
                (Some(mf), true) => Err(Crisp::Tsukamoto(mf)),
                #[cfg(feature = "function")]
                (None, true) if ty == "function" => Err(Crisp::Function(formula(
                    inside,
                    &self.inputs,
                    &self.s_outs,
                    index,
                    no,
                )?)),
                (None, true) => Err(crisp::<T, NI>(ty, inside, n_in, no)?),
                _ => return fail(no, FisErrorKind::MfForOtherType),
            };
            term = Some((k - 1, name, payload));
        } else if let Some(fuzzylite) = self.fuzzylite_key(no, key, value, input, index)? {
            return Ok(fuzzylite);
        } else {
            return fail(no, FisErrorKind::UnknownKey);
        }
        let missing = FisError {
            line: no,
            kind: FisErrorKind::UnknownSection,
        };
        let (name_ref, lo, hi) = match (input, sugeno_out) {
            (true, _) => {
                let v = self.inputs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Ok(mf))) = term {
                    if let Some(slot) = v.terms.slots_mut().get_mut(t) {
                        *slot = Term { name, mf };
                    }
                }
                v.terms.set_len(lines.num_mfs);
                (&mut v.name, &mut v.lo, &mut v.hi)
            }
            (false, false) => {
                let v = self.m_outs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Ok(mf))) = term {
                    if let Some(slot) = v.terms.slots_mut().get_mut(t) {
                        *slot = Term { name, mf };
                    }
                }
                v.terms.set_len(lines.num_mfs);
                (&mut v.name, &mut v.lo, &mut v.hi)
            }
            (false, true) => {
                let v = self.s_outs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Err(f))) = term {
                    if let Some(slot) = v.terms.slots_mut().get_mut(t) {
                        *slot = SugenoTerm { name, f };
                    }
                }
                v.terms.set_len(lines.num_mfs);
                (&mut v.name, &mut v.lo, &mut v.hi)
            }
        };
        if lines.name == no {
            *name_ref = name_slot;
        }
        if let Some((a, b)) = range_slot {
            (*lo, *hi) = (a, b);
        }
        // A hybrid output's name and range in both kinds (the other kind's becomes its
        // placeholder).
        if hybrid {
            if let (Some(m), Some(s)) = (self.m_outs.get_mut(index), self.s_outs.get_mut(index)) {
                if lines.name == no {
                    (m.name, s.name) = (name_slot, name_slot);
                }
                if let Some((a, b)) = range_slot {
                    (m.lo, m.hi, s.lo, s.hi) = (a, b, a, b);
                }
            }
        }
        Ok(())
    }

    /// fuzzylite's keys of a variable's section: `Enabled=1` (a disabled variable is not
    /// supported), and on an output `Default` (the value when no rule fires: a number, or
    /// `nan` for none, which reads as MATLAB's midpoint), `LockPrevious` (1: hold the previous
    /// value when no rule fires, [`NoFire::Hold`]) and `LockRange` (1: keep the output in its
    /// range, which a Mamdani output always is). `Ok(None)` if `key` is none of them.
    fn fuzzylite_key(
        &mut self,
        no: usize,
        key: &str,
        value: &str,
        input: bool,
        index: usize,
    ) -> Res<Option<()>> {
        let sugeno = self.ty() == FisType::Sugeno;
        let (lines, no_fire) = if input {
            (self.in_lines.get_mut(index), None)
        } else {
            (self.out_lines.get_mut(index), self.no_fire.get_mut(index))
        };
        let Some(lines) = lines else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        let flag = |value: &str| -> Res<bool> {
            match whole(strip_comment(value).trim()) {
                Some(0) => Ok(false),
                Some(1) => Ok(true),
                _ => fail(no, FisErrorKind::Syntax("0 or 1")),
            }
        };
        let once = |slot: &mut usize| -> Res<()> {
            if *slot != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            *slot = no;
            Ok(())
        };
        if is(key, "Enabled") {
            once(&mut lines.enabled)?;
            if !flag(value)? {
                return fail(
                    no,
                    FisErrorKind::Unsupported("a disabled variable (Enabled=0)"),
                );
            }
            return Ok(Some(()));
        }
        let Some(no_fire) = no_fire else {
            return Ok(None);
        };
        if is(key, "Default") {
            once(&mut lines.default)?;
            // A number, or NaN (`nan`, `-nan`: fuzzylite's "none", which reads as MATLAB's
            // midpoint); not infinite.
            let v = strip_comment(value).trim();
            let x = number::<T>(v, no)?;
            if !x.is_nan() {
                if !x.is_finite() {
                    return fail(no, FisErrorKind::Syntax("a finite number, or nan for none"));
                }
                // LockPrevious=1 wins, in whichever order the two come.
                if !matches!(no_fire, NoFire::Hold) {
                    *no_fire = NoFire::Value(x);
                }
            }
        } else if is(key, "LockPrevious") || is(key, "LockValid") {
            // (fuzzylite 4 wrote `LockValid` for the same.)
            once(&mut lines.lock_previous)?;
            if flag(value)? {
                *no_fire = NoFire::Hold;
            }
        } else if is(key, "LockRange") {
            once(&mut lines.lock_range)?;
            let locked = flag(value)?;
            if locked {
                lines.locked = no;
            }
            if locked && sugeno {
                return fail(
                    no,
                    FisErrorKind::Unsupported(
                        "LockRange=1 on a Sugeno output (fuzzylite's lock-range: clamping the output to its range)",
                    ),
                );
            }
        } else {
            return Ok(None);
        }
        Ok(Some(()))
    }

    fn rule(&mut self, no: usize, line: &str, warn: &mut dyn FnMut(FisWarning)) -> Res<()> {
        let (n_in, n_out) = (self.n_in(), self.n_out());
        if let Some((declared, at)) = self.sys.n_rules {
            if self.n_rules >= declared {
                // fuzzylite reads every rule line whatever `NumRules` says (one of its examples
                // has 17 under `NumRules=16`): so does this reader, with a warning on the first.
                if !self.rules_beyond {
                    warn(FisWarning {
                        line: no,
                        kind: FisWarningKind::BeyondCount {
                            what: "NumRules",
                            position: self.n_rules.saturating_add(1),
                            count: declared,
                        },
                    });
                    self.rules_beyond = true;
                }
                self.sys.n_rules = Some((self.n_rules.saturating_add(1), at));
            }
        }
        let text = strip_comment(line).trim();
        let Some((left, conn)) = text.rsplit_once(':') else {
            return fail(
                no,
                FisErrorKind::Syntax("': connection' at the end of the rule"),
            );
        };
        let connective = match whole(conn.trim()) {
            Some(1) => Connective::And,
            Some(2) => Connective::Or,
            Some(_) => return fail(no, FisErrorKind::BadConnection),
            None => return fail(no, FisErrorKind::BadInteger),
        };
        let Some((indices, weight)) = left.split_once('(') else {
            return fail(no, FisErrorKind::Syntax("'(weight)' before the ':'"));
        };
        let Some((weight, after)) = weight.split_once(')') else {
            return fail(no, FisErrorKind::Syntax("')' after the weight"));
        };
        if !after.trim().is_empty() {
            return fail(no, FisErrorKind::Syntax("':' after '(weight)'"));
        }
        let weight = number::<T>(weight.trim(), no)?;
        let mut rule = Rule::new([Literal::Any; NI], [Literal::Any; NO])
            .with_connective(connective)
            .with_weight(weight);
        let cap = NT.min(256);
        let (ante, cons, split) = match indices.split_once(',') {
            Some((a, c)) => (a, c, true),
            None => (indices, "", false),
        };
        let (mut n_a, mut n_c) = (0usize, 0usize);
        let mut over = None;
        let mut store = |input: bool, variable: usize, lit: Result<Literal, usize>| {
            let slot = if input {
                rule.antecedent.get_mut(variable)
            } else {
                rule.consequent.get_mut(variable)
            };
            match (lit, slot) {
                (Ok(lit), Some(slot)) => *slot = lit,
                (Err(term), _) => {
                    over.get_or_insert(OverCapacity {
                        rule: self.n_rules,
                        input,
                        variable,
                        term,
                    });
                }
                (Ok(_), None) => {}
            }
        };
        // fuzzylite's `any` (code `.99`, `−.99` for `not any`), as the FLL reader reads it.
        let (mut any, mut never, mut propositions) = (false, false, 0usize);
        for (j, tok) in ante.split_whitespace().enumerate() {
            if split || j < n_in {
                let code = any_code(tok);
                let lit = match code {
                    Some(negated) => {
                        any = true;
                        never |= negated;
                        Ok(Literal::Any)
                    }
                    None => literal(tok, cap, no)?,
                };
                propositions += usize::from(code.is_some() || lit != Ok(Literal::Any));
                store(true, n_a, lit);
                n_a += 1;
            } else {
                let lit = literal(tok, cap, no)?;
                store(false, n_c, lit);
                n_c += 1;
            }
        }
        for tok in cons.split_whitespace() {
            let lit = literal(tok, cap, no)?;
            store(false, n_c, lit);
            n_c += 1;
        }
        let Some(c) = any_connective(connective, any, never, propositions) else {
            return fail(
                no,
                FisErrorKind::Unsupported(
                    "fuzzylite's 'any' (.99) in an OR rule, or 'not any' with other propositions",
                ),
            );
        };
        rule.connective = c;
        if n_a != n_in {
            return fail(
                no,
                FisErrorKind::RuleLength {
                    part: "antecedent",
                    expected: n_in,
                    found: n_a,
                },
            );
        }
        if n_c != n_out {
            return fail(
                no,
                FisErrorKind::RuleLength {
                    part: "consequent",
                    expected: n_out,
                    found: n_c,
                },
            );
        }
        #[cfg(feature = "hedges")]
        if let Err(why) = carry_hedges(&mut rule.consequent) {
            return fail(no, FisErrorKind::Unsupported(why));
        }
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
        if self.over_capacity.is_none() {
            self.over_capacity = over;
        }
        Ok(())
    }
}
