//! The `.fis` reader: one pass over the lines, fixed-size state, no allocation.

use super::{Fis, FisEngine, FisError, FisErrorKind, FisReal};
use crate::defuzz::Defuzz;
use crate::error::{ConfigError, ErrorKind, Place};
use crate::mamdani::{Mamdani, Options};
use crate::mf::{Mf, MfKind};
use crate::name::{NAME_CAPACITY, Name};
use crate::num::Math;
use crate::ops::{AggMethod, AndMethod, AndOr, ImpMethod, Ops, OrMethod};
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::{Crisp, Sugeno, SugenoMethod, SugenoOptions, SugenoOutput, SugenoTerm};
use crate::variable::{Term, Variable};

type Res<V> = Result<V, FisError>;

const fn fail<V>(line: usize, kind: FisErrorKind) -> Res<V> {
    Err(FisError { line, kind })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FisType {
    Mamdani,
    Sugeno,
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
    mf: [usize; NT],
}

impl<const NT: usize> VarLines<NT> {
    const NONE: Self = Self {
        header: 0,
        name: 0,
        range: 0,
        num_mfs_line: 0,
        num_mfs: 0,
        mf: [0; NT],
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
}

struct Parser<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize> {
    sys: System,
    section: Option<Section>,
    inputs: [Variable<T, NT>; NI],
    in_lines: [VarLines<NT>; NI],
    m_outs: [Variable<T, NT>; NO],
    s_outs: [SugenoOutput<T, NI, NT>; NO],
    out_lines: [VarLines<NT>; NO],
    rules: [Rule<T, NI, NO>; NR],
    rule_lines: [usize; NR],
    n_rules: usize,
    rules_header: usize,
    /// The first rule index too large to store (beyond the term capacity), reported as
    /// [`FisErrorKind::NoSuchTerm`] once the variables' term counts are known.
    over_capacity: Option<OverCapacity>,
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
) -> Res<Fis<T, NI, NO, NT, NR, M>>
where
    T: FisReal,
    M: Math<T>,
{
    let mut p = Parser::<T, NI, NO, NT, NR>::new();
    // Editors on Windows may start a UTF-8 file with a byte order mark.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (i, raw) in text.lines().enumerate() {
        p.line(i.saturating_add(1), raw)?;
    }
    p.finish()
}

/// `a` equals `b` ignoring ASCII case.
fn is(a: &str, b: &str) -> bool {
    a.eq_ignore_ascii_case(b)
}

/// `s` up to a `%` or `#` comment.
fn strip_comment(s: &str) -> &str {
    s.split(['%', '#']).next().unwrap_or("")
}

/// Nothing but blanks or a comment may follow a value.
fn end(rest: &str, line: usize) -> Res<()> {
    let rest = rest.trim_start();
    if rest.is_empty() || rest.starts_with('%') || rest.starts_with('#') {
        Ok(())
    } else {
        fail(
            line,
            FisErrorKind::Syntax("the end of the line after the value"),
        )
    }
}

/// A quoted name at the start of `s` (`'…'` with `''` for a quote, or `"…"`), and the rest.
fn quoted(s: &str, line: usize) -> Res<(Name, &str)> {
    let s = s.trim_start();
    let bytes = s.as_bytes();
    let Some(&q) = bytes.first().filter(|&&b| b == b'\'' || b == b'"') else {
        return fail(line, FisErrorKind::Syntax("a quoted name"));
    };
    let mut buf = [0u8; NAME_CAPACITY];
    let mut len = 0;
    let mut i = 1;
    loop {
        let Some(&b) = bytes.get(i) else {
            return fail(line, FisErrorKind::Syntax("a closing quote"));
        };
        i += 1;
        if b == q {
            if q == b'\'' && bytes.get(i) == Some(&b'\'') {
                i += 1;
            } else {
                break;
            }
        }
        if b.is_ascii_control() {
            return fail(
                line,
                FisErrorKind::Syntax("a name without control characters"),
            );
        }
        let Some(slot) = buf.get_mut(len) else {
            return fail(line, FisErrorKind::NameTooLong);
        };
        *slot = b;
        len += 1;
    }
    // Only ASCII quote bytes were removed, so the bytes are still UTF-8.
    let name = buf
        .get(..len)
        .and_then(|b| core::str::from_utf8(b).ok())
        .and_then(Name::try_new)
        .ok_or(FisError {
            line,
            kind: FisErrorKind::NameTooLong,
        })?;
    let rest = s.get(i..).unwrap_or("");
    Ok((name, rest))
}

/// A quoted name and nothing after it.
fn quoted_only(s: &str, line: usize) -> Res<Name> {
    let (name, rest) = quoted(s, line)?;
    end(rest, line)?;
    Ok(name)
}

/// `[ … ]` at the start of `s`: the text inside and the rest.
fn bracket(s: &str, line: usize) -> Res<(&str, &str)> {
    let Some(inner) = s.trim_start().strip_prefix('[') else {
        return fail(line, FisErrorKind::Syntax("'[' before the parameters"));
    };
    let Some((inside, rest)) = inner.split_once(']') else {
        return fail(line, FisErrorKind::Syntax("']' after the parameters"));
    };
    Ok((inside, rest))
}

/// The numbers of a parameter list, separated by blanks and/or commas.
fn tokens(inside: &str) -> impl Iterator<Item = &str> + Clone {
    inside
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
}

fn number<T: FisReal>(s: &str, line: usize) -> Res<T> {
    T::parse_decimal(s).ok_or(FisError {
        line,
        kind: FisErrorKind::BadNumber,
    })
}

/// The first four numbers of a parameter list (the rest are checked to be numbers) and how
/// many there are.
fn params<T: FisReal>(inside: &str, line: usize) -> Res<([T; MfKind::MAX_ARITY], usize)> {
    let mut p = [T::ZERO; MfKind::MAX_ARITY];
    let mut n = 0usize;
    for tok in tokens(inside) {
        let x = number::<T>(tok, line)?;
        if let Some(slot) = p.get_mut(n) {
            *slot = x;
        }
        n = n.saturating_add(1);
    }
    Ok((p, n))
}

fn integer(s: &str, line: usize) -> Res<usize> {
    strip_comment(s)
        .trim()
        .parse::<usize>()
        .map_err(|_| FisError {
            line,
            kind: FisErrorKind::BadInteger,
        })
}

/// The parts of an `MFk` value: name, type and the text inside the brackets.
fn mf_parts(value: &str, line: usize) -> Res<(Name, Name, &str)> {
    let (name, rest) = quoted(value, line)?;
    let Some(rest) = rest.trim_start().strip_prefix(':') else {
        return fail(
            line,
            FisErrorKind::Syntax("':' after the membership function's name"),
        );
    };
    let (ty, rest) = quoted(rest, line)?;
    let rest = rest.trim_start();
    let rest = rest.strip_prefix(',').unwrap_or(rest);
    let (inside, rest) = bracket(rest, line)?;
    end(rest, line)?;
    Ok((name, ty, inside))
}

/// A shape from its MATLAB (or fuzzydrive) type name and parameters; `Ok(None)` if the type
/// is `constant` or `linear`.
fn shape<T: FisReal>(ty: &str, inside: &str, line: usize) -> Res<Option<Mf<T>>> {
    let Some(kind) = MfKind::from_matlab_name(ty) else {
        return match ty {
            "constant" | "linear" => Ok(None),
            _ => fail(line, FisErrorKind::UnknownMf),
        };
    };
    let needed = kind.arity();
    let (p, n) = params::<T>(inside, line)?;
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
    Ok(Some(Mf::from_params(kind, p)))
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
fn literal(tok: &str, cap: usize, line: usize) -> Res<Result<Literal, usize>> {
    let k: i64 = tok.parse().map_err(|_| FisError {
        line,
        kind: FisErrorKind::BadInteger,
    })?;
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
            terms: [filler; NT],
            n_terms: 0,
        };
        let s_filler = SugenoTerm {
            name: Name::EMPTY,
            f: Crisp::Constant(T::ZERO),
        };
        let s_out = SugenoOutput {
            name: Name::EMPTY,
            lo: T::ZERO,
            hi: T::ZERO,
            terms: [s_filler; NT],
            n_terms: 0,
        };
        let rule = Rule {
            antecedent: [Literal::Any; NI],
            consequent: [Literal::Any; NO],
            connective: Connective::And,
            weight: T::ONE,
        };
        Self {
            sys: System::default(),
            section: None,
            inputs: [var; NI],
            in_lines: [VarLines::NONE; NI],
            m_outs: [var; NO],
            s_outs: [s_out; NO],
            out_lines: [VarLines::NONE; NO],
            rules: [rule; NR],
            rule_lines: [0; NR],
            n_rules: 0,
            rules_header: 0,
            over_capacity: None,
        }
    }

    fn ty(&self) -> FisType {
        self.sys.ty.map_or(FisType::Mamdani, |t| t.0)
    }

    fn n_in(&self) -> usize {
        self.sys.n_in.map_or(0, |n| n.0)
    }

    fn n_out(&self) -> usize {
        self.sys.n_out.map_or(0, |n| n.0)
    }

    fn line(&mut self, no: usize, raw: &str) -> Res<()> {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('%') || line.starts_with('#') {
            return Ok(());
        }
        if line.starts_with('[') {
            return self.header(no, line);
        }
        match self.section {
            None => fail(no, FisErrorKind::BeforeSystem),
            Some(Section::Rules) => self.rule(no, line),
            Some(section) => {
                let Some((key, value)) = line.split_once('=') else {
                    return fail(no, FisErrorKind::Syntax("key=value"));
                };
                let (key, value) = (key.trim(), value.trim());
                match section {
                    Section::System => self.system_key(no, key, value),
                    Section::Input(i) => self.var_key(no, key, value, true, i),
                    Section::Output(o) => self.var_key(no, key, value, false, o),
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
        if is(key, "Name") {
            set(&mut s.name, quoted_only(value, no)?, no)
        } else if is(key, "Type") {
            let ty = quoted_only(value, no)?;
            let ty = if is(ty.as_str(), "mamdani") {
                FisType::Mamdani
            } else if is(ty.as_str(), "sugeno") {
                FisType::Sugeno
            } else {
                return fail(no, FisErrorKind::UnknownType);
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
                _ => return fail(no, FisErrorKind::UnknownMethod("AndMethod")),
            };
            set(&mut s.and, m, no)
        } else if is(key, "OrMethod") {
            let m = method("OrMethod")?;
            let m = match m.as_str() {
                n if is(n, "max") => OrMethod::Max,
                n if is(n, "probor") => OrMethod::ProbOr,
                n if is(n, "sum") => OrMethod::BoundedSum,
                _ => return fail(no, FisErrorKind::UnknownMethod("OrMethod")),
            };
            set(&mut s.or, m, no)
        } else if is(key, "ImpMethod") {
            let m = method("ImpMethod")?;
            let m = match m.as_str() {
                n if is(n, "min") => ImpMethod::Min,
                n if is(n, "prod") => ImpMethod::Product,
                _ => return fail(no, FisErrorKind::UnknownMethod("ImpMethod")),
            };
            set(&mut s.imp, m, no)
        } else if is(key, "AggMethod") {
            let m = method("AggMethod")?;
            let m = match m.as_str() {
                n if is(n, "max") => AggMethod::Max,
                n if is(n, "sum") => AggMethod::Sum,
                n if is(n, "probor") => AggMethod::ProbOr,
                _ => return fail(no, FisErrorKind::UnknownMethod("AggMethod")),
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
                _ => return fail(no, FisErrorKind::UnknownMethod("DefuzzMethod")),
            };
            set(&mut s.defuzz, m, no)
        } else {
            fail(no, FisErrorKind::UnknownKey)
        }
    }

    fn var_key(&mut self, no: usize, key: &str, value: &str, input: bool, index: usize) -> Res<()> {
        let sugeno_out = !input && self.ty() == FisType::Sugeno;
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
            let Some(slot) = k.checked_sub(1).and_then(|i| lines.mf.get_mut(i)) else {
                return fail(
                    no,
                    if k == 0 {
                        FisErrorKind::MfIndex {
                            index: 0,
                            count: lines.num_mfs,
                        }
                    } else {
                        FisErrorKind::TooMany {
                            what: "membership functions",
                            found: k,
                            capacity: NT,
                        }
                    },
                );
            };
            if *slot != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            *slot = no;
            let (name, ty, inside) = mf_parts(value, no)?;
            let ty = ty.as_str();
            let mf = shape::<T>(ty, inside, no)?;
            let payload = match (mf, sugeno_out) {
                (Some(mf), false) => Ok(mf),
                (None, true) => Err(crisp::<T, NI>(ty, inside, n_in, no)?),
                _ => return fail(no, FisErrorKind::MfForOtherType),
            };
            term = Some((k - 1, name, payload));
        } else {
            return fail(no, FisErrorKind::UnknownKey);
        }
        let missing = FisError {
            line: no,
            kind: FisErrorKind::UnknownSection,
        };
        let (name_ref, lo, hi, n_terms) = match (input, sugeno_out) {
            (true, _) => {
                let v = self.inputs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Ok(mf))) = term {
                    if let Some(slot) = v.terms.get_mut(t) {
                        *slot = Term { name, mf };
                    }
                }
                (&mut v.name, &mut v.lo, &mut v.hi, &mut v.n_terms)
            }
            (false, false) => {
                let v = self.m_outs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Ok(mf))) = term {
                    if let Some(slot) = v.terms.get_mut(t) {
                        *slot = Term { name, mf };
                    }
                }
                (&mut v.name, &mut v.lo, &mut v.hi, &mut v.n_terms)
            }
            (false, true) => {
                let v = self.s_outs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Err(f))) = term {
                    if let Some(slot) = v.terms.get_mut(t) {
                        *slot = SugenoTerm { name, f };
                    }
                }
                (&mut v.name, &mut v.lo, &mut v.hi, &mut v.n_terms)
            }
        };
        if lines.name == no {
            *name_ref = name_slot;
        }
        if let Some((a, b)) = range_slot {
            (*lo, *hi) = (a, b);
        }
        *n_terms = lines.num_mfs;
        Ok(())
    }

    fn rule(&mut self, no: usize, line: &str) -> Res<()> {
        let (n_in, n_out) = (self.n_in(), self.n_out());
        if let Some((declared, _)) = self.sys.n_rules {
            if self.n_rules >= declared {
                let what = "NumRules";
                return fail(
                    no,
                    FisErrorKind::CountMismatch {
                        what,
                        declared,
                        found: self.n_rules.saturating_add(1),
                    },
                );
            }
        }
        let text = strip_comment(line).trim();
        let Some((left, conn)) = text.rsplit_once(':') else {
            return fail(
                no,
                FisErrorKind::Syntax("': connection' at the end of the rule"),
            );
        };
        let connective = match conn.trim().parse::<i64>() {
            Ok(1) => Connective::And,
            Ok(2) => Connective::Or,
            Ok(_) => return fail(no, FisErrorKind::BadConnection),
            Err(_) => return fail(no, FisErrorKind::BadInteger),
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
        let mut rule = Rule {
            antecedent: [Literal::Any; NI],
            consequent: [Literal::Any; NO],
            connective,
            weight,
        };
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
        for (j, tok) in ante.split_whitespace().enumerate() {
            let lit = literal(tok, cap, no)?;
            if split || j < n_in {
                store(true, n_a, lit);
                n_a += 1;
            } else {
                store(false, n_c, lit);
                n_c += 1;
            }
        }
        for tok in cons.split_whitespace() {
            let lit = literal(tok, cap, no)?;
            store(false, n_c, lit);
            n_c += 1;
        }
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

    fn finish<M: Math<T>>(mut self) -> Res<Fis<T, NI, NO, NT, NR, M>> {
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
        need(s.and.is_some(), "AndMethod")?;
        need(s.or.is_some(), "OrMethod")?;
        need(s.imp.is_some(), "ImpMethod")?;
        need(s.agg.is_some(), "AggMethod")?;
        need(s.defuzz.is_some(), "DefuzzMethod")?;
        let (Some((name, _)), Some((ty, _)), Some((n_in, in_line)), Some((n_out, out_line))) =
            (s.name, s.ty, s.n_in, s.n_out)
        else {
            return fail(h, FisErrorKind::NoSystem);
        };
        let (
            Some((n_rules, rules_line)),
            Some((and, _)),
            Some((or, _)),
            Some((imp, _)),
            Some((agg, _)),
        ) = (s.n_rules, s.and, s.or, s.imp, s.agg)
        else {
            return fail(h, FisErrorKind::NoSystem);
        };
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

        // Unused term slots as `Variable::with_terms` and `SugenoOutput::with_terms` fill
        // them, so that a parsed engine equals (`==`) the same engine built in Rust.
        for v in self.inputs.iter_mut().chain(self.m_outs.iter_mut()) {
            let filler = Term {
                name: Name::EMPTY,
                mf: Mf::Singleton { c: v.lo },
            };
            v.terms.iter_mut().skip(v.n_terms).for_each(|t| *t = filler);
        }
        for v in &mut self.s_outs {
            let filler = SugenoTerm {
                name: Name::EMPTY,
                f: Crisp::Constant(v.lo),
            };
            v.terms.iter_mut().skip(v.n_terms).for_each(|t| *t = filler);
        }

        let engine = match ty {
            FisType::Mamdani => {
                let d = match defuzz {
                    DefuzzName::Centroid => Defuzz::MATLAB,
                    DefuzzName::Bisector => Defuzz::Bisector { points: 101 },
                    DefuzzName::Mom => Defuzz::MeanOfMaximum { points: 101 },
                    DefuzzName::Som => Defuzz::SmallestOfMaximum { points: 101 },
                    DefuzzName::Lom => Defuzz::LargestOfMaximum { points: 101 },
                    DefuzzName::WtAver | DefuzzName::WtSum => {
                        return fail(
                            defuzz_line,
                            FisErrorKind::MethodForOtherType("DefuzzMethod"),
                        );
                    }
                };
                let e = Mamdani::assemble(
                    self.inputs,
                    n_in,
                    self.m_outs,
                    n_out,
                    self.rules,
                    n_rules,
                    Ops { and, or, imp, agg },
                    Options::new(d),
                );
                FisEngine::Mamdani(T::check_mamdani(e).map_err(config)?)
            }
            FisType::Sugeno => {
                let method = match defuzz {
                    DefuzzName::WtAver => SugenoMethod::WeightedAverage,
                    DefuzzName::WtSum => SugenoMethod::WeightedSum,
                    _ => {
                        return fail(
                            defuzz_line,
                            FisErrorKind::MethodForOtherType("DefuzzMethod"),
                        );
                    }
                };
                let e = Sugeno::assemble(
                    self.inputs,
                    n_in,
                    self.s_outs,
                    n_out,
                    self.rules,
                    n_rules,
                    AndOr { and, or },
                    SugenoOptions::matlab().with_method(method),
                );
                T::check_sugeno(&e).map_err(config)?;
                FisEngine::Sugeno(e)
            }
        };
        Ok(Fis { name, engine })
    }
}

/// Without a math backend the smooth shapes are refused; everything else is the same.
#[cfg(all(test, not(any(feature = "libm", feature = "micromath"))))]
mod no_math_tests {
    use super::super::{Fis, FisErrorKind};
    use crate::error::{ErrorKind, Place};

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

#[cfg(all(test, any(feature = "libm", feature = "micromath")))]
mod tests {
    //! Each kind of malformed file gives the right error kind on the right 1-based line.
    //! (The files use smooth shapes, so these tests need a math backend.)

    extern crate std;

    use std::string::{String, ToString};
    use std::vec::Vec;

    use super::super::{Fis, FisError, FisErrorKind};
    use crate::error::{ErrorKind, Place};

    /// 2 inputs, 1 output, 3 terms, 4 rules: the base file fills every capacity but the
    /// rules, so each "too many" is one step away.
    type F = Fis<f64, 2, 1, 3, 4>;

    const BASE: &str = "\
% A tipper in the layout of MATLAB's writefis.
[System]
Name='tipper'
Type='mamdani'
Version=2.0
NumInputs=2
NumOutputs=1
NumRules=3
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='service'
Range=[0 10]
NumMFs=3
MF1='poor':'gaussmf',[1.5 0]
MF2='good':'gaussmf',[1.5 5]
MF3='excellent':'gaussmf',[1.5 10]

[Input2]
Name='food'
Range=[0 10]
NumMFs=2
MF1='rancid':'trapmf',[0 0 1 3]
MF2='delicious':'trapmf',[7 9 10 10]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=3
MF1='cheap':'trimf',[0 5 10]
MF2='average':'trimf',[10 15 20]
MF3='generous':'trimf',[20 25 30]

[Rules]
1 1, 1 (1) : 2
2 0, 2 (1) : 1
3 2, 3 (1) : 2
";

    const SUGENO: &str = "\
[System]
Name='s'
Type='sugeno'
NumInputs=2
NumOutputs=1
NumRules=2
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='x'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[0 0 1]
MF2='hi':'trimf',[0 1 1]

[Input2]
Name='bias'
Range=[0 1]
NumMFs=0

[Output1]
Name='y'
Range=[0 1]
NumMFs=2
MF1='k':'constant',[0.5]
MF2='l':'linear',[1 2 0.25]

[Rules]
1 0, 1 (1) : 1
2 0, 2 (0.5) : 1
";

    /// The 1-based number of the only line of `text` equal to `line` (after trimming).
    fn line_of(text: &str, line: &str) -> usize {
        let hits: Vec<usize> = text
            .lines()
            .enumerate()
            .filter(|(_, l)| l.trim() == line)
            .map(|(i, _)| i + 1)
            .collect();
        assert_eq!(hits.len(), 1, "{line:?} is not exactly once in the text");
        hits[0]
    }

    /// `text` with the only line equal to `old` replaced by `new` (several lines allowed).
    fn replace(text: &str, old: &str, new: &str) -> String {
        line_of(text, old);
        let mut out = String::new();
        for l in text.lines() {
            out.push_str(if l.trim() == old { new } else { l });
            out.push('\n');
        }
        out
    }

    /// `text` without the only line equal to `old`.
    fn delete(text: &str, old: &str) -> String {
        line_of(text, old);
        let mut out = String::new();
        for l in text.lines().filter(|l| l.trim() != old) {
            out.push_str(l);
            out.push('\n');
        }
        out
    }

    /// `text` with `new` inserted after the only line equal to `anchor`.
    fn insert_after(text: &str, anchor: &str, new: &str) -> String {
        replace(text, anchor, &[anchor, "\n", new].concat())
    }

    #[track_caller]
    fn fails(text: &str) -> FisError {
        match F::parse(text) {
            Ok(_) => panic!("parsed, but should not:\n{text}"),
            Err(e) => e,
        }
    }

    /// Parsing `text` fails with `kind` on the line of `text` equal to `at`.
    #[track_caller]
    fn fails_at(text: &str, kind: FisErrorKind, at: &str) {
        let e = fails(text);
        assert_eq!(
            e,
            FisError {
                line: line_of(text, at),
                kind
            },
            "{e}\n{text}"
        );
    }

    /// As [`fails_at`] for a Sugeno file.
    #[track_caller]
    fn sugeno_fails_at(text: &str, kind: FisErrorKind, at: &str) {
        match F::parse(text) {
            Ok(_) => panic!("parsed, but should not:\n{text}"),
            Err(e) => assert_eq!(
                e,
                FisError {
                    line: line_of(text, at),
                    kind
                },
                "{e}\n{text}"
            ),
        }
    }

    #[test]
    fn base_files_parse() {
        let f = F::parse(BASE).unwrap();
        assert_eq!(f.name.as_str(), "tipper");
        assert_eq!((f.inputs().len(), f.n_outputs(), f.n_rules()), (2, 1, 3));
        let s = F::parse(SUGENO).unwrap();
        assert!(!s.is_mamdani());
        assert_eq!(s.inputs()[1].terms().len(), 0);
    }

    #[test]
    fn missing_or_misplaced_system() {
        assert_eq!(
            fails(""),
            FisError {
                line: 1,
                kind: FisErrorKind::NoSystem
            }
        );
        assert_eq!(
            fails("% only a comment\n\n# and another\n"),
            FisError {
                line: 1,
                kind: FisErrorKind::NoSystem
            }
        );
        // Without its header the keys of [System] come before any section.
        let t = delete(BASE, "[System]");
        fails_at(&t, FisErrorKind::BeforeSystem, "Name='tipper'");
        let t = insert_after(
            BASE,
            "% A tipper in the layout of MATLAB's writefis.",
            "stray text",
        );
        fails_at(&t, FisErrorKind::BeforeSystem, "stray text");
        let t = ["[Input1]\n", BASE].concat();
        assert_eq!(
            fails(&t),
            FisError {
                line: 1,
                kind: FisErrorKind::BeforeSystem
            }
        );
        // [System] without NumInputs before the first other section.
        let t = delete(BASE, "NumInputs=2");
        fails_at(&t, FisErrorKind::SystemIncomplete, "[Input1]");
        let t = delete(BASE, "Type='mamdani'");
        fails_at(&t, FisErrorKind::SystemIncomplete, "[Input1]");
    }

    #[test]
    fn sections() {
        let t = replace(BASE, "[Input2]", "[Inputs2]");
        fails_at(&t, FisErrorKind::UnknownSection, "[Inputs2]");
        let t = replace(BASE, "[Input2]", "[Input]");
        fails_at(&t, FisErrorKind::UnknownSection, "[Input]");
        let t = replace(BASE, "[Rules]", "[Rule]");
        fails_at(&t, FisErrorKind::UnknownSection, "[Rule]");
        let t = replace(BASE, "[Input2]", "[Input2");
        fails_at(
            &t,
            FisErrorKind::Syntax("a section header such as [Input1]"),
            "[Input2",
        );
        let t = replace(BASE, "[Input2]", "[Input3]");
        fails_at(
            &t,
            FisErrorKind::SectionIndex { index: 3, count: 2 },
            "[Input3]",
        );
        let t = replace(BASE, "[Input2]", "[Input0]");
        fails_at(
            &t,
            FisErrorKind::SectionIndex { index: 0, count: 2 },
            "[Input0]",
        );
        let t = replace(BASE, "[Output1]", "[Output2]");
        fails_at(
            &t,
            FisErrorKind::SectionIndex { index: 2, count: 1 },
            "[Output2]",
        );
        // Section names are case-insensitive; a repeated one is an error on its second header.
        let t = replace(BASE, "[Input2]", "[input1]");
        fails_at(&t, FisErrorKind::DuplicateSection, "[input1]");
        let t = replace(BASE, "[Rules]", "[System]");
        let e = fails(&t);
        assert_eq!(
            e,
            FisError {
                line: 38,
                kind: FisErrorKind::DuplicateSection
            }
        );
        let t = [BASE, "[Rules]\n"].concat();
        assert_eq!(
            fails(&t),
            FisError {
                line: 42,
                kind: FisErrorKind::DuplicateSection
            }
        );
        // A missing section is reported on the line of the count that asks for it.
        // Without its header, the keys of [Input2] belong to [Input1]: a duplicate key.
        let t = replace(BASE, "[Input2]", "% no second input");
        fails_at(&t, FisErrorKind::DuplicateKey, "Name='food'");
        let mut t = String::new();
        for (i, l) in BASE.lines().enumerate() {
            if !(23..=29).contains(&(i + 1)) {
                t.push_str(l);
                t.push('\n');
            }
        }
        fails_at(
            &t,
            FisErrorKind::MissingSection {
                what: "Input",
                index: 2,
            },
            "NumInputs=2",
        );
        let t: String = BASE.lines().take(37).flat_map(|l| [l, "\n"]).collect();
        fails_at(
            &t,
            FisErrorKind::MissingSection {
                what: "Rules",
                index: 0,
            },
            "NumRules=3",
        );
    }

    #[test]
    fn keys() {
        let t = insert_after(BASE, "Version=2.0", "Colour='red'");
        fails_at(&t, FisErrorKind::UnknownKey, "Colour='red'");
        let t = insert_after(BASE, "Name='food'", "Units='g'");
        fails_at(&t, FisErrorKind::UnknownKey, "Units='g'");
        let t = insert_after(BASE, "Name='tip'", "MF='x':'trimf',[0 1 2]");
        fails_at(&t, FisErrorKind::UnknownKey, "MF='x':'trimf',[0 1 2]");
        let t = insert_after(BASE, "Version=2.0", "Version=3.0");
        fails_at(&t, FisErrorKind::DuplicateKey, "Version=3.0");
        let t = insert_after(BASE, "AndMethod='min'", "AndMethod='prod'");
        fails_at(&t, FisErrorKind::DuplicateKey, "AndMethod='prod'");
        let t = insert_after(BASE, "Name='food'", "Name='drink'");
        fails_at(&t, FisErrorKind::DuplicateKey, "Name='drink'");
        let t = insert_after(BASE, "Range=[0 30]", "Range=[0 40]");
        fails_at(&t, FisErrorKind::DuplicateKey, "Range=[0 40]");
        let t = insert_after(BASE, "NumMFs=2", "NumMFs=2 % again");
        fails_at(&t, FisErrorKind::DuplicateKey, "NumMFs=2 % again");
        let t = insert_after(
            BASE,
            "MF2='delicious':'trapmf',[7 9 10 10]",
            "MF1='also':'trapmf',[0 0 1 3]",
        );
        fails_at(
            &t,
            FisErrorKind::DuplicateKey,
            "MF1='also':'trapmf',[0 0 1 3]",
        );
        // Required keys: reported on the header of the section that lacks them.
        for key in [
            "Name='tipper'",
            "NumRules=3",
            "AndMethod='min'",
            "OrMethod='max'",
            "ImpMethod='min'",
            "AggMethod='max'",
            "DefuzzMethod='centroid'",
        ] {
            let t = delete(BASE, key);
            let name = key.split('=').next().unwrap();
            let e = fails(&t);
            assert_eq!(e.line, line_of(&t, "[System]"), "{key}: {e}");
            assert!(
                matches!(e.kind, FisErrorKind::MissingKey(k) if k == name),
                "{key}: {e}"
            );
        }
        // Version is optional.
        F::parse(&delete(BASE, "Version=2.0")).unwrap();
        for (key, what) in [("Name='food'", "Name"), ("NumMFs=2", "NumMFs")] {
            let t = delete(BASE, key);
            fails_at(&t, FisErrorKind::MissingKey(what), "[Input2]");
        }
        let t = delete(BASE, "Range=[0 30]");
        fails_at(&t, FisErrorKind::MissingKey("Range"), "[Output1]");
        let t = replace(BASE, "NumMFs=2", "NumMFs 2");
        fails_at(&t, FisErrorKind::Syntax("key=value"), "NumMFs 2");
    }

    #[test]
    fn names() {
        let t = replace(BASE, "Name='tipper'", "Name=tipper");
        fails_at(&t, FisErrorKind::Syntax("a quoted name"), "Name=tipper");
        let t = replace(BASE, "Name='tipper'", "Name='tipper");
        fails_at(&t, FisErrorKind::Syntax("a closing quote"), "Name='tipper");
        let t = replace(BASE, "Name='tipper'", "Name='tip'per'");
        fails_at(
            &t,
            FisErrorKind::Syntax("the end of the line after the value"),
            "Name='tip'per'",
        );
        let long = "Name='abcdefghijklmnopqrstuvwxyz0123456'"; // 33 bytes
        let t = replace(BASE, "Name='food'", long);
        fails_at(&t, FisErrorKind::NameTooLong, long);
        let t = replace(
            BASE,
            "Name='food'",
            "Name='abcdefghijklmnopqrstuvwxyz012345'",
        );
        assert_eq!(F::parse(&t).unwrap().inputs()[1].name().as_str().len(), 32);
        let t = replace(BASE, "Name='food'", "Name='fo\u{1}od'");
        fails_at(
            &t,
            FisErrorKind::Syntax("a name without control characters"),
            "Name='fo\u{1}od'",
        );
        // Quotes, comment characters and '=' inside names are part of the name.
        let t = replace(BASE, "Name='food'", "Name='it''s % #=[]:' % a comment");
        assert_eq!(
            F::parse(&t).unwrap().inputs()[1].name().as_str(),
            "it's % #=[]:"
        );
        let t = replace(BASE, "Name='food'", "Name=\"it's\"");
        assert_eq!(F::parse(&t).unwrap().inputs()[1].name().as_str(), "it's");
        let t = replace(BASE, "Name='tipper'", "Name='tipper' 'again'");
        fails_at(
            &t,
            FisErrorKind::Syntax("the end of the line after the value"),
            "Name='tipper' 'again'",
        );
    }

    #[test]
    fn numbers_and_integers() {
        let t = replace(
            BASE,
            "MF2='good':'gaussmf',[1.5 5]",
            "MF2='good':'gaussmf',[1.5 five]",
        );
        fails_at(
            &t,
            FisErrorKind::BadNumber,
            "MF2='good':'gaussmf',[1.5 five]",
        );
        let t = replace(
            BASE,
            "MF2='good':'gaussmf',[1.5 5]",
            "MF2='good':'gaussmf',[1.5 5 x]",
        );
        fails_at(
            &t,
            FisErrorKind::BadNumber,
            "MF2='good':'gaussmf',[1.5 5 x]",
        );
        let t = replace(BASE, "Range=[0 30]", "Range=[0 3O]");
        fails_at(&t, FisErrorKind::BadNumber, "Range=[0 3O]");
        let t = replace(BASE, "Range=[0 30]", "Range=[0 1e]");
        fails_at(&t, FisErrorKind::BadNumber, "Range=[0 1e]");
        let t = replace(BASE, "NumInputs=2", "NumInputs=two");
        fails_at(&t, FisErrorKind::BadInteger, "NumInputs=two");
        let t = replace(BASE, "NumMFs=2", "NumMFs=2.0");
        fails_at(&t, FisErrorKind::BadInteger, "NumMFs=2.0");
        let t = replace(BASE, "NumRules=3", "NumRules=-3");
        fails_at(&t, FisErrorKind::BadInteger, "NumRules=-3");
        let t = replace(BASE, "NumRules=3", "NumRules=99999999999999999999999");
        fails_at(
            &t,
            FisErrorKind::BadInteger,
            "NumRules=99999999999999999999999",
        );
        let t = replace(BASE, "1 1, 1 (1) : 2", "1 x, 1 (1) : 2");
        fails_at(&t, FisErrorKind::BadInteger, "1 x, 1 (1) : 2");
        let t = replace(BASE, "1 1, 1 (1) : 2", "1 1.5, 1 (1) : 2");
        fails_at(&t, FisErrorKind::BadInteger, "1 1.5, 1 (1) : 2");
        // Commas, extra blanks and exponents are fine.
        let t = replace(BASE, "Range=[0 30]", "Range=[ 0.0e0 , 3e1 ]");
        assert_eq!(F::parse(&t).unwrap().output(0).unwrap().1, (0.0, 30.0));
    }

    #[test]
    fn brackets() {
        let t = replace(BASE, "Range=[0 30]", "Range=0 30");
        fails_at(
            &t,
            FisErrorKind::Syntax("'[' before the parameters"),
            "Range=0 30",
        );
        let t = replace(BASE, "Range=[0 30]", "Range=[0 30");
        fails_at(
            &t,
            FisErrorKind::Syntax("']' after the parameters"),
            "Range=[0 30",
        );
        let t = replace(BASE, "Range=[0 30]", "Range=[0 30]]");
        fails_at(
            &t,
            FisErrorKind::Syntax("the end of the line after the value"),
            "Range=[0 30]]",
        );
        let t = replace(
            BASE,
            "MF1='cheap':'trimf',[0 5 10]",
            "MF1='cheap' 'trimf',[0 5 10]",
        );
        fails_at(
            &t,
            FisErrorKind::Syntax("':' after the membership function's name"),
            "MF1='cheap' 'trimf',[0 5 10]",
        );
        let t = replace(
            BASE,
            "MF1='cheap':'trimf',[0 5 10]",
            "MF1='cheap':trimf,[0 5 10]",
        );
        fails_at(
            &t,
            FisErrorKind::Syntax("a quoted name"),
            "MF1='cheap':trimf,[0 5 10]",
        );
    }

    #[test]
    fn methods_and_type() {
        let t = replace(BASE, "Type='mamdani'", "Type='tsk'");
        fails_at(&t, FisErrorKind::UnknownType, "Type='tsk'");
        for (line, key) in [
            ("AndMethod='minimum'", "AndMethod"),
            ("OrMethod='min'", "OrMethod"),
            ("ImpMethod='max'", "ImpMethod"),
            ("AggMethod='prod'", "AggMethod"),
            ("DefuzzMethod='centre'", "DefuzzMethod"),
        ] {
            let old = [
                key,
                "='",
                if key == "DefuzzMethod" {
                    "centroid"
                } else if key == "OrMethod" || key == "AggMethod" {
                    "max"
                } else {
                    "min"
                },
                "'",
            ]
            .concat();
            let t = replace(BASE, &old, line);
            fails_at(&t, FisErrorKind::UnknownMethod(key), line);
        }
        // Names are case-insensitive (MATLAB's strcmpi is not used, but Octave's files differ).
        F::parse(&replace(BASE, "AndMethod='min'", "AndMethod='PROD'")).unwrap();
        let t = replace(BASE, "DefuzzMethod='centroid'", "DefuzzMethod='wtaver'");
        fails_at(
            &t,
            FisErrorKind::MethodForOtherType("DefuzzMethod"),
            "DefuzzMethod='wtaver'",
        );
        let t = replace(SUGENO, "DefuzzMethod='wtaver'", "DefuzzMethod='centroid'");
        sugeno_fails_at(
            &t,
            FisErrorKind::MethodForOtherType("DefuzzMethod"),
            "DefuzzMethod='centroid'",
        );
        // Sugeno systems ignore ImpMethod and AggMethod, but the names are still checked.
        let t = replace(SUGENO, "AggMethod='sum'", "AggMethod='average'");
        sugeno_fails_at(
            &t,
            FisErrorKind::UnknownMethod("AggMethod"),
            "AggMethod='average'",
        );
    }

    #[test]
    fn capacities_and_counts() {
        let t = replace(BASE, "NumInputs=2", "NumInputs=3");
        fails_at(
            &t,
            FisErrorKind::TooMany {
                what: "inputs",
                found: 3,
                capacity: 2,
            },
            "NumInputs=3",
        );
        let t = replace(BASE, "NumOutputs=1", "NumOutputs=2");
        fails_at(
            &t,
            FisErrorKind::TooMany {
                what: "outputs",
                found: 2,
                capacity: 1,
            },
            "NumOutputs=2",
        );
        let t = replace(BASE, "NumRules=3", "NumRules=5");
        fails_at(
            &t,
            FisErrorKind::TooMany {
                what: "rules",
                found: 5,
                capacity: 4,
            },
            "NumRules=5",
        );
        let t = replace(BASE, "NumMFs=2", "NumMFs=4");
        fails_at(
            &t,
            FisErrorKind::TooMany {
                what: "membership functions",
                found: 4,
                capacity: 3,
            },
            "NumMFs=4",
        );
        let t = insert_after(
            BASE,
            "MF3='generous':'trimf',[20 25 30]",
            "MF4='lavish':'trimf',[25 30 30]",
        );
        fails_at(
            &t,
            FisErrorKind::TooMany {
                what: "membership functions",
                found: 4,
                capacity: 3,
            },
            "MF4='lavish':'trimf',[25 30 30]",
        );
        for (line, what) in [
            ("NumInputs=0", "inputs"),
            ("NumOutputs=0", "outputs"),
            ("NumRules=0", "rules"),
        ] {
            let key = line.split('=').next().unwrap();
            let old = BASE.lines().find(|l| l.starts_with(key)).unwrap();
            let t = replace(BASE, old, line);
            fails_at(&t, FisErrorKind::ZeroCount(what), line);
        }
        // Rules against NumRules: one too many is reported on the extra rule, too few on
        // NumRules.
        let t = insert_after(BASE, "3 2, 3 (1) : 2", "1 2, 1 (1) : 1");
        fails_at(
            &t,
            FisErrorKind::CountMismatch {
                what: "NumRules",
                declared: 3,
                found: 4,
            },
            "1 2, 1 (1) : 1",
        );
        let t = delete(BASE, "2 0, 2 (1) : 1");
        fails_at(
            &t,
            FisErrorKind::CountMismatch {
                what: "NumRules",
                declared: 3,
                found: 2,
            },
            "NumRules=3",
        );
        // MF lines against NumMFs.
        let t = delete(BASE, "MF2='good':'gaussmf',[1.5 5]");
        fails_at(&t, FisErrorKind::MissingMf(2), "[Input1]");
        let t = replace(BASE, "NumMFs=2", "NumMFs=1");
        fails_at(
            &t,
            FisErrorKind::MfIndex { index: 2, count: 1 },
            "MF2='delicious':'trapmf',[7 9 10 10]",
        );
        let t = replace(
            BASE,
            "MF1='rancid':'trapmf',[0 0 1 3]",
            "MF0='rancid':'trapmf',[0 0 1 3]",
        );
        fails_at(
            &t,
            FisErrorKind::MfIndex { index: 0, count: 2 },
            "MF0='rancid':'trapmf',[0 0 1 3]",
        );
    }

    #[test]
    fn membership_functions() {
        let t = replace(
            BASE,
            "MF1='cheap':'trimf',[0 5 10]",
            "MF1='cheap':'triangle',[0 5 10]",
        );
        fails_at(
            &t,
            FisErrorKind::UnknownMf,
            "MF1='cheap':'triangle',[0 5 10]",
        );
        // Too few parameters for every MATLAB shape; extra parameters are accepted.
        for (ty, needed) in [
            ("trimf", 3),
            ("gbellmf", 3),
            ("gaussmf", 2),
            ("sigmf", 2),
            ("smf", 2),
            ("zmf", 2),
            ("trapmf", 4),
            ("gauss2mf", 4),
            ("dsigmf", 4),
            ("psigmf", 4),
            ("pimf", 4),
        ] {
            let params: Vec<&str> = ["1", "2", "3", "4"].into_iter().take(needed - 1).collect();
            let line = ["MF1='cheap':'", ty, "',[", &params.join(" "), "]"].concat();
            let t = replace(BASE, "MF1='cheap':'trimf',[0 5 10]", &line);
            fails_at(
                &t,
                FisErrorKind::ParamCount {
                    expected: needed,
                    found: needed - 1,
                },
                &line,
            );
        }
        let t = replace(
            BASE,
            "MF1='cheap':'trimf',[0 5 10]",
            "MF1='cheap':'trimf',[0 5 10 99]",
        );
        F::parse(&t).unwrap();
        // fuzzydrive's own shapes need exactly their parameters.
        for (ty, needed, given) in [
            ("fuzzydrive_leftshoulder", 2, "0 5 10"),
            ("fuzzydrive_rightshoulder", 2, "0"),
            ("fuzzydrive_rectangle", 2, "0 1 2"),
            ("fuzzydrive_singleton", 1, "5 6"),
        ] {
            let line = ["MF1='cheap':'", ty, "',[", given, "]"].concat();
            let t = replace(BASE, "MF1='cheap':'trimf',[0 5 10]", &line);
            let found = given.split(' ').count();
            fails_at(
                &t,
                FisErrorKind::ParamCount {
                    expected: needed,
                    found,
                },
                &line,
            );
        }
        let t = replace(BASE, "Range=[0 30]", "Range=[0 30 60]");
        fails_at(
            &t,
            FisErrorKind::ParamCount {
                expected: 2,
                found: 3,
            },
            "Range=[0 30 60]",
        );
        let t = replace(BASE, "Range=[0 30]", "Range=[]");
        fails_at(
            &t,
            FisErrorKind::ParamCount {
                expected: 2,
                found: 0,
            },
            "Range=[]",
        );
        // Crisp functions belong to Sugeno outputs only, shapes not there.
        let t = replace(
            BASE,
            "MF1='cheap':'trimf',[0 5 10]",
            "MF1='cheap':'constant',[5]",
        );
        fails_at(
            &t,
            FisErrorKind::MfForOtherType,
            "MF1='cheap':'constant',[5]",
        );
        let t = replace(
            BASE,
            "MF1='rancid':'trapmf',[0 0 1 3]",
            "MF1='rancid':'linear',[1 2 3]",
        );
        fails_at(
            &t,
            FisErrorKind::MfForOtherType,
            "MF1='rancid':'linear',[1 2 3]",
        );
        let t = replace(
            SUGENO,
            "MF1='k':'constant',[0.5]",
            "MF1='k':'trimf',[0 0.5 1]",
        );
        sugeno_fails_at(
            &t,
            FisErrorKind::MfForOtherType,
            "MF1='k':'trimf',[0 0.5 1]",
        );
        let t = replace(
            SUGENO,
            "MF2='l':'linear',[1 2 0.25]",
            "MF2='l':'linear',[1 0.25]",
        );
        sugeno_fails_at(
            &t,
            FisErrorKind::ParamCount {
                expected: 3,
                found: 2,
            },
            "MF2='l':'linear',[1 0.25]",
        );
        let t = replace(
            SUGENO,
            "MF2='l':'linear',[1 2 0.25]",
            "MF2='l':'linear',[1 2 3 0.25]",
        );
        sugeno_fails_at(
            &t,
            FisErrorKind::ParamCount {
                expected: 3,
                found: 4,
            },
            "MF2='l':'linear',[1 2 3 0.25]",
        );
        let t = replace(
            SUGENO,
            "MF2='l':'linear',[1 2 0.25]",
            "MF2='l':'linear',[1 two 0.25]",
        );
        sugeno_fails_at(&t, FisErrorKind::BadNumber, "MF2='l':'linear',[1 two 0.25]");
        let t = replace(SUGENO, "MF1='k':'constant',[0.5]", "MF1='k':'constant',[]");
        sugeno_fails_at(
            &t,
            FisErrorKind::ParamCount {
                expected: 1,
                found: 0,
            },
            "MF1='k':'constant',[]",
        );
    }

    #[test]
    fn rules() {
        let rule = "1 1, 1 (1) : 2";
        let bad = |new: &str, kind: FisErrorKind| fails_at(&replace(BASE, rule, new), kind, new);
        bad("1 1, 1 (1) : 3", FisErrorKind::BadConnection);
        bad("1 1, 1 (1) : 0", FisErrorKind::BadConnection);
        bad("1 1, 1 (1) : and", FisErrorKind::BadInteger);
        bad(
            "1 1, 1 (1)",
            FisErrorKind::Syntax("': connection' at the end of the rule"),
        );
        bad(
            "1 1, 1 1 : 2",
            FisErrorKind::Syntax("'(weight)' before the ':'"),
        );
        bad(
            "1 1, 1 (1 : 2",
            FisErrorKind::Syntax("')' after the weight"),
        );
        bad(
            "1 1, 1 (1) 1 : 2",
            FisErrorKind::Syntax("':' after '(weight)'"),
        );
        bad("1 1, 1 (heavy) : 2", FisErrorKind::BadNumber);
        bad("1 1, 1 () : 2", FisErrorKind::BadNumber);
        bad(
            "1, 1 (1) : 2",
            FisErrorKind::RuleLength {
                part: "antecedent",
                expected: 2,
                found: 1,
            },
        );
        bad(
            "1 1 1, 1 (1) : 2",
            FisErrorKind::RuleLength {
                part: "antecedent",
                expected: 2,
                found: 3,
            },
        );
        bad(
            "1 1, (1) : 2",
            FisErrorKind::RuleLength {
                part: "consequent",
                expected: 1,
                found: 0,
            },
        );
        bad(
            "1 1, 1 1 (1) : 2",
            FisErrorKind::RuleLength {
                part: "consequent",
                expected: 1,
                found: 2,
            },
        );
        bad(
            "1 1 1 1 (1) : 2",
            FisErrorKind::RuleLength {
                part: "consequent",
                expected: 1,
                found: 2,
            },
        );
        bad("1 1, 1, 1 (1) : 2", FisErrorKind::BadInteger);
        // Indices beyond a variable's NumMFs, positive or negated, on either side.
        let no_such = |input, variable, term, terms| FisErrorKind::NoSuchTerm {
            input,
            variable,
            term,
            terms,
        };
        bad("1 3, 1 (1) : 2", no_such(true, 2, 3, 2));
        bad("1 -3, 1 (1) : 2", no_such(true, 2, 3, 2));
        bad("1 1, 4 (1) : 2", no_such(false, 1, 4, 3));
        bad("1 1, -4 (1) : 2", no_such(false, 1, 4, 3));
        // Beyond the term capacity (3) too: still a wrong index, not a capacity problem.
        bad("4 1, 1 (1) : 2", no_such(true, 1, 4, 3));
        bad("1 1, 1000 (1) : 2", no_such(false, 1, 1000, 3));
        bad(
            "-99999999999 1, 1 (1) : 2",
            no_such(true, 1, 99_999_999_999, 3),
        );
        bad(
            "99999999999999999999 1, 1 (1) : 2",
            FisErrorKind::BadInteger,
        );
        // The engine's checks, on the rule's line.
        let rule_err = |kind: ErrorKind| move |k: FisErrorKind| matches!(k, FisErrorKind::Config(e) if e.kind == kind && e.place == Place::Rule { index: 0 });
        for (new, kind) in [
            ("1 1, 1 (1.5) : 2", ErrorKind::WeightOutOfRange),
            ("1 1, 1 (-0.1) : 2", ErrorKind::WeightOutOfRange),
            ("1 1, 1 (NaN) : 2", ErrorKind::WeightOutOfRange),
            ("1 1, 1 (inf) : 2", ErrorKind::WeightOutOfRange),
            ("1 1, 0 (1) : 2", ErrorKind::NoConsequent),
        ] {
            let t = replace(BASE, rule, new);
            let e = fails(&t);
            assert_eq!(e.line, line_of(&t, new), "{new}: {e}");
            assert!(rule_err(kind)(e.kind), "{new}: {e}");
        }
        // Accepted forms: NOT, don't care, OR, weights, Octave's spacing, no comma, comments.
        for ok in [
            "-1 0, -1 (0.25) : 2",
            "1 1,1(1):1",
            "  1  1 ,  1  ( 1 )  :  1  ",
            "1 1 1 (1) : 1",
            "1 1, 1 (1) : 1 % c",
            "1 1, 1 (0) : 1",
        ] {
            F::parse(&replace(BASE, rule, ok)).unwrap_or_else(|e| panic!("{ok}: {e}"));
        }
        // A Sugeno consequent cannot be negated.
        let t = replace(SUGENO, "2 0, 2 (0.5) : 1", "2 0, -2 (0.5) : 1");
        let e = F::parse(&t).unwrap_err();
        assert_eq!(e.line, line_of(&t, "2 0, -2 (0.5) : 1"), "{e}");
        assert!(
            matches!(e.kind, FisErrorKind::Config(c) if c.kind == ErrorKind::NegatedSugenoConsequent),
            "{e}"
        );
        // A Sugeno input without terms can only be "don't care".
        let t = replace(SUGENO, "1 0, 1 (1) : 1", "1 1, 1 (1) : 1");
        sugeno_fails_at(&t, no_such(true, 2, 1, 0), "1 1, 1 (1) : 1");
    }

    #[test]
    fn without_num_rules_too_many_rules_is_a_capacity_error() {
        let mut t = delete(BASE, "NumRules=3");
        for r in ["1 2, 1 (1) : 1", "2 2, 1 (1) : 1"] {
            t.push_str(r);
            t.push('\n');
        }
        // 5 rules, capacity 4: the 5th rule's line.
        fails_at(
            &t,
            FisErrorKind::TooMany {
                what: "rules",
                found: 5,
                capacity: 4,
            },
            "2 2, 1 (1) : 1",
        );
    }

    #[test]
    fn engine_checks_on_the_line_at_fault() {
        let config = |text: &str, at: &str, kind: ErrorKind, place: Place| {
            let e = fails(text);
            assert_eq!(e.line, line_of(text, at), "{e}");
            match e.kind {
                FisErrorKind::Config(c) => assert_eq!((c.kind, c.place), (kind, place), "{e}"),
                other => panic!("expected a configuration error, got {other}"),
            }
        };
        let t = replace(
            BASE,
            "MF2='average':'trimf',[10 15 20]",
            "MF2='average':'trimf',[10 25 20]",
        );
        config(
            &t,
            "MF2='average':'trimf',[10 25 20]",
            ErrorKind::Unordered,
            Place::Output {
                index: 0,
                term: Some(1),
            },
        );
        let t = replace(
            BASE,
            "MF1='rancid':'trapmf',[0 0 1 3]",
            "MF1='rancid':'trapmf',[0 0 NaN 3]",
        );
        config(
            &t,
            "MF1='rancid':'trapmf',[0 0 NaN 3]",
            ErrorKind::NonFinite,
            Place::Input {
                index: 1,
                term: Some(0),
            },
        );
        let t = replace(
            BASE,
            "MF2='good':'gaussmf',[1.5 5]",
            "MF2='good':'gaussmf',[0 5]",
        );
        config(
            &t,
            "MF2='good':'gaussmf',[0 5]",
            ErrorKind::ZeroWidth,
            Place::Input {
                index: 0,
                term: Some(1),
            },
        );
        let t = replace(
            BASE,
            "MF2='good':'gaussmf',[1.5 5]",
            "MF2='good':'gaussmf',[1.5 1e999]",
        );
        config(
            &t,
            "MF2='good':'gaussmf',[1.5 1e999]",
            ErrorKind::NonFinite,
            Place::Input {
                index: 0,
                term: Some(1),
            },
        );
        let t = replace(BASE, "Range=[0 30]", "Range=[30 0]");
        config(
            &t,
            "Range=[30 0]",
            ErrorKind::EmptyRange,
            Place::Output {
                index: 0,
                term: None,
            },
        );
        let t = replace(BASE, "Range=[0 30]", "Range=[0 inf]");
        config(
            &t,
            "Range=[0 inf]",
            ErrorKind::NonFinite,
            Place::Output {
                index: 0,
                term: None,
            },
        );
        // A Mamdani input without terms, on its NumMFs line (the rules do not use it).
        let t = replace(BASE, "NumMFs=2", "NumMFs=0");
        let t = delete(&t, "MF1='rancid':'trapmf',[0 0 1 3]");
        let t = delete(&t, "MF2='delicious':'trapmf',[7 9 10 10]");
        let t = replace(&t, "1 1, 1 (1) : 2", "1 0, 1 (1) : 2");
        let t = replace(&t, "3 2, 3 (1) : 2", "3 0, 3 (1) : 2");
        config(
            &t,
            "NumMFs=0",
            ErrorKind::NoTerms,
            Place::Input {
                index: 1,
                term: None,
            },
        );
        // A singleton Mamdani output cannot have an exact centroid, but may be sampled.
        let t = replace(
            BASE,
            "MF1='cheap':'trimf',[0 5 10]",
            "MF1='cheap':'fuzzydrive_singleton',[5]",
        );
        let f = F::parse(&t).unwrap();
        let e = f.with_defuzz(crate::Defuzz::ExactCentroid).unwrap_err();
        assert_eq!(e.kind, ErrorKind::ZeroArea);
    }

    #[test]
    fn layout_variants() {
        // Sections in another order, CRLF line ends, indentation, comments everywhere, a BOM.
        let mut t = String::from("\u{feff}");
        let rules_at = BASE.find("[Rules]").unwrap();
        let system_end = BASE.find("[Input1]").unwrap();
        t.push_str(&BASE[..system_end]);
        t.push_str(&BASE[rules_at..]);
        t.push_str("% between\n");
        t.push_str(&BASE[system_end..rules_at]);
        let t = t
            .replace('\n', "\r\n")
            .replace("Name=", "  Name = ")
            .replace("[Input1]", "[Input1] % the first");
        let a = F::parse(BASE).unwrap();
        let b = F::parse(&t).unwrap_or_else(|e| panic!("{e}\n{t}"));
        assert_eq!(a, b);
        // Line numbers count CRLF lines and blank lines.
        let t = replace(BASE, "Range=[0 30]", "Range=[0 x]").replace('\n', "\r\n");
        assert_eq!(fails(&t).line, 32);
    }

    #[test]
    fn error_text_names_the_line_and_the_problem() {
        let t = replace(BASE, "AndMethod='min'", "AndMethod='minimum'");
        assert_eq!(fails(&t).to_string(), "line 9: unknown AndMethod");
        let t = replace(BASE, "1 1, 1 (1) : 2", "4 1, 1 (1) : 2");
        assert_eq!(
            fails(&t).to_string(),
            "line 39: rule refers to MF 4 of input 1, which has 3"
        );
        let t = replace(
            BASE,
            "MF2='average':'trimf',[10 15 20]",
            "MF2='average':'trimf',[10 25 20]",
        );
        let s = fails(&t).to_string();
        assert!(
            s.starts_with(
                "line 35: output 1 'tip', term 2 'average': shape parameters are out of order"
            ),
            "{s}"
        );
        let t = replace(BASE, "NumInputs=2", "NumInputs=3");
        assert_eq!(
            fails(&t).to_string(),
            "line 6: 3 inputs: more than this engine's capacity of 2"
        );
    }
}
